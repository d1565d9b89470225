// The error every scene importer throws for a file it cannot use.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace specula {

// what() is "<file>: <problem>", e.g. "model.gltf: accessor 3 reads past the end of bufferView 1".
// Thrown before any partial scene escapes: a caller that catches it has nothing to clean up.
struct SceneLoadError : std::runtime_error {
  SceneLoadError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file) {}

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace specula
