// Stage 3, per tile: shade each visible sample once, in full batches of eight lanes. The
// visibility buffer's samples are grouped by draw (triangle slots are in submission order, so a
// tile's draws form a contiguous range; a counting sort groups them); lanes of a batch may come
// from different triangles of one draw, their varyings gathered from each triangle's planes.
// Colours go to TileWorker::State::color: at ssaa 1 packed in the order of the visible samples
// (row-major; resolve_tile unpacks them, so no scatter), at ssaa > 1 by sample index.
// Source: C. Burns, W. Hunt, "The visibility buffer: a cache-friendly approach to deferred
// shading", JCGT 2(2), 2013.
#include <algorithm>

#include "raster/frame_state.h"
#include "raster/tile_buffers.h"
#include "raster/tile_passes.h"
#include "raster/lane_pack.h"
#include "shading/lanes.h"

namespace specula::raster {

// The plane records the shade pass of `tile` reads (the first plane_fields(nv) floats of each
// binned triangle's): they are scattered over the frame, so their fetches are started together
// instead of each batch waiting for its own. Triangles with no visible sample are prefetched too
// (a bin entry is much cheaper to walk than the samples). Every cache line of those floats: one
// with 3 varyings (a 64-byte record on a 64-byte line), two for 6 (96 bytes from a 32-byte
// boundary).
void prefetch_shade_records(const Frame::State& frame, int tile) {
  if (tile >= frame.num_tiles() || frame.bins.empty(tile)) return;
  const int nv = frame.desc.num_varyings, stride = plane_stride(nv);
  const float* planes = frame.planes.data();
  const std::uintptr_t bytes = static_cast<std::uintptr_t>(plane_fields(nv)) * sizeof(float);
  constexpr std::uintptr_t kLine = 64;
  for (const uint32_t s : frame.bins.of(tile)) {
    const auto record = reinterpret_cast<std::uintptr_t>(planes + static_cast<std::size_t>(s) * stride);
    for (std::uintptr_t line = record & ~(kLine - 1); line < record + bytes; line += kLine)
      __builtin_prefetch(reinterpret_cast<const void*>(line));
  }
}

void shade_tile(const Frame::State& frame, int tile, const ShaderCalls& shader,
                TileWorker::State& w) {
  if (frame.bins.empty(tile)) return;
  const int tx0 = (tile % frame.tiles_x) * kTileSize, ty0 = (tile / frame.tiles_x) * kTileSize;
  const uint32_t draw_first = frame.slot_draw[frame.bins.first_slot(tile)],
                 draw_last = frame.slot_draw[frame.bins.last_slot(tile)];

  // Again, though the tile loop prefetched these records one tile ahead: by now the resolve and
  // the raster pass have pushed many out of L1 into L2, and this brings them back before the
  // batches need them (it also covers a range's first tile, which nothing prefetched).
  prefetch_shade_records(frame, tile);

  // Visible samples, row-major: `sample` (index in the tile), `slot` and `depth` (its bits),
  // eight samples at a time left-packed by the covered mask (branch-free: a bit loop mispredicts
  // once per 8 samples). Packing the depth here costs a permute per 8 samples where reading it
  // per batch would cost a gather.
  std::vector<int32_t>& visible = w.visible;
  constexpr int kListSize = kTileSamples + 8;  // +8: a full-width store at the list's end
  visible.resize(7 * kListSize);
  int32_t* sample = visible.data();
  int32_t* slot = sample + kListSize;
  int32_t* depth = slot + kListSize;
  int num_visible = 0;
  for (int i = 0; i < kTileSamples; i += 8) {
    const F8 z = F8::load(&w.depth[i]);
    const M8 covered = z != F8(kNoDepth);
    const I8 pack = pack_index(covered.bits());
    permute(I8::step() + I8(i), pack).storeu(&sample[num_visible]);
    permute(I8::load(&w.slot[i]), pack).storeu(&slot[num_visible]);
    permute(as_int(z), pack).storeu(&depth[num_visible]);
    num_visible += count(covered);
  }
  if (num_visible == 0) return;

  // Where each visible sample's colour goes: at ssaa 1 the colour buffer holds the visible samples
  // in row-major order (entry v is the v-th visible sample; resolve_tile unpacks them), at ssaa >
  // 1 it is indexed by sample. `dest` lists the entries of the (sorted) samples; null: entry i.
  const bool packed_colour = frame.desc.ssaa == 1;
  const int32_t* dest = packed_colour ? nullptr : sample;

  std::vector<uint32_t>& group_start = w.group_count;
  const uint32_t num_groups = draw_last - draw_first + 1;
  if (num_groups > 1) {  // group by draw: a counting sort into the upper part of `visible`
    group_start.assign(num_groups + 1, 0);
    for (int i = 0; i < num_visible; ++i) ++group_start[frame.slot_draw[slot[i]] - draw_first + 1];
    for (uint32_t g = 0; g < num_groups; ++g) group_start[g + 1] += group_start[g];
    int32_t* sorted_sample = depth + kListSize;
    int32_t* sorted_slot = sorted_sample + kListSize;
    int32_t* sorted_depth = sorted_slot + kListSize;
    int32_t* sorted_dest = sorted_depth + kListSize;
    std::vector<uint32_t>& fill = w.group_fill;
    fill.assign(group_start.begin(), group_start.end() - 1);
    for (int i = 0; i < num_visible; ++i) {
      const uint32_t at = fill[frame.slot_draw[slot[i]] - draw_first]++;
      sorted_sample[at] = sample[i];
      sorted_slot[at] = slot[i];
      sorted_depth[at] = depth[i];
      sorted_dest[at] = packed_colour ? i : sample[i];
    }
    sample = sorted_sample;
    slot = sorted_slot;
    depth = sorted_depth;
    dest = sorted_dest;
  } else {
    group_start.assign({0, static_cast<uint32_t>(num_visible)});
  }

  // Each draw's group (list entries [group_start[g], group_start[g + 1]), draw draw_first + g)
  // through the shader's loop (shade_group.h): one call per group.
  static_assert(kTileSize == 64, "shade_group.h: sample index = 64 * row + column");
  ShadeGroup group;
  group.planes = frame.planes.data();
  group.num_varyings = frame.desc.num_varyings;
  group.derivatives = frame.desc.needs_derivatives;
  group.ssaa = static_cast<float>(frame.desc.ssaa);
  group.sample = sample, group.slot = slot, group.depth = depth, group.dest = dest;
  group.tx0 = tx0, group.ty0 = ty0;
  for (int c = 0; c < 3; ++c) group.color[c] = w.color[c];
  for (uint32_t g = 0; g + 1 < group_start.size(); ++g) {
    group.begin = static_cast<int>(group_start[g]), group.end = static_cast<int>(group_start[g + 1]);
    if (group.begin == group.end) continue;
    group.draw = frame.draws[draw_first + g].draw_id;
    shader.shade_group(shader.shader, group);
  }
  w.stats.samples_shaded += static_cast<uint64_t>(num_visible);
}

}  // namespace specula::raster
