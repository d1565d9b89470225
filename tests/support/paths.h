// Where tests find things outside the build: the shared Khronos sample models and the CLI binary.
#pragma once

#include <filesystem>
#include <string>

namespace specula::test {

// ../shared/models relative to the project root (set by tests/CMakeLists.txt).
std::filesystem::path models_dir();

// Path of a model file below models_dir(), e.g. "Box/glTF/Box.gltf".
std::filesystem::path model_path(const std::string& relative);

// Path of the built `specula` program ("" when the apps are not built).
std::string cli_path();

}  // namespace specula::test

// Skips the current test, with a message, when the shared models folder is absent.
#define SPECULA_REQUIRE_MODELS()                                                         \
  do {                                                                                   \
    if (!std::filesystem::is_directory(::specula::test::models_dir()))                  \
      GTEST_SKIP() << "shared models folder not found: " << ::specula::test::models_dir(); \
  } while (0)
