// Frame: validation, stage 1 (vertices to screen, clipping, setup, binning) and the per-tile
// driver of stages 2-4 (see frame.h).
#include "raster/frame.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "raster/clip.h"
#include "raster/frame_state.h"
#include "raster/snap.h"
#include "raster/triangle_setup.h"

namespace specula::raster {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Asks Linux to back the 2 MiB-aligned part of a large array with transparent huge pages (where
// the system allows it per region: THP "madvise"): a fresh frame of a 1M-triangle scene touches
// tens of MiB of new pages, and one fault per 4 KiB page cost more than the set-up itself.
// Resizes v to n elements, and advises when that moved it to new memory.
template <class Vector>
void resize_on_huge_pages(Vector& v, std::size_t n) {
  const auto* before = v.data();
  v.resize(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (v.data() == before) return;
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t end = begin + v.capacity() * sizeof(typename Vector::value_type);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = end & ~(kHuge - 1);
  if (first < last) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)before;
#endif
}

}  // namespace

FrameStats& FrameStats::operator+=(const FrameStats& o) {
  triangles_in += o.triangles_in;
  triangles_invalid += o.triangles_invalid;
  triangles_culled += o.triangles_culled;
  triangles_clipped += o.triangles_clipped;
  triangles_rasterized += o.triangles_rasterized;
  samples_depth_passed += o.samples_depth_passed;
  samples_shaded += o.samples_shaded;
  setup_seconds += o.setup_seconds;
  raster_seconds += o.raster_seconds;
  shade_seconds += o.shade_seconds;
  resolve_seconds += o.resolve_seconds;
  return *this;
}

TileWorker::TileWorker() : state_(std::make_unique<State>()) {}
TileWorker::~TileWorker() = default;
TileWorker::TileWorker(TileWorker&&) noexcept = default;
TileWorker& TileWorker::operator=(TileWorker&&) noexcept = default;
const FrameStats& TileWorker::stats() const { return state_->stats; }
void TileWorker::reset_stats() { state_->stats = FrameStats{}; }

Frame::Frame(const FrameDesc& desc) : state_(std::make_unique<State>()) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("raster frame: " + what); };
  if (desc.ssaa != 1 && desc.ssaa != 2 && desc.ssaa != 4)
    fail("ssaa must be 1, 2 or 4, not " + std::to_string(desc.ssaa));
  if (desc.width < 1 || desc.height < 1 || desc.width > kMaxViewport || desc.height > kMaxViewport)
    fail("image size " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
         " is outside 1.." + std::to_string(kMaxViewport));
  if (desc.width * desc.ssaa > kMaxViewport || desc.height * desc.ssaa > kMaxViewport)
    fail("image size times ssaa " + std::to_string(desc.ssaa) + " exceeds " +
         std::to_string(kMaxViewport) + " samples per side");
  if (desc.num_varyings < 0 || desc.num_varyings > kMaxVaryings)
    fail("num_varyings " + std::to_string(desc.num_varyings) + " is outside 0.." +
         std::to_string(kMaxVaryings));
  State& s = *state_;
  s.desc = desc;
  s.viewport = {desc.width * desc.ssaa, desc.height * desc.ssaa};
  s.tiles_x = (s.viewport.width + kTileSize - 1) / kTileSize;
  s.tiles_y = (s.viewport.height + kTileSize - 1) / kTileSize;
  s.bin_start.assign(static_cast<std::size_t>(s.num_tiles()) + 1, 0);
  s.scratch.bin_count.assign(static_cast<std::size_t>(s.num_tiles()), 0);
}

Frame::~Frame() = default;
Frame::Frame(Frame&&) noexcept = default;
Frame& Frame::operator=(Frame&&) noexcept = default;

const FrameDesc& Frame::desc() const { return state_->desc; }

void Frame::reset() {
  State& s = *state_;
  s.pending.clear();
  s.draws.clear();
  s.slot_draw.clear();
  s.planes.clear();
  s.triangles.clear();
  s.bin_slots.clear();
  std::fill(s.bin_start.begin(), s.bin_start.end(), 0);
  s.stats = FrameStats{};
}
int Frame::tiles_x() const { return state_->tiles_x; }
int Frame::tiles_y() const { return state_->tiles_y; }
const FrameStats& Frame::stats() const { return state_->stats; }
void Frame::merge_stats(const FrameStats& worker_stats) { state_->stats += worker_stats; }

