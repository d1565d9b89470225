// Writes an RGBA8 image as a binary PPM (P6: RGB, alpha dropped), so the examples need no image
// library. Returns false when the file cannot be written.
#pragma once

#include <cstdint>
#include <cstdio>
#include <vector>

inline bool write_ppm(const char* path, const std::vector<uint8_t>& rgba, int width, int height) {
  std::FILE* f = std::fopen(path, "wb");
  if (!f) return false;
  std::fprintf(f, "P6\n%d %d\n255\n", width, height);
  for (std::size_t i = 0; i < rgba.size(); i += 4) std::fwrite(&rgba[i], 1, 3, f);
  return std::fclose(f) == 0;
}
