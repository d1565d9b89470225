// Stage 3, per tile: shade each visible sample once, in full batches of eight lanes. The
// visibility buffer's samples are grouped by draw (triangle slots are in submission order, so a
// tile's draws form a contiguous range; a counting sort groups them); lanes of a batch may come
// from different triangles of one draw, their varyings gathered from each triangle's planes.
// Source: C. Burns, W. Hunt, "The visibility buffer: a cache-friendly approach to deferred
// shading", JCGT 2(2), 2013.
#include <algorithm>

#include "raster/frame_state.h"
#include "raster/interpolate.h"
#include "shading/lanes.h"

namespace specula::raster {

void shade_tile(const Frame::State& frame, int tile, const ShaderCalls& shader,
                TileWorker::State& w) {
  if (frame.bin_empty(tile)) return;
  const int tx0 = (tile % frame.tiles_x) * kTileSize, ty0 = (tile / frame.tiles_x) * kTileSize;
  const uint32_t draw_first = frame.slot_draw[frame.bin_first_slot(tile)],
                 draw_last = frame.slot_draw[frame.bin_last_slot(tile)];

  // Visible samples, row-major within each draw.
  std::vector<int32_t>& visible = w.visible;
  visible.resize(2 * (kTileSamples + 8));  // lower half: samples; upper: sort scratch
  int num_visible = 0;
  for (int i = 0; i < kTileSamples; i += 8) {
    unsigned bits = (I8::load(&w.slot[i]) != I8(kNoTriangle)).bits();
    while (bits) {
      visible[num_visible++] = i + __builtin_ctz(bits);
      bits &= bits - 1;
    }
  }
  if (num_visible == 0) return;
  std::vector<uint32_t>& group_start = w.group_count;
  const int32_t* order = visible.data();  // the visible samples grouped by draw
  const uint32_t num_groups = draw_last - draw_first + 1;
  if (num_groups > 1) {
    group_start.assign(num_groups + 1, 0);
    for (int i = 0; i < num_visible; ++i) ++group_start[frame.slot_draw[w.slot[visible[i]]] - draw_first + 1];
    for (uint32_t g = 0; g < num_groups; ++g) group_start[g + 1] += group_start[g];
    // Sorted into the upper half of `visible`.
    int32_t* sorted = visible.data() + kTileSamples + 8;
    std::vector<uint32_t>& fill = w.group_fill;
    fill.assign(group_start.begin(), group_start.end() - 1);
    for (int i = 0; i < num_visible; ++i)
      sorted[fill[frame.slot_draw[w.slot[visible[i]]] - draw_first]++] = visible[i];
    order = sorted;
  } else {
    group_start.assign({0, static_cast<uint32_t>(num_visible)});
  }

  const int nv = frame.desc.num_varyings;
  const int stride = plane_stride(nv);
  const int record_bytes = stride * static_cast<int>(sizeof(float));
  constexpr int kPrefetchAhead = 16;  // samples
  const float ssaa = static_cast<float>(frame.desc.ssaa);
  PixelBatch& batch = w.batch;
  alignas(32) float rgb_lanes[3][8];
  for (uint32_t g = 0; g + 1 < group_start.size(); ++g) {
    const int begin = static_cast<int>(group_start[g]), end = static_cast<int>(group_start[g + 1]);
    if (begin == end) continue;
    batch.draw = frame.draws[draw_first + g].draw_id;
    for (int i = begin; i < end; i += 8) {
      const int n = std::min(8, end - i);
      // The plane records are scattered over the frame (cache misses): ask for those of the
      // batch after next while this one is shaded.
      for (int k = i + kPrefetchAhead; k < std::min(i + kPrefetchAhead + 8, end); ++k) {
        const char* record = reinterpret_cast<const char*>(
            frame.planes.data() + static_cast<std::size_t>(w.slot[order[k]]) * stride);
        for (int at = 0; at < record_bytes + 63; at += 64)
          __builtin_prefetch(record + std::min(at, record_bytes - 1));
      }
      const int32_t* index_lanes = order + i;
      // Lanes past the group's end repeat lane 0 (a valid sample; their colour is not stored).
      const I8 sample = select(M8::first(n), I8::loadu(index_lanes), I8(index_lanes[0]));
      const I8 slot = gather(w.slot, sample);
      const I8 x = (sample & I8(kTileSize - 1)) + I8(tx0);
      static_assert(kTileSize == 64, "sample index = 64 * row + column");
      const I8 y = srl(sample, 6) + I8(ty0);
      interpolate(frame.planes.data(), nv, frame.desc.needs_derivatives, ssaa, slot, x, y, batch);
      batch.mask = M8::first(n);
      F8 rgb[3];
      shader.shade(shader.shader, batch, rgb);
      if (n == 8 && index_lanes[7] - index_lanes[0] == 7) {  // eight neighbours in a row
        for (int c = 0; c < 3; ++c) rgb[c].storeu(&w.color[c][index_lanes[0]]);
      } else {
        for (int c = 0; c < 3; ++c) rgb[c].store(rgb_lanes[c]);
        for (int k = 0; k < n; ++k)
          for (int c = 0; c < 3; ++c) w.color[c][index_lanes[k]] = rgb_lanes[c][k];
      }
    }
  }
  w.stats.samples_shaded += static_cast<uint64_t>(num_visible);
}

}  // namespace specula::raster