void Frame::add_draw(const DrawInput& draw) {
  // Vertex indices live in int32 lanes (setup gathers them as int32; see DrawSetup::run).
  constexpr std::size_t kMaxVertices = std::numeric_limits<int32_t>::max();
  if (draw.positions.size() > kMaxVertices)
    throw std::invalid_argument("raster frame: draw " + std::to_string(draw.draw_id) + " has " +
                                std::to_string(draw.positions.size()) + " vertices, at most " +
                                std::to_string(kMaxVertices));
  const std::size_t nv = static_cast<std::size_t>(state_->desc.num_varyings);
  if (draw.varyings.size() < nv * draw.positions.size())
    throw std::invalid_argument("raster frame: draw " + std::to_string(draw.draw_id) + " has " +
                                std::to_string(draw.varyings.size()) + " varying floats, needs " +
                                std::to_string(nv * draw.positions.size()));
  state_->pending.push_back(draw);
}

namespace {

// Stage 1 for one draw: its triangles eight at a time, straight into the frame's arrays.
class DrawSetup {
 public:
  DrawSetup(Frame::State& s, const DrawInput& draw, const ClipVolume& volume, std::size_t& used)
      : s_(s), draw_(draw), volume_(volume), used_(used),
        entries_(s.scratch.bin_entries.size()), nv_(s.desc.num_varyings), stride_(plane_stride(nv_)),
        setup_{s.viewport, draw.cull, draw.front_ccw, static_cast<uint32_t>(s.draws.size() - 1),
               draw.needs_discard} {}

  void run() {
    PrepareScratch& scratch = s_.scratch;
    const std::size_t num_vertices = draw_.positions.size();
    const std::size_t num_triangles = draw_.indices.size() / 3;
    entry_room(num_triangles + 16);  // about one entry per small triangle; grown when needed
    // Vertices: outcode, and the snapped position of those inside every plane.
    scratch.screen.resize(num_vertices);
    scratch.outcode.resize(num_vertices);
    classify_and_snap(draw_.positions, volume_, s_.viewport, scratch.outcode.data(),
                      scratch.screen.vertex.data(),
                      draw_.varyings.first(static_cast<std::size_t>(nv_) * num_vertices));
    const SetupVertices screen = scratch.screen.view(nv_, draw_.varyings.data());
    const int32_t* outcode = reinterpret_cast<const int32_t*>(scratch.outcode.data());
    // Vertex indices are gathered as int32 (positions.size() < 2^31): an index >= 2^31 reads as
    // negative, so (i >= 0 && i < n) is the unsigned test i < n.
    const I8 n(static_cast<int32_t>(num_vertices));
    const I8 step3 = I8::step() * I8(3);
    auto in_range = [&](I8 i) { return (i >= I8(0)) & (i < n); };
    for (std::size_t t0 = 0; t0 < num_triangles; t0 += 8) {
      const M8 lanes = M8::first(static_cast<int>(std::min<std::size_t>(8, num_triangles - t0)));
      const int32_t* index = reinterpret_cast<const int32_t*>(&draw_.indices[3 * t0]);
      I8 triple[3];  // vertex indices 0, 1, 2 of each lane's triangle
      if (t0 + 8 <= num_triangles)
        load_records3(index, triple);
      else
        for (int k = 0; k < 3; ++k) triple[k] = gather_masked(index, step3 + I8(k), lanes, I8(0));
      const M8 valid = lanes & in_range(triple[0]) & in_range(triple[1]) & in_range(triple[2]);
      if (none(valid)) {
        s_.stats.triangles_invalid += count(lanes);
        continue;
      }
      const I8 i0 = select(valid, triple[0], I8(0)), i1 = select(valid, triple[1], I8(0)),
               i2 = select(valid, triple[2], I8(0));
      // The records flag the vertices outside a plane (inv_w = -1, see classify_and_snap): only a
      // batch with such a vertex gathers their outcodes.
      SetupRecords records;
      load_setup_records(screen, i0, i1, i2, records);
      const I8 flagged = as_int(records.vertex[0][3]) | as_int(records.vertex[1][3]) |
                         as_int(records.vertex[2][3]);  // sign bit
      M8 inside = valid, clip = M8::first(0);
      if (any(valid & (flagged < I8(0)))) [[unlikely]] {
        const I8 c0 = gather_masked(outcode, i0, valid, I8(0)), c1 = gather_masked(outcode, i1, valid, I8(0)),
                 c2 = gather_masked(outcode, i2, valid, I8(0));
        const I8 any_out = c0 | c1 | c2, all_out = c0 & c1 & c2;
        // kClipInvalid is the sign bit.
        const M8 invalid = valid & (any_out < I8(0));
        const M8 ok = andnot(valid, invalid);
        const M8 outside = ok & (all_out != I8(0));  // entirely outside one plane
        inside = ok & (any_out == I8(0));
        clip = andnot(andnot(ok, outside), inside);
        s_.stats.triangles_invalid += count(invalid);
        s_.stats.triangles_culled += count(outside);
      }
      s_.stats.triangles_invalid += count(andnot(lanes, valid));
      if (none(clip)) {
        emit(screen, records, i0, i1, i2, inside);
        continue;
      }
      // Clipped triangles' pieces take their place in submission order.
      unsigned inside_bits = inside.bits(), clip_bits = clip.bits();
      for (; clip_bits != 0; clip_bits &= clip_bits - 1) {
        const int lane = __builtin_ctz(clip_bits);
        const unsigned before = (1u << lane) - 1;
        emit(screen, records, i0, i1, i2, M8::from_bits(inside_bits & before));
        inside_bits &= ~before;
        clip_and_emit(&draw_.indices[3 * (t0 + lane)]);
      }
      emit(screen, records, i0, i1, i2, M8::from_bits(inside_bits));
    }
    scratch.bin_entries.resize(entries_);
  }

