#include "tests/support/paths.h"

#include <algorithm>
#include <system_error>

namespace specula::test {

std::filesystem::path models_dir() { return std::filesystem::path(SPECULA_MODELS_DIR); }

bool models_available() {
  std::error_code ec;
  const std::filesystem::path dir = models_dir();
  return !dir.empty() && std::filesystem::is_directory(dir, ec) &&
         !std::filesystem::is_empty(dir, ec);
}

std::string models_missing_message() {
  const std::string dir = models_dir().string();
  return (dir.empty() ? std::string("no glTF sample models folder is configured")
                      : "the glTF sample models folder '" + dir + "' is absent or empty") +
         ". Get the Khronos glTF-Sample-Assets repository (its Models/ folder) or "
         "glTF-Sample-Models (its 2.0/ folder) and configure with "
         "-DSPECULA_MODELS_DIR=/path/to/models. The tests read every model there, and by name: "
         "Avocado, Box (.gltf and .glb), BoxInterleaved, BoxVertexColors, Cameras, "
         "CesiumMilkTruck, Duck (.glb), LightsPunctualLamp, MeshPrimitiveModes, "
         "MetalRoughSpheresNoTextures, MultipleScenes, NegativeScaleTest, OrientationTest, "
         "SimpleMeshes, SimpleSparseAccessor, TextureTransformTest, Triangle, "
         "TriangleWithoutIndices, TwoSidedPlane.";
}

std::filesystem::path model_path(const std::string& relative) { return models_dir() / relative; }

std::vector<std::filesystem::path> model_files() {
  std::vector<std::filesystem::path> files;
  if (!models_available()) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(models_dir())) {
    const std::filesystem::path ext = entry.path().extension();
    if (ext == ".gltf" || ext == ".glb") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string cli_path() {
#ifdef SPECULA_CLI_PATH
  return SPECULA_CLI_PATH;
#else
  return {};
#endif
}

}  // namespace specula::test
