// Where tests find things outside the build: the Khronos glTF sample models and the CLI binary.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace specula::test {

// The models folder: the CMake cache variable SPECULA_MODELS_DIR (default ../shared/models
// beside the project when that folder exists, else empty). Layout <Model>/glTF/<Model>.gltf and
// <Model>/glTF-Binary/<Model>.glb, as in the Khronos repositories' model folders.
std::filesystem::path models_dir();

// True when models_dir() is a folder with something in it.
bool models_available();

// Why the model tests skip, and how to get the models: the repository, the models the tests
// read, and the CMake option that points the build at them.
std::string models_missing_message();

// Path of a model file below models_dir(), e.g. "Box/glTF/Box.gltf".
std::filesystem::path model_path(const std::string& relative);

// Every .gltf and .glb file below models_dir(), sorted by path (empty when there is none).
std::vector<std::filesystem::path> model_files();

// Path of the built `specula` program ("" when the apps are not built).
std::string cli_path();

}  // namespace specula::test

// Every test that reads models_dir() starts with this: it skips the test, saying how to get the
// models, when the folder is absent or empty.
#define SPECULA_REQUIRE_MODELS()                                             \
  do {                                                                       \
    if (!::specula::test::models_available())                                \
      GTEST_SKIP() << ::specula::test::models_missing_message();             \
  } while (0)
