// Stage 4, per tile: average each pixel's ssaa x ssaa samples (a box filter over the ordered grid;
// samples nothing covers take the background) and write the caller's target: RGBA8 with sRGB
// encoded through the exact table (raster/srgb.h), or RGBA32F linear. Alpha is the covered
// fraction over the background alpha. Eight pixels of a row at a time.
#include <algorithm>
#include <bit>
#include <cstring>

#include "raster/frame_state.h"
#include "raster/tile_buffers.h"
#include "raster/tile_passes.h"
#include "raster/lane_pack.h"
#include "raster/srgb.h"
#include "shading/lanes.h"

namespace specula::raster {

namespace {

// The common case on its own, so that its loop keeps everything in registers: ssaa 1 into RGBA8.
// The colour buffer holds the covered samples packed in row-major order (tile_shade.cpp):
// `packed` counts the covered samples before the current eight. Samples outside the image are
// never covered (setup clamps triangles to the sample grid), so skipping them keeps the count.
void resolve_packed_rgba8(const Frame::State& frame, int tile, const Target& target,
                          const TileWorker::State& w) {
  const int px0 = (tile % frame.tiles_x) * kTileSize, py0 = (tile / frame.tiles_x) * kTileSize;
  const int nx = std::min(kTileSize, frame.desc.width - px0);
  const int ny = std::min(kTileSize, frame.desc.height - py0);
  const glm::vec4 bg = frame.desc.background;
  const Srgb8Encoder srgb8;
  const I8 a = to_int_nearest(F8(std::clamp(bg.a, 0.0f, 1.0f)) * F8(255.0f));
  const I8 background =
      srgb8(F8(bg.r)) | (srgb8(F8(bg.g)) << 8) | (srgb8(F8(bg.b)) << 16) | (a << 24);
  const I8 opaque(static_cast<int32_t>(0xff000000u));  // alpha 255: covered
  const float* red = w.color[0];
  const float* green = w.color[1];
  const float* blue = w.color[2];
  unsigned char* first_row = static_cast<unsigned char*>(target.pixels) +
                             static_cast<std::size_t>(py0 - target.first_row) * target.row_stride_bytes;
  for (int y = 0; y < ny; ++y) {
    int32_t* out = reinterpret_cast<int32_t*>(first_row + static_cast<std::size_t>(y) * target.row_stride_bytes) + px0;
    const float* depth = w.depth + y * kTileSize;  // 8 samples past the row: padding
    for (int x = 0; x < nx; x += 8) {
      const M8 covered = F8::loadu(depth + x) != F8(kNoDepth);
      I8 pixels = background;
      if (const unsigned bits = covered.bits(); bits != 0) {
        const I8 unpack = unpack_index(bits);
        const I8 code = srgb8(permute(F8::loadu(red), unpack)) |
                        (srgb8(permute(F8::loadu(green), unpack)) << 8) |
                        (srgb8(permute(F8::loadu(blue), unpack)) << 16) | opaque;
        pixels = select(covered, code, background);
        const int n = std::popcount(bits);
        red += n, green += n, blue += n;
      }
      if (x + 8 <= nx) {
        pixels.storeu(out + x);
      } else {  // no store past the image's last pixel
        alignas(32) int32_t lanes[8];
        pixels.store(lanes);
        std::memcpy(out + x, lanes, 4 * static_cast<std::size_t>(nx - x));
      }
    }
  }
}

// The depth image of a tile: per pixel the largest (nearest) of its samples' depths, 0 where
// none is covered. Scalar: an optional output, off the colour path.
void resolve_depth(const Frame::State& frame, int tile, const Target& target,
                   const TileWorker::State& w) {
  const int s = frame.desc.ssaa;
  const int tile_pixels = kTileSize / s;
  const int px0 = (tile % frame.tiles_x) * tile_pixels, py0 = (tile / frame.tiles_x) * tile_pixels;
  const int px1 = std::min(px0 + tile_pixels, frame.desc.width);
  const int py1 = std::min(py0 + tile_pixels, frame.desc.height);
  auto* base = reinterpret_cast<unsigned char*>(target.depth);
  for (int py = py0; py < py1; ++py) {
    float* row = reinterpret_cast<float*>(
        base + static_cast<std::size_t>(py - target.first_row) * target.depth_row_stride_bytes);
    for (int px = px0; px < px1; ++px) {
      float nearest = 0.0f;
      for (int sy = 0; sy < s; ++sy)
        for (int sx = 0; sx < s; ++sx) {
          const float d = w.depth[((py - py0) * s + sy) * kTileSize + (px - px0) * s + sx];
          if (d != kNoDepth) nearest = std::max(nearest, d);
        }
      row[px] = nearest;
    }
  }
}

}  // namespace

void resolve_tile(const Frame::State& frame, int tile, const Target& target,
                  const TileWorker::State& w) {
  if (target.depth) resolve_depth(frame, tile, target, w);
  const int s = frame.desc.ssaa;
  if (s == 1 && target.format == Target::Format::rgba8_srgb) {
    resolve_packed_rgba8(frame, tile, target, w);
    return;
  }
  const int tile_pixels = kTileSize / s;
  const int px0 = (tile % frame.tiles_x) * tile_pixels, py0 = (tile / frame.tiles_x) * tile_pixels;
  const int px1 = std::min(px0 + tile_pixels, frame.desc.width);
  const int py1 = std::min(py0 + tile_pixels, frame.desc.height);
  const glm::vec4 bg = frame.desc.background;
  const F8 inv_count(1.0f / static_cast<float>(s * s));
  auto* base = static_cast<unsigned char*>(target.pixels);
  const bool rgba8 = target.format == Target::Format::rgba8_srgb;
  const Srgb8Encoder srgb8;

  // At ssaa 1 (here: float output) the colour buffer holds the covered samples packed in
  // row-major order, as in resolve_packed_rgba8.
  int packed = 0;
  for (int py = py0; py < py1; ++py) {
    unsigned char* row = base + static_cast<std::size_t>(py - target.first_row) * target.row_stride_bytes;
    for (int px = px0; px < px1; px += 8) {
      const int n = std::min(8, px1 - px);
      F8 rgba[4];
      if (s == 1) {
        const int i = (py - py0) * kTileSize + (px - px0);  // 8 samples past the row: padding
        const M8 covered = F8::loadu(&w.depth[i]) != F8(kNoDepth);
        const I8 unpack = unpack_index(covered.bits());
        for (int c = 0; c < 3; ++c)
          rgba[c] = select(covered, permute(F8::loadu(&w.color[c][packed]), unpack), F8(bg[c]));
        rgba[3] = select(covered, F8(1.0f), F8(bg.a));
        packed += count(covered);
      } else {
        // Sum the s x s samples of each of the 8 pixels: lane k is pixel px + k. A sample row of
        // 8 pixels is 8 s consecutive samples (inside the tile row): read whole, summed in adjacent
        // pairs (s = 2) or pairs of pairs (s = 4), rows added in order.
        F8 sum[3] = {F8(0.0f), F8(0.0f), F8(0.0f)}, covered(0.0f);
        // Lane k of the sum of the s (2 or 4) parts of 8 consecutive samples: pixel k's s samples.
        auto pixel_sums = [s](const F8* part) {
          const F8 pairs = add_adjacent_pairs(part[0], part[1]);
          return s == 2 ? pairs : add_adjacent_pairs(pairs, add_adjacent_pairs(part[2], part[3]));
        };
        for (int sy = 0; sy < s; ++sy) {
          const int first = ((py - py0) * s + sy) * kTileSize + (px - px0) * s;
          M8 hit[4];
          F8 part[4];
          for (int k = 0; k < s; ++k) {
            hit[k] = F8::load(&w.depth[first + 8 * k]) != F8(kNoDepth);
            part[k] = mask_to_zero(hit[k], F8(1.0f));
          }
          covered += pixel_sums(part);
          for (int c = 0; c < 3; ++c) {
            for (int k = 0; k < s; ++k) part[k] = mask_to_zero(hit[k], F8::load(&w.color[c][first + 8 * k]));
            sum[c] += pixel_sums(part);
          }
        }
        const F8 empty = F8(static_cast<float>(s * s)) - covered;
        for (int c = 0; c < 3; ++c) rgba[c] = fma(empty, F8(bg[c]), sum[c]) * inv_count;
        rgba[3] = fma(empty, F8(bg.a), covered) * inv_count;
      }
      if (rgba8) {
        const I8 alpha = to_int_nearest(min(max(rgba[3], F8(0.0f)), F8(1.0f)) * F8(255.0f));
        const I8 pixels = srgb8(rgba[0]) | (srgb8(rgba[1]) << 8) | (srgb8(rgba[2]) << 16) | (alpha << 24);
        unsigned char* out = row + 4 * static_cast<std::size_t>(px);
        if (n == 8) {
          pixels.storeu(reinterpret_cast<int32_t*>(out));
        } else {  // no store past the image's last pixel
          alignas(32) int32_t lanes[8];
          pixels.store(lanes);
          std::memcpy(out, lanes, 4 * static_cast<std::size_t>(n));
        }
      } else {
        alignas(32) float c[4][8];
        for (int k = 0; k < 4; ++k) rgba[k].store(c[k]);
        float* out = reinterpret_cast<float*>(row) + 4 * static_cast<std::size_t>(px);
        for (int k = 0; k < n; ++k)
          for (int ch = 0; ch < 4; ++ch) out[4 * k + ch] = c[ch][k];
      }
    }
  }
}

}  // namespace specula::raster