 private:
  // Sets up the triangles of `active` and gives the kept ones the frame's next slots and bins.
  // records: load_setup_records(vertices, i0, i1, i2).
  void emit(const SetupVertices& vertices, const SetupRecords& records, I8 i0, I8 i1, I8 i2, M8 active) {
    const int candidates = count(active);
    if (candidates == 0) return;
    if (used_ + candidates > s_.triangles.size()) grow(used_ + candidates);
    RasterTriangle* out = &s_.triangles[used_];
    I8 box[2];
    const unsigned kept_bits = setup_triangles(vertices, records, i0, i1, i2, active, setup_,
                                               static_cast<uint32_t>(used_), out,
                                               &s_.planes[used_ * stride_], box);
    const int kept = __builtin_popcount(kept_bits);
    s_.stats.triangles_culled += candidates - kept;
    s_.stats.triangles_rasterized += kept;
    if (kept == 0) return;
    std::fill_n(&s_.slot_draw[used_], kept, setup_.draw);
    bin_batch(out, kept_bits, box);
    used_ += kept;
  }

  // Room for `need` slots (only clipping can need more than prepare() sized for).
  void grow(std::size_t need) {
    need = std::max(need, 2 * s_.triangles.size());
    resize_on_huge_pages(s_.triangles, need);
    resize_on_huge_pages(s_.planes, need * stride_);
    s_.slot_draw.resize(need);
  }

  void clip_and_emit(const uint32_t* idx) {
    ++s_.stats.triangles_clipped;
    unsigned planes = 0;
    ClipVertex corner[3];
    for (int k = 0; k < 3; ++k) {
      planes |= s_.scratch.outcode[idx[k]];
      corner[k].position = glm::dvec4(draw_.positions[idx[k]]);
      for (int j = 0; j < nv_; ++j)
        corner[k].attribute[j] = draw_.varyings[static_cast<std::size_t>(idx[k]) * nv_ + j];
    }
    ClipVertex poly[kMaxClipVertices];
    const int n = clip_triangle(volume_, corner, nv_, planes, poly);
    if (n == 0) {
      ++s_.stats.triangles_culled;
      return;
    }
    // The polygon as a fan (0, i+1, i+2): at most kMaxClipVertices - 2 = 8 pieces, one batch.
    static_assert(kMaxClipVertices - 2 <= 8);
    ScreenVertices& clipped = s_.scratch.clipped;
    clipped.resize(0);
    clipped.varyings.clear();
    for (int i = 0; i < n; ++i) {
      clipped.push(snap_vertex(poly[i].position, s_.viewport));
      for (int j = 0; j < nv_; ++j) clipped.varyings.push_back(static_cast<float>(poly[i].attribute[j]));
    }
    const SetupVertices fan = clipped.view(nv_, clipped.varyings.data());
    const I8 i1 = min(I8::step() + I8(1), I8(n - 1)), i2 = min(I8::step() + I8(2), I8(n - 1));
    SetupRecords records;
    load_setup_records(fan, I8(0), i1, i2, records);
    emit(fan, records, I8(0), i1, i2, M8::first(n - 2));
  }

