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

  const int nv = frame.desc.num_varyings;
  const int stride = plane_stride(nv);
  const int record_bytes = stride * static_cast<int>(sizeof(float));
  // Plane record addresses as integers: a prefetch may be aimed at a record that does not exist
  // (slot kNoTriangle), which is harmless for a prefetch but not a valid pointer.
  const uintptr_t planes_at = reinterpret_cast<uintptr_t>(frame.planes.data());
  const uintptr_t record_last = static_cast<uintptr_t>(record_bytes - 1);

  // Visible samples, row-major, and their slots: `sample` and `slot` (+ sorted copies of both
  // when the tile has several draws), branch-free (a bit loop mispredicts once per 8 samples).
  // Every sample's plane record is prefetched here, so that the fetches of the whole tile overlap
  // instead of each batch waiting for its own (the records are scattered over the frame; most of
  // these prefetches hit lines already asked for and cost a load slot).
  std::vector<int32_t>& visible = w.visible;
  constexpr int kListSize = kTileSamples + 8;
  visible.resize(4 * kListSize);
  int32_t* sample = visible.data();
  int32_t* slot = sample + kListSize;
  int num_visible = 0;
  auto prefetch_record = [&](int32_t t) {
    const uintptr_t record = planes_at + static_cast<uintptr_t>(static_cast<intptr_t>(t) * record_bytes);
    __builtin_prefetch(reinterpret_cast<const void*>(record));
    __builtin_prefetch(reinterpret_cast<const void*>(record + record_last));
  };
  for (int i = 0; i < kTileSamples; i += 8) {
    const I8 slots = I8::load(&w.slot[i]);
    const int32_t first = w.slot[i];
    if (all(slots == I8(first)) && first != kNoTriangle) {  // eight samples of one triangle
      (I8::step() + I8(i)).storeu(&sample[num_visible]);
      slots.storeu(&slot[num_visible]);
      prefetch_record(first);
      num_visible += 8;
      continue;
    }
    for (int k = i; k < i + 8; ++k) {
      const int32_t t = w.slot[k];
      sample[num_visible] = k;
      slot[num_visible] = t;
      prefetch_record(t);
      num_visible += t != kNoTriangle;
    }
  }
  if (num_visible == 0) return;
  std::vector<uint32_t>& group_start = w.group_count;
  const uint32_t num_groups = draw_last - draw_first + 1;
  if (num_groups > 1) {  // group by draw: a counting sort into the upper half of `visible`
    group_start.assign(num_groups + 1, 0);
    for (int i = 0; i < num_visible; ++i) ++group_start[frame.slot_draw[slot[i]] - draw_first + 1];
    for (uint32_t g = 0; g < num_groups; ++g) group_start[g + 1] += group_start[g];
    int32_t* sorted_sample = slot + kListSize;
    int32_t* sorted_slot = sorted_sample + kListSize;
    std::vector<uint32_t>& fill = w.group_fill;
    fill.assign(group_start.begin(), group_start.end() - 1);
    for (int i = 0; i < num_visible; ++i) {
      const uint32_t at = fill[frame.slot_draw[slot[i]] - draw_first]++;
      sorted_sample[at] = sample[i];
      sorted_slot[at] = slot[i];
    }
    sample = sorted_sample;
    slot = sorted_slot;
  } else {
    group_start.assign({0, static_cast<uint32_t>(num_visible)});
  }

  const float ssaa = static_cast<float>(frame.desc.ssaa);
  PixelBatch& batch = w.batch;
  alignas(32) float rgb_lanes[3][8];
  for (uint32_t g = 0; g + 1 < group_start.size(); ++g) {
    const int begin = static_cast<int>(group_start[g]), end = static_cast<int>(group_start[g + 1]);
    if (begin == end) continue;
    batch.draw = frame.draws[draw_first + g].draw_id;
    for (int i = begin; i < end; i += 8) {
      const int n = std::min(8, end - i);
      const int32_t* index_lanes = sample + i;
      // Lanes past the group's end repeat lane 0 (a valid sample; their colour is not stored).
      const M8 lanes = M8::first(n);
      const I8 at = select(lanes, I8::loadu(index_lanes), I8(index_lanes[0]));
      const I8 triangle = select(lanes, I8::loadu(slot + i), I8(slot[i]));
      const I8 x = (at & I8(kTileSize - 1)) + I8(tx0);
      static_assert(kTileSize == 64, "sample index = 64 * row + column");
      const I8 y = srl(at, 6) + I8(ty0);
      interpolate(frame.planes.data(), nv, frame.desc.needs_derivatives, ssaa, triangle, x, y, batch);
      batch.mask = lanes;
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
