// Internal to the glTF importer (scene/gltf_*.cpp and tests only, never outside scene/): the
// parsed file that every import stage reads, and how a stage reports a problem with it.
//
// Data flow: gltf_file.cpp reads the file into a tinygltf::Model; gltf_import.cpp picks the scene
// and hands its roots to the node walk (gltf_nodes.cpp), which places meshes
// (gltf_primitives.cpp, reading accessors through gltf_accessors.cpp and gltf_byte_ranges.cpp,
// and materials through gltf_materials.cpp), cameras and lights (gltf_lights.cpp).
//
// Error contract of every stage: a problem throws SceneLoadError("<file>: <problem>") through
// GltfSource::fail before any byte it would need is read. tinygltf checks little beyond the
// JSON and the buffer files, so each stage checks every index and byte range it uses.
#pragma once

#include "scene/scene_load_error.h"

// Debian's tinygltf is a shared library: TINYGLTF_IMPLEMENTATION must NOT be defined anywhere in
// specula, and the header is used with its default configuration (the one the library was built
// with).
#include <tiny_gltf.h>

#include <filesystem>
#include <string>

namespace specula::gltf {

// World-space coordinates (and world transform elements) beyond this are refused as "huge":
// float clip-space arithmetic on them would overflow or lose every bit of sub-pixel precision.
inline constexpr double kMaxCoordinate = 1e15;

// The file being imported, as tinygltf parsed it (its indices and byte ranges not yet checked).
struct GltfSource {
  const std::filesystem::path& file;
  const tinygltf::Model& model;

  [[noreturn]] void fail(const std::string& problem) const { throw SceneLoadError(file, problem); }
};

}  // namespace specula::gltf
