// Every glTF sample model in the SPECULA_MODELS_DIR folder (skipped when it is absent): the exact
// render is within one 8-bit level of the double reference (this covers double-sided materials,
// negative scales, vertex colours, spot lights, orthographic cameras), and the --cosn auto
// render is within one level of the exact one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/rgba8_image.h"
#include "scene/gltf_import.h"
#include "tests/support/paths.h"
#include "tests/support/reference_renderer.h"

namespace specula {
namespace {

std::vector<std::filesystem::path> sample_models() {
  std::vector<std::filesystem::path> files;
  for (const auto& dir : std::filesystem::directory_iterator(test::models_dir())) {
    const std::filesystem::path f = dir.path() / "glTF" / (dir.path().filename().string() + ".gltf");
    if (std::filesystem::is_regular_file(f)) files.push_back(f);
  }
  std::sort(files.begin(), files.end());
  return files;
}

int max_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  int worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(RenderModels, ExactIsWithinOneLevelOfReferenceAndAutoOfExact) {
  SPECULA_REQUIRE_MODELS();
  const std::vector<std::filesystem::path> models = sample_models();
  ASSERT_FALSE(models.empty());
  for (const std::filesystem::path& file : models) {
    std::vector<std::string> warnings;
    const Scene scene = import_gltf(file, GltfImportOptions{}, warnings);
    if (!scene.textures.empty()) continue;  // test_texture_models.cpp: texel boundaries differ
    FrameOptions o;
    o.width = 160;
    o.height = 120;
    const Rgba8Image exact = render_rgba8(scene, o);
    EXPECT_LE(test::max_level_difference(test::reference_render(scene, o), exact.pixels), 1)
        << file.filename();
    o.cosn = "auto";
    const Rgba8Image automatic = render_rgba8(scene, o);
    EXPECT_LE(max_difference(exact.pixels, automatic.pixels), 1) << file.filename();
  }
}

}  // namespace
}  // namespace specula
