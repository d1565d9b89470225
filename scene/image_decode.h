// PNG and JPEG decoding for glTF images, with libpng and libjpeg-turbo (decoders hardened for
// untrusted files). The size is read from the header and checked before any pixel is decoded.
//
// Errors: an unknown format, a truncated or corrupt file, a size of 0 or beyond kMaxImageSide per
// side, or a colour type the glTF texture model has no use for (CMYK JPEG) throw
// std::runtime_error with a one-line reason (the caller adds the file and the image).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace specula {

inline constexpr int kMaxImageSide = 16384;

// Decoded samples as stored in the file (no colour-space conversion): 8-bit samples keep their
// 0..255 values, 16-bit PNG samples their 0..65535 values; rows top to bottom, channels
// interleaved (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA; palettes and tRNS are expanded).
struct DecodedImage {
  int width = 0, height = 0, channels = 0;
  int bits = 8;  // 8 or 16
  std::vector<uint16_t> samples;  // width * height * channels
};

// The size from the header only (nothing decoded). Throws as above.
struct ImageHeader {
  int width = 0, height = 0;
};
ImageHeader read_image_header(std::span<const unsigned char> bytes);

// Decodes a PNG or JPEG (told by its signature). Call read_image_header first to refuse a size
// before paying for its pixels.
DecodedImage decode_image_bytes(std::span<const unsigned char> bytes);

}  // namespace specula
