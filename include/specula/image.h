// Memory the caller owns, that a render writes into.
#pragma once

#include <cstddef>
#include <cstdint>

namespace specula {

enum class PixelFormat : uint8_t {
  rgba8_srgb,      // 4 bytes per pixel: R, G, B sRGB-encoded (exact table), A linear
  rgba32f_linear,  // 4 floats per pixel, linear
};

// An image of width x height pixels, rows top to bottom, `row_stride_bytes` apart (>= width times
// the pixel size; rows may be padded). The renderer writes every pixel of the view and nothing
// outside it. Pixel values (both formats), per pixel with S samples (ssaa x ssaa):
//   rgb   = (sum over covered samples of the shaded colour + (S - covered) * background.rgb) / S
//   alpha = (covered + (S - covered) * background.a) / S
// so with a transparent black background (0, 0, 0, 0) the colour is premultiplied by coverage: a
// pixel half covered by a white triangle under ssaa 2 is (0.5, 0.5, 0.5, 0.5) linear (RGBA8:
// sRGB(0.5) = 188, alpha 128).
struct ImageView {
  void* pixels = nullptr;
  int width = 0, height = 0;
  std::size_t row_stride_bytes = 0;
  PixelFormat format = PixelFormat::rgba8_srgb;
};

// An optional depth image of the same width and height as the colour view, one float per pixel:
// the reversed-Z depth (w - z) / (2w) of the pixel's nearest covered sample, where z and w are
// the sample's clip coordinates under the camera's OpenGL-style projection: 1 at the near plane,
// 0 at the far plane (and at infinity), 0 where no sample is covered.
struct DepthView {
  float* depth = nullptr;
  int width = 0, height = 0;
  std::size_t row_stride_bytes = 0;  // >= width * 4
};

// Bytes per pixel of a format.
constexpr std::size_t bytes_per_pixel(PixelFormat f) { return f == PixelFormat::rgba8_srgb ? 4 : 16; }

}  // namespace specula
