// Reading a glTF file (contract in gltf_file.h).
#include "scene/gltf_file.h"

#include "scene/gltf_images.h"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace specula::gltf {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF" little-endian
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

uint32_t read_u32_le(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// tinygltf's message for a file it refuses, restated where its own wording is a library's:
// a JSON syntax error ("[json.exception.parse_error.101] parse error at line 1, ...") becomes
// "invalid JSON: parse error at line 1, ...", and a buffer file whose size is not the buffer's
// byteLength ("File size mismatch : F, requestedBytes N, but got M") becomes "buffer file F has
// M bytes, but the buffer's byteLength is N". Other messages pass through trimmed.
std::string describe_tinygltf_error(const std::string& err) {
  const std::string message = trim(err);
  if (message.empty()) return "cannot parse the glTF file";
  if (message.starts_with("[json.exception.")) {
    const size_t end = message.find("] ");
    return "invalid JSON: " + (end == std::string::npos ? message : message.substr(end + 2));
  }
  const std::string size_mismatch = "File size mismatch : ";
  const std::string requested = ", requestedBytes ";
  const std::string got = ", but got ";
  if (message.starts_with(size_mismatch)) {
    const size_t r = message.rfind(requested);
    const size_t g = message.rfind(got);
    if (r != std::string::npos && g != std::string::npos && r < g)
      return "buffer file " + message.substr(size_mismatch.size(), r - size_mismatch.size()) +
             " has " + message.substr(g + got.size()) + " bytes, but the buffer's byteLength is " +
             message.substr(r + requested.size(), g - r - requested.size());
  }
  return message;
}

// Checks the GLB header and chunk headers in `bytes` (which start with kGlbMagic); returns the
// total length the header declares (at most bytes.size()).
uint32_t checked_glb_length(const std::filesystem::path& file, std::span<const unsigned char> bytes) {
  const size_t size = bytes.size();
  if (size < 20)
    throw SceneLoadError(file, "GLB file too short for its header (" + std::to_string(size) + " bytes)");
  const uint32_t version = read_u32_le(&bytes[4]);
  const uint32_t length = read_u32_le(&bytes[8]);
  const uint32_t json_length = read_u32_le(&bytes[12]);
  const uint32_t json_type = read_u32_le(&bytes[16]);
  if (version != 2) throw SceneLoadError(file, "GLB version " + std::to_string(version) + " is not 2");
  if (length > size)
    throw SceneLoadError(file, "GLB header length " + std::to_string(length) +
                                   " is larger than the file (" + std::to_string(size) + " bytes)");
  if (json_type != kGlbChunkJson) throw SceneLoadError(file, "GLB first chunk is not JSON");
  if (json_length == 0 || uint64_t(json_length) + 20 > length)
    throw SceneLoadError(file, "GLB JSON chunk length " + std::to_string(json_length) +
                                   " does not fit the file length " + std::to_string(length));
  const uint64_t bin_at = 20 + uint64_t(json_length);
  if (bin_at < length) {
    if (bin_at + 8 > length)
      throw SceneLoadError(file, "GLB chunk header after the JSON chunk is truncated");
    const uint32_t bin_length = read_u32_le(&bytes[bin_at]);
    const uint32_t bin_type = read_u32_le(&bytes[bin_at + 4]);
    if (bin_type != kGlbChunkBin) throw SceneLoadError(file, "GLB second chunk is not BIN");
    if (bin_at + 8 + uint64_t(bin_length) > length)
      throw SceneLoadError(file, "GLB BIN chunk length " + std::to_string(bin_length) +
                                     " runs past the end of the file");
  }
  return length;
}

}  // namespace

tinygltf::Model read_gltf_file(const std::filesystem::path& file, std::vector<std::string>& warnings) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw SceneLoadError(file, "no such file");
  if (std::filesystem::is_directory(file, ec))
    throw SceneLoadError(file, "is a directory, not a glTF file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneLoadError(file, "cannot open the file for reading");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw SceneLoadError(file, "cannot read the file");
  if (bytes.empty()) throw SceneLoadError(file, "the file is empty");
  return parse_gltf_bytes(file, bytes, file.parent_path(), warnings);
}

tinygltf::Model parse_gltf_bytes(const std::filesystem::path& file, std::span<const unsigned char> bytes,
                                 const std::filesystem::path& base_folder,
                                 std::vector<std::string>& warnings) {
  if (bytes.empty()) throw SceneLoadError(file, "the file is empty");
  if (bytes.size() >= std::numeric_limits<unsigned int>::max())
    throw SceneLoadError(file, "the file is larger than 4 GiB");
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  ImageDecodeContext images{&model};
  loader.SetImageLoader(&decode_gltf_image, &images);
  std::string err, warn;
  const std::string base_dir = base_folder.string();
  bool ok = false;
  if (bytes.size() >= 4 && read_u32_le(bytes.data()) == kGlbMagic) {
    const uint32_t length = checked_glb_length(file, bytes);
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), length, base_dir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                    static_cast<unsigned int>(bytes.size()), base_dir);
  }
  if (!ok) throw SceneLoadError(file, describe_tinygltf_error(err));
  std::istringstream lines(warn);
  for (std::string line; std::getline(lines, line);)
    if (!trim(line).empty()) warnings.push_back(trim(line));
  return model;
}

}  // namespace specula::gltf