  // Room for n more bin entries after the entries_ written; returns where the next one goes.
  uint64_t* entry_room(std::size_t n) {
    UninitializedVector<uint64_t>& entries = s_.scratch.bin_entries;
    if (entries_ + n > entries.size()) [[unlikely]] grow_entries(n);
    return entries.data() + entries_;
  }
  // Grows into the capacity when it suffices, else to twice the capacity. Not from size(): run()
  // trims the vector to the entries written at the end of each draw, so growing from its size
  // reallocated and copied every entry once per draw (a 50-draw, 1M-triangle scene: 3x the
  // prepare time).
  [[gnu::noinline]] void grow_entries(std::size_t n) {
    UninitializedVector<uint64_t>& entries = s_.scratch.bin_entries;
    std::size_t room = entries.capacity();
    if (entries_ + n > room) room = std::max(entries_ + n, 2 * room);
    entries.resize(room);  // within the capacity: no allocation, nothing written
  }

  // Bins the kept triangles out[0, kept) (slots used_ + r), in slot order; kept_bits and box are
  // setup_triangles()' result (kept triangle r is the r-th lane of kept_bits). A small triangle's
  // sample box mostly lies in one tile or straddles one tile border: those boxes' one or two tiles
  // are found in lanes and appended without a branch per tile (the same tiles bin() gives: a box
  // within one row or column of tiles reaches into each); the others go through bin().
  void bin_batch(const RasterTriangle* out, unsigned kept_bits, const I8 box[2]) {
    static_assert(kTileSize == 64);
    constexpr int kTileShift = 6;
    // box: (x_begin | x_end << 16) and (y_begin | y_end << 16), all in [0, 16384].
    const I8 xs = box[0], ys = box[1];
    const I8 low(0xffff);
    const I8 y_begin = ys & low, y_end = srl(ys, 16);
    const I8 tx0 = (xs & low) >> kTileShift, tx1 = (srl(xs, 16) - I8(1)) >> kTileShift;
    const I8 ty0 = y_begin >> kTileShift, ty1 = (y_end - I8(1)) >> kTileShift;
    // x is never empty; dx, dy >= 0 where y is not.
    const I8 dx = tx1 - tx0, dy = ty1 - ty0, extra = dx + dy;  // tiles past the first: 0 or 1
    const unsigned fast = kept_bits & ((y_begin < y_end) & (extra <= I8(1))).bits();
    const I8 tiles_x(s_.tiles_x);
    const I8 first = ty0 * tiles_x + tx0;
    alignas(32) int32_t first_tile[8], second_tile[8], second[8];
    first.store(first_tile), (first + dx + dy * tiles_x).store(second_tile), extra.store(second);
    const int kept = __builtin_popcount(kept_bits);
    // Locals, not members: the stores below could alias them (size_t is uint64_t).
    uint32_t* const count = s_.scratch.bin_count.data();
    uint64_t* entry = entry_room(2 * static_cast<std::size_t>(kept));
    const uint64_t first_slot = used_;
    std::size_t n = 0;
    int r = 0;
    for (unsigned bits = kept_bits; bits != 0; bits &= bits - 1, ++r) {
      const int lane = __builtin_ctz(bits);
      if (!((fast >> lane) & 1u)) {
        entries_ += n, n = 0;
        bin(out[r]);
        entry = entry_room(2 * static_cast<std::size_t>(kept - r));
        continue;
      }
      const uint64_t slot = first_slot + static_cast<uint64_t>(r);
      const uint32_t t0 = static_cast<uint32_t>(first_tile[lane]), t1 = static_cast<uint32_t>(second_tile[lane]);
      const uint32_t more = static_cast<uint32_t>(second[lane]);
      entry[n] = (uint64_t{t0} << 32) | slot;
      entry[n + 1] = (uint64_t{t1} << 32) | slot;  // overwritten next when there is no second tile
      ++count[t0];
      count[t1] += more;  // t1 == t0 when more is 0
      n += 1 + more;
    }
    entries_ += n;
  }

