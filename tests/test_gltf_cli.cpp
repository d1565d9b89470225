// glTF files through `specula render` from the outside: a malformed file exits 2 with a message
// naming it, writes no image and leaves an existing one untouched; --info describes what was
// loaded without rendering; --camera and --scene pick what the file offers.
#include "tests/support/cli_fixture.h"
#include "tests/support/paths.h"
#include "tests/test_gltf_builder.h"

#include <gtest/gtest.h>


namespace specula {
namespace {

namespace fs = std::filesystem;
using test::GltfBuilder;

class GltfCli : public test::CliTest {
 protected:
  test::CommandResult render(const std::string& args) const { return specula("render " + args); }
};

TEST_F(GltfCli, MalformedFilesExitTwoNamingTheFileAndWriteNoImage) {
  std::vector<fs::path> corpus;
  {
    GltfBuilder g = test::one_triangle();
    g.accessors[0] = R"({"bufferView": 0, "componentType": 5126, "count": 9, "type": "VEC3"})";
    corpus.push_back(g.write_gltf(dir.path, "past-the-end"));
  }
  {
    GltfBuilder g = test::one_triangle();
    g.extra_top_level = R"("extensionsRequired": ["KHR_draco_mesh_compression"], )";
    corpus.push_back(g.write_gltf(dir.path, "draco"));
  }
  // (Each run starts the CLI, which costs a noticeable fraction of a second: the rest of the
  // corpus goes through the library in test_gltf_malformed.cpp.)
  test::write_text(dir / "bad.glb", std::string("glTF\x02\0\0\0\xff\xff\0\0", 12));
  corpus.push_back(dir / "bad.glb");

  for (const fs::path& file : corpus) {
    SCOPED_TRACE(file.string());
    const fs::path image = dir / "out.png";
    const test::CommandResult r = render(q(file) + " --width 64 --height 48 -o " + q(image));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(file.filename().string()), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(image));
  }
  // An existing image is left as it was.
  const fs::path image = dir / "keep.png";
  test::write_text(image, "keep me");
  EXPECT_EQ(render(q(corpus[0]) + " --width 64 --height 48 -o " + q(image)).exit_code, 2);
  EXPECT_EQ(test::read_file(image), "keep me");
}

TEST_F(GltfCli, InfoDescribesTheFileAndRendersNothing) {
  SPECULA_REQUIRE_MODELS();
  const test::CommandResult r =
      render(q(test::model_path("Box/glTF/Box.gltf")) + " --info -o " + q(dir / "info.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* expected : {"triangles: 12", "\"Red\"", "kd (0.8, 0, 0)", "default light rig",
                               "bounds: min (-0.5, -0.5, -0.5)"})
    EXPECT_NE(r.output.find(expected), std::string::npos) << "missing \"" << expected << "\" in:\n" << r.output;
  EXPECT_FALSE(fs::exists(dir / "info.png"));
}

TEST_F(GltfCli, CameraAndSceneOptionsPickWhatTheFileOffers) {
  SPECULA_REQUIRE_MODELS();
  const std::string cameras = q(test::model_path("Cameras/glTF/Cameras.gltf"));
  const std::string scenes = q(test::model_path("MultipleScenes/glTF/MultipleScenes.gltf"));
  const std::string size = " --width 64 --height 48 -o ";
  // (That the images differ per camera and scene is checked through the library in
  // test_gltf_render.cpp; here: the options reach the importer and the pipeline.)
  EXPECT_EQ(render(cameras + " --camera 1" + size + q(dir / "c1.png")).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "c1.png"));
  EXPECT_EQ(render(cameras + " --camera 2" + size + q(dir / "c2.png")).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "c2.png"));
  EXPECT_EQ(render(scenes + " --scene 0" + size + q(dir / "s0.png")).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "s0.png"));
  const test::CommandResult bad = render(scenes + " --scene 7" + size + q(dir / "s7.png"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("scene 7 does not exist"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "s7.png"));
}

}  // namespace
}  // namespace specula
