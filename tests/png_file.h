// Test helper for the CLI tests that check charts: the size of a PNG file, read from its
// signature and IHDR chunk, when the file is a complete PNG (it also ends with the IEND chunk).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

namespace specula::test {

struct PngSize {
  uint32_t width = 0, height = 0;
};

// nullopt when `path` is not a complete PNG (missing, truncated, or another format).
inline std::optional<PngSize> read_png_size(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string signature = "\x89PNG\r\n\x1a\n";
  const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  if (bytes.size() < 33 + iend.size() || bytes.compare(0, 8, signature) != 0 ||
      bytes.compare(12, 4, "IHDR") != 0 || bytes.compare(bytes.size() - iend.size(), iend.size(), iend) != 0)
    return std::nullopt;
  auto be32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return PngSize{be32(16), be32(20)};
}

}  // namespace specula::test