  // The bins of the tiles the triangle may cover a sample of. Out of line: inlined, it spilled
  // bin_batch()'s loop registers.
  [[gnu::noinline]] void bin(const RasterTriangle& t) {
    if (t.y_begin >= t.y_end) return;
    const uint32_t slot = t.slot;
    // The sample box is in [0, 16384] and not empty: unsigned division is a shift.
    auto tile_of = [](int v) { return static_cast<int>(static_cast<unsigned>(v) / kTileSize); };
    const int tx0 = tile_of(t.x_begin), tx1 = tile_of(t.x_end - 1);
    const int ty0 = tile_of(t.y_begin), ty1 = tile_of(t.y_end - 1);
    auto push = [&](int tx, int ty) {
      const uint32_t tile = static_cast<uint32_t>(ty * s_.tiles_x + tx);
      *entry_room(1) = (uint64_t{tile} << 32) | slot;
      ++entries_;
      ++s_.scratch.bin_count[tile];
    };
    // One row or column of tiles: the triangle spans its box, so it crosses every tile border
    // inside it and reaches into each of these tiles (bins may hold a triangle that covers no
    // sample of the tile; the raster pass tests every sample exactly).
    if (ty0 == ty1) {
      for (int tx = tx0; tx <= tx1; ++tx) push(tx, ty0);
      return;
    }
    if (tx0 == tx1) {
      for (int ty = ty0; ty <= ty1; ++ty) push(tx0, ty);
      return;
    }
    // Several rows and columns: only the tiles with a sample centre on the inner side of all
    // three edges (the box test is exact, so no tile that the triangle covers a sample of is left
    // out; it drops the corner tiles a thin triangle passes by).
    const EdgeEquations edges = edge_equations(t);
    for (int ty = ty0; ty <= ty1; ++ty) {
      const int y0 = std::max<int>(t.y_begin, ty * kTileSize);
      const int y1 = std::min<int>(t.y_end, (ty + 1) * kTileSize);
      for (int tx = tx0; tx <= tx1; ++tx) {
        const int x0 = std::max<int>(t.x_begin, tx * kTileSize);
        const int x1 = std::min<int>(t.x_end, (tx + 1) * kTileSize);
        bool outside = false;
        for (int k = 0; k < 3; ++k) outside |= edge_range(edges, k, x0, x1, y0, y1).max < 0;
        if (!outside) push(tx, ty);
      }
    }
  }

  Frame::State& s_;
  const DrawInput& draw_;
  const ClipVolume& volume_;
  std::size_t& used_;  // slots taken in the frame
  std::size_t entries_;  // entries of scratch.bin_entries written (the vector may be longer)
  const int nv_, stride_;
  const SetupDraw setup_;
};

// Sorts prepare()'s bin entries into the frame's bins (counting sort, stable: each bin keeps
// submission order), after the entries of an earlier prepare() of the same frame.
void finish_bins(Frame::State& s) {
  UninitializedVector<uint64_t>& entries = s.scratch.bin_entries;
  if (entries.empty()) return;
  std::vector<uint32_t>& cursor = s.scratch.bin_count;  // counts in, write positions out
  const int tiles = s.num_tiles();
  const bool merge = !s.bin_slots.empty();
  UninitializedVector<uint32_t> old_slots;
  std::vector<uint32_t> old_start;
  if (merge) old_slots.swap(s.bin_slots), old_start = s.bin_start;
  uint32_t total = 0;
  for (int t = 0; t < tiles; ++t) {
    const uint32_t old = merge ? old_start[t + 1] - old_start[t] : 0;
    s.bin_start[t] = total;
    const uint32_t added = cursor[t];
    cursor[t] = total + old;
    total += old + added;
  }
  s.bin_start[tiles] = total;
  s.bin_slots.resize(total);
  if (merge)
    for (int t = 0; t < tiles; ++t)
      std::copy(old_slots.begin() + old_start[t], old_slots.begin() + old_start[t + 1],
                s.bin_slots.begin() + s.bin_start[t]);
  uint32_t* slots = s.bin_slots.data();
  for (const uint64_t e : entries) slots[cursor[e >> 32]++] = static_cast<uint32_t>(e);
  std::fill(cursor.begin(), cursor.end(), 0);
  entries.clear();
}

}  // namespace

