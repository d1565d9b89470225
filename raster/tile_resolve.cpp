// Stage 4, per tile: average each pixel's ssaa x ssaa samples (a box filter over the ordered grid;
// samples nothing covers take the background) and write the caller's target: RGBA8 with sRGB
// encoded through the exact table (raster/srgb.h), or RGBA32F linear. Alpha is the covered
// fraction over the background alpha.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/frame_state.h"
#include "raster/srgb.h"

namespace specula::raster {

void resolve_tile(const Frame::State& frame, int tile, const Target& target,
                  const TileWorker::State& w) {
  const int s = frame.desc.ssaa;
  const int tile_pixels = kTileSize / s;
  const int px0 = (tile % frame.tiles_x) * tile_pixels, py0 = (tile / frame.tiles_x) * tile_pixels;
  const int px1 = std::min(px0 + tile_pixels, frame.desc.width);
  const int py1 = std::min(py0 + tile_pixels, frame.desc.height);
  const glm::vec4 bg = frame.desc.background;
  const float inv_count = 1.0f / static_cast<float>(s * s);
  auto* base = static_cast<unsigned char*>(target.pixels);
  const bool rgba8 = target.format == Target::Format::rgba8_srgb;
  const uint8_t bg8[4] = {encode_srgb8(bg.r), encode_srgb8(bg.g), encode_srgb8(bg.b),
                          static_cast<uint8_t>(std::lround(std::clamp(bg.a, 0.0f, 1.0f) * 255.0f))};

  for (int py = py0; py < py1; ++py) {
    unsigned char* row = base + static_cast<std::size_t>(py - target.first_row) * target.row_stride_bytes;
    for (int px = px0; px < px1; ++px) {
      float sum[3] = {0, 0, 0};
      int covered = 0;
      const int sy0 = (py - py0) * s, sx0 = (px - px0) * s;
      for (int sy = sy0; sy < sy0 + s; ++sy)
        for (int sx = sx0; sx < sx0 + s; ++sx) {
          const int i = sy * kTileSize + sx;
          if (w.slot[i] == kNoTriangle) continue;
          ++covered;
          for (int c = 0; c < 3; ++c) sum[c] += w.color[c][i];
        }
      if (rgba8 && covered == 0) {
        std::memcpy(row + 4 * static_cast<std::size_t>(px), bg8, 4);
        continue;
      }
      const float empty = static_cast<float>(s * s - covered);
      float rgba[4];
      for (int c = 0; c < 3; ++c) rgba[c] = (sum[c] + empty * bg[c]) * inv_count;
      rgba[3] = (static_cast<float>(covered) + empty * bg.a) * inv_count;
      if (rgba8) {
        uint8_t* out = row + 4 * static_cast<std::size_t>(px);
        for (int c = 0; c < 3; ++c) out[c] = encode_srgb8(rgba[c]);
        out[3] = static_cast<uint8_t>(std::lround(std::clamp(rgba[3], 0.0f, 1.0f) * 255.0f));
      } else {
        std::memcpy(row + 16 * static_cast<std::size_t>(px), rgba, sizeof rgba);
      }
    }
  }
}

}  // namespace specula::raster
