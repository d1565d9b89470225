// Reading a glTF file for the importer: the whole file into memory, the container told by its
// content (a .glb starts with the magic "glTF"), the GLB header and chunk lengths checked
// (glTF 2.0 chapter 4 "GLB File Format Specification": a 12-byte header of magic, version 2 and
// total length, then chunks of (u32 length, u32 type, data), JSON first, BIN optional), then
// parsed by tinygltf, which also loads external and data-URI buffers and images; images are
// decoded by scene/gltf_images.h.
//
// Errors: a missing, unreadable, empty or directory path, a file of 4 GiB or more, a bad GLB
// header or chunk, invalid JSON, a missing or short buffer file, an
// image that cannot be decoded (gltf_images.h) and anything else tinygltf
// refuses throw SceneLoadError naming the file and the problem.
#pragma once

#include "scene/gltf_import_context.h"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace specula::gltf {

// The parsed model of `file`; tinygltf's warnings are appended to `warnings`, one per line.
tinygltf::Model read_gltf_file(const std::filesystem::path& file, std::vector<std::string>& warnings);

// The same from the file's bytes in memory: `file` names it in messages, external buffers are
// resolved against `base_folder`.
tinygltf::Model parse_gltf_bytes(const std::filesystem::path& file, std::span<const unsigned char> bytes,
                                 const std::filesystem::path& base_folder,
                                 std::vector<std::string>& warnings);

}  // namespace specula::gltf