void Frame::prepare() {
  const auto t0 = std::chrono::steady_clock::now();
  State& s = *state_;
  const std::size_t stride = static_cast<std::size_t>(plane_stride(s.desc.num_varyings));
  const ClipVolume volume(s.viewport, s.desc.far_plane);
  // The frame's per-slot arrays sized for every triangle up front (only clipping can add more),
  // written in place by setup and trimmed to the slots used at the end. Not zeroed
  // (UninitializedVector) and kept between frames (Frame::reset): a frame drawn again allocates
  // and page-faults nothing, and only kept triangles' pages are ever touched.
  std::size_t used = s.triangles.size();
  {
    std::size_t total = used;
    for (const DrawInput& draw : s.pending) total += draw.indices.size() / 3;
    s.slot_draw.resize(total);
    resize_on_huge_pages(s.triangles, total);
    resize_on_huge_pages(s.planes, total * stride);
  }
  for (const DrawInput& draw : s.pending) {
    s.draws.push_back({draw.draw_id, draw.needs_discard});
    s.stats.triangles_in += draw.indices.size() / 3;
    DrawSetup(s, draw, volume, used).run();
  }
  finish_bins(s);
  s.slot_draw.resize(used);
  s.triangles.resize(used);
  s.planes.resize(used * stride);
  s.pending.clear();
  s.stats.setup_seconds += seconds_since(t0);
}

void Frame::render_tiles_erased(const ShaderCalls& shader, const Target& target, int first,
                                int last, TileWorker& worker) const {
  const State& s = *state_;
  TileWorker::State& w = *worker.state_;
  first = std::max(first, 0);
  last = std::min(last, s.num_tiles());
  for (int tile = first; tile < last; ++tile) {
    const auto t0 = std::chrono::steady_clock::now();
    rasterize_tile(s, tile, shader, w);
    // The next tile's triangle records, fetched during this tile's shade and resolve passes
    // (10x10 with 3 attributes: raster pass 6.8 -> 6.3 ms, ~2-3 % a frame; issued before the
    // resolve with the plane records instead, the burst slowed the resolve as much).
    if (tile + 1 < last) prefetch_raster_records(s, tile + 1);
    const auto t1 = std::chrono::steady_clock::now();
    shade_tile(s, tile, shader, w);
    const auto t2 = std::chrono::steady_clock::now();
    // The next tile's plane records: fetched during this resolve and the next raster pass, they
    // are in the cache when its shade pass starts (10x10 with 3 attributes: ~2-4 % a frame).
    if (tile + 1 < last) prefetch_shade_records(s, tile + 1);
    resolve_tile(s, tile, target, w);
    const auto t3 = std::chrono::steady_clock::now();
    w.stats.raster_seconds += std::chrono::duration<double>(t1 - t0).count();
    w.stats.shade_seconds += std::chrono::duration<double>(t2 - t1).count();
    w.stats.resolve_seconds += std::chrono::duration<double>(t3 - t2).count();
  }
}

void Frame::rasterize_tiles(int first, int last, TileWorker& worker) const {
  const State& s = *state_;
  TileWorker::State& w = *worker.state_;
  first = std::max(first, 0);
  last = std::min(last, s.num_tiles());
  const ShaderCalls none;
  const auto t0 = std::chrono::steady_clock::now();
  for (int tile = first; tile < last; ++tile) rasterize_tile(s, tile, none, w, /*depth_only=*/true);
  w.stats.raster_seconds += seconds_since(t0);
}

}  // namespace specula::raster
