// Stage 1, Frame::prepare(): every pending draw set up and binned (draw_setup.h), then the bins
// sorted (binning.h), each step split over the setup threads. The frame's per-slot arrays are
// sized for every triangle up front and written in place.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "raster/binning.h"
#include "raster/clip.h"
#include "raster/draw_setup.h"
#include "raster/frame.h"
#include "raster/frame_state.h"
#include "raster/huge_page_allocation.h"
#include "raster/snap.h"
#include "raster/triangle_setup.h"

namespace specula::raster {

namespace {

constexpr std::size_t kUnlimited = std::numeric_limits<std::size_t>::max();

// The lanes of `active` whose triangle cannot cover a sample: its sample box (setup's, clamped to
// the grid) holds exactly one sample centre, and the rasterizer's own edge test (winding
// normalised, top-left rule, triangle_setup.h) fails there. Most triangles of a mesh finer than
// the sample grid are such; dropping them before setup changes no pixel. Exact in int32: a box of
// one centre means every vertex lies within 512 (24.8 units) of it.
M8 covers_no_sample(const SetupRecords& r, M8 active, const Viewport& viewport) {
  I8 X[3], Y[3];
  for (int k = 0; k < 3; ++k) X[k] = as_int(r.vertex[k][0]), Y[k] = as_int(r.vertex[k][1]);
  const I8 x_begin = max(I8(0), (min(X[0], min(X[1], X[2])) + I8(127)) >> kSubpixelBits);
  const I8 x_end = min(I8(viewport.width), ((max(X[0], max(X[1], X[2])) - I8(128)) >> kSubpixelBits) + I8(1));
  const I8 y_begin = max(I8(0), (min(Y[0], min(Y[1], Y[2])) + I8(127)) >> kSubpixelBits);
  const I8 y_end = min(I8(viewport.height), ((max(Y[0], max(Y[1], Y[2])) - I8(128)) >> kSubpixelBits) + I8(1));
  const M8 one = active & (x_end - x_begin == I8(1)) & (y_end - y_begin == I8(1));
  if (none(one)) return one;
  // Vertices relative to the sample centre; 0 in the other lanes, so no product can overflow.
  const I8 cx = (x_begin << kSubpixelBits) + I8(128), cy = (y_begin << kSubpixelBits) + I8(128);
  I8 dx[3], dy[3];
  for (int k = 0; k < 3; ++k) dx[k] = select(one, X[k] - cx, I8(0)), dy[k] = select(one, Y[k] - cy, I8(0));
  const I8 area = (dx[1] - dx[0]) * (dy[2] - dy[0]) - (dx[2] - dx[0]) * (dy[1] - dy[0]);
  const M8 negative = area < I8(0);
  for (I8* v : {dx, dy}) {
    const I8 v1 = select(negative, v[2], v[1]), v2 = select(negative, v[1], v[2]);
    v[1] = v1, v[2] = v2;
  }
  M8 covered = area != I8(0);  // zero area: setup culls it
  for (int k = 0; k < 3; ++k) {
    const int i = k == 2 ? 0 : k + 1, j = k == 0 ? 2 : k - 1;
    const I8 a = dy[i] - dy[j], b = dx[j] - dx[i];
    const M8 top_left = (a > I8(0)) | ((a == I8(0)) & (b > I8(0)));
    // E at the centre: a (X - Xi) + b (Y - Yi) - bias, with X - Xi = -dx[i].
    const I8 e = I8(0) - (a * dx[i] + b * dy[i]) - select(top_left, I8(0), I8(1));
    covered &= e >= I8(0);
  }
  return andnot(one, covered);
}

// Stage 1 for a run of one draw's triangles, eight at a time, straight into the frame's arrays at
// the worker's next slots and into the worker's bin entries.
class DrawSetup {
 public:
  DrawSetup(Frame::State& s, SetupWorker& worker, BinEntries& bins, const DrawInput& draw,
            uint32_t draw_index, const SetupVertices& screen, const unsigned* outcode,
            const ClipVolume& volume)
      : s_(s), w_(worker), draw_(draw), screen_(screen), outcode_(outcode), volume_(volume),
        binner_(bins, s.tiles_x), nv_(s.desc.num_varyings), stride_(plane_stride(nv_)),
        setup_{s.viewport, draw.cull, draw.front_ccw, draw_index, draw.needs_discard} {}

  // Triangles [first, end) of the draw; stops early when the worker overflows.
  void run(std::size_t first, std::size_t end) {
    const std::size_t num_vertices = draw_.positions.size();
    binner_.room(end - first + 16);  // about one entry per small triangle; grown when needed
    const int32_t* outcode = reinterpret_cast<const int32_t*>(outcode_);
    // Vertex indices are gathered as int32 (positions.size() < 2^31): an index >= 2^31 reads as
    // negative, so (i >= 0 && i < n) is the unsigned test i < n.
    const I8 n(static_cast<int32_t>(num_vertices));
    const I8 step3 = I8::step() * I8(3);
    auto in_range = [&](I8 i) { return (i >= I8(0)) & (i < n); };
    for (std::size_t t0 = first; t0 < end && !w_.overflow; t0 += 8) {
      const M8 lanes = M8::first(static_cast<int>(std::min<std::size_t>(8, end - t0)));
      const int32_t* index = reinterpret_cast<const int32_t*>(&draw_.indices[3 * t0]);
      I8 triple[3];  // vertex indices 0, 1, 2 of each lane's triangle
      if (t0 + 8 <= end)
        load_records3(index, triple);
      else
        for (int k = 0; k < 3; ++k) triple[k] = gather_masked(index, step3 + I8(k), lanes, I8(0));
      const M8 valid = lanes & in_range(triple[0]) & in_range(triple[1]) & in_range(triple[2]);
      if (none(valid)) {
        w_.stats.triangles_invalid += count(lanes);
        continue;
      }
      const I8 i0 = select(valid, triple[0], I8(0)), i1 = select(valid, triple[1], I8(0)),
               i2 = select(valid, triple[2], I8(0));
      // The records flag the vertices outside a plane (inv_w = -1, see classify_and_snap): only a
      // batch with such a vertex gathers their outcodes.
      SetupRecords records;
      load_setup_records(screen_, i0, i1, i2, records);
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
        w_.stats.triangles_invalid += count(invalid);
        w_.stats.triangles_culled += count(outside);
      }
      w_.stats.triangles_invalid += count(andnot(lanes, valid));
      if (none(clip)) {
        emit(screen_, records, i0, i1, i2, inside);
        continue;
      }
      // Clipped triangles' pieces take their place in submission order.
      unsigned inside_bits = inside.bits(), clip_bits = clip.bits();
      for (; clip_bits != 0; clip_bits &= clip_bits - 1) {
        const int lane = __builtin_ctz(clip_bits);
        const unsigned before = (1u << lane) - 1;
        emit(screen_, records, i0, i1, i2, M8::from_bits(inside_bits & before));
        inside_bits &= ~before;
        clip_and_emit(&draw_.indices[3 * (t0 + lane)]);
      }
      emit(screen_, records, i0, i1, i2, M8::from_bits(inside_bits));
    }
    binner_.finish_draw();
  }

 private:
  // Sets up the triangles of `active` and gives the kept ones the worker's next slots and bins.
  // records: load_setup_records(vertices, i0, i1, i2).
  void emit(const SetupVertices& vertices, const SetupRecords& records, I8 i0, I8 i1, I8 i2, M8 active) {
    const int candidates = count(active);
    if (candidates == 0 || w_.overflow) return;
    if (cull_empty_) active = andnot(active, covers_no_sample(records, active, s_.viewport));
    std::size_t& used = w_.used;
    if (used + candidates > w_.slot_limit) {
      w_.overflow = true;
      return;
    }
    if (used + candidates > s_.triangles.size()) grow(used + candidates);
    RasterTriangle* out = &s_.triangles[used];
    if (none(active)) {
      w_.stats.triangles_culled += candidates;
      return;
    }
    I8 box[2];
    const unsigned kept_bits = setup_triangles(vertices, records, i0, i1, i2, active, setup_,
                                               static_cast<uint32_t>(used), out,
                                               &s_.planes[used * stride_], box);
    const int kept = __builtin_popcount(kept_bits);
    w_.stats.triangles_culled += candidates - kept;  // by covers_no_sample or by setup
    w_.stats.triangles_rasterized += kept;
    if (kept == 0) return;
    std::fill_n(&s_.slot_draw[used], kept, setup_.draw);
    binner_.add_batch(out, kept_bits, box, used);
    used += kept;
  }

  // Room for `need` slots (only clipping can need more than prepare() sized for; only a lone
  // setup worker grows the arrays).
  void grow(std::size_t need) {
    need = std::max(need, 2 * s_.triangles.size());
    resize_on_huge_pages(s_.triangles, need);
    resize_on_huge_pages(s_.planes, need * stride_);
    s_.slot_draw.resize(need);
  }

  void clip_and_emit(const uint32_t* idx) {
    ++w_.stats.triangles_clipped;
    unsigned planes = 0;
    ClipVertex corner[3];
    for (int k = 0; k < 3; ++k) {
      planes |= outcode_[idx[k]];
      corner[k].position = glm::dvec4(draw_.positions[idx[k]]);
      for (int j = 0; j < nv_; ++j)
        corner[k].attribute[j] = draw_.varyings[static_cast<std::size_t>(idx[k]) * nv_ + j];
    }
    ClipVertex poly[kMaxClipVertices];
    const int n = clip_triangle(volume_, corner, nv_, planes, poly);
    if (n == 0) {
      ++w_.stats.triangles_culled;
      return;
    }
    // The polygon as a fan (0, i+1, i+2): at most kMaxClipVertices - 2 = 8 pieces, one batch.
    static_assert(kMaxClipVertices - 2 <= 8);
    ScreenVertices& clipped = w_.clipped;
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

  Frame::State& s_;
  SetupWorker& w_;
  const DrawInput& draw_;
  const SetupVertices screen_;
  const unsigned* const outcode_;
  const ClipVolume& volume_;
  TileBinner binner_;
  const int nv_, stride_;
  const SetupDraw setup_;
  const bool cull_empty_ = s_.cull_uncovering;
};

// Part `part` of `parts` of [0, n), boundaries on multiples of 8 (whole lane batches).
std::size_t part_begin(std::size_t n, int part, int parts) {
  if (part >= parts) return n;
  const std::size_t size = (n + static_cast<std::size_t>(parts) - 1) / static_cast<std::size_t>(parts);
  return std::min(n, (size + 7) / 8 * 8 * static_cast<std::size_t>(part));
}

// Setup threads worth waking for `triangles`: a few thousand triangles take a few microseconds.
int setup_workers_for(const SetupThreads& threads, std::size_t triangles) {
  constexpr std::size_t kTrianglesPerWorker = 4096;
  const std::size_t useful = std::max<std::size_t>(1, triangles / kTrianglesPerWorker);
  return static_cast<int>(std::min<std::size_t>(std::max(threads.count, 1), useful));
}

}  // namespace

void Frame::prepare(const SetupThreads& threads) {
  const auto t0 = std::chrono::steady_clock::now();
  State& s = *state_;
  const std::size_t stride = static_cast<std::size_t>(plane_stride(s.desc.num_varyings));
  const std::size_t nv = static_cast<std::size_t>(s.desc.num_varyings);
  const ClipVolume volume(s.viewport, s.desc.far_plane);
  // The frame's per-slot arrays sized for every triangle up front (only clipping can add more),
  // written in place by setup and trimmed to the slots used at the end. Not zeroed
  // (UninitializedVector) and kept between frames (Frame::reset): a frame drawn again allocates
  // and page-faults nothing, and only kept triangles' pages are ever touched.
  const std::size_t first_slot = s.triangles.size();
  const uint32_t first_draw = static_cast<uint32_t>(s.draws.size());
  std::size_t total_vertices = 0, total_triangles = 0;
  // A draw of the previous draw's vertex array (another part of its index list) shares its
  // screen vertices: they depend on the positions alone.
  const auto shares_previous = [&](std::size_t d) {
    return d > 0 && s.pending[d].positions.data() == s.pending[d - 1].positions.data() &&
           s.pending[d].positions.size() == s.pending[d - 1].positions.size();
  };
  s.vertex_base.clear();
  for (std::size_t d = 0; d < s.pending.size(); ++d) {
    const DrawInput& draw = s.pending[d];
    s.draws.push_back({draw.draw_id, draw.needs_discard});
    s.stats.triangles_in += draw.indices.size() / 3;
    total_triangles += draw.indices.size() / 3;
    if (shares_previous(d)) {
      s.vertex_base.push_back(s.vertex_base.back());
      continue;
    }
    s.vertex_base.push_back(total_vertices);
    total_vertices += draw.positions.size();
  }
  s.slot_draw.resize(first_slot + total_triangles);
  resize_on_huge_pages(s.triangles, first_slot + total_triangles);
  resize_on_huge_pages(s.planes, (first_slot + total_triangles) * stride);
  s.setup_scratch.screen.resize(total_vertices);
  s.setup_scratch.outcode.resize(total_vertices);

  const int workers = setup_workers_for(threads, total_triangles);
  if (s.setup_workers.size() < static_cast<std::size_t>(workers)) s.setup_workers.resize(workers);
  if (s.bin_entries.size() < static_cast<std::size_t>(workers)) s.bin_entries.resize(workers);
  for (BinEntries& b : s.bin_entries)
    if (b.count.size() != static_cast<std::size_t>(s.num_tiles())) b.count.assign(s.num_tiles(), 0);
  // job(w) on `parts` workers, each catching its own exception; the first (by worker) rethrown.
  auto run_parts = [&](int parts, const auto& job) {
    for (int w = 0; w < parts; ++w) s.setup_workers[w].failure = nullptr;
    const auto guarded = [&](int w) {
      if (w >= parts) return;
      try {
        job(w);
      } catch (...) {
        s.setup_workers[w].failure = std::current_exception();
      }
    };
    if (parts == 1) guarded(0);
    else threads(guarded);
    for (int w = 0; w < parts; ++w)
      if (s.setup_workers[w].failure) std::rethrow_exception(s.setup_workers[w].failure);
  };

  // Vertices: outcode, and the snapped position of those inside every plane; per draw, each
  // worker takes a part of its vertices.
  SnappedVertex* const screen = s.setup_scratch.screen.vertex.data();
  unsigned* const outcode = s.setup_scratch.outcode.data();
  run_parts(workers, [&](int w) {
    for (std::size_t d = 0; d < s.pending.size(); ++d) {
      if (shares_previous(d)) continue;
      const DrawInput& draw = s.pending[d];
      const std::size_t n = draw.positions.size();
      const std::size_t b = part_begin(n, w, workers), e = part_begin(n, w + 1, workers);
      if (b == e) continue;
      const std::size_t base = s.vertex_base[d] + b;
      classify_and_snap(draw.positions.subspan(b, e - b), volume, s.viewport, outcode + base,
                        screen + base, draw.varyings.subspan(nv * b, nv * (e - b)));
    }
  });

  // Triangles: worker w takes the w-th run of the frame's triangles (all draws in submission
  // order) and gives its kept triangles slots from the run's first triangle's index on, so the
  // slots grow in submission order across workers (runs without a slot between them are never
  // read).
  auto setup_runs = [&](int parts) {
    run_parts(parts, [&](int w) {
      SetupWorker& worker = s.setup_workers[w];
      const std::size_t begin = part_begin(total_triangles, w, parts);
      const std::size_t end = part_begin(total_triangles, w + 1, parts);
      worker.stats = FrameStats{};
      worker.overflow = false;
      worker.first_slot = worker.used = first_slot + begin;
      worker.slot_limit = parts == 1 ? kUnlimited : first_slot + end;
      std::size_t draw_begin = 0;  // the draw's first triangle in the frame's order
      for (std::size_t d = 0; d < s.pending.size() && draw_begin < end && !worker.overflow; ++d) {
        const DrawInput& draw = s.pending[d];
        const std::size_t n = draw.indices.size() / 3;
        const std::size_t b = std::max(begin, draw_begin), e = std::min(end, draw_begin + n);
        if (b < e) {
          const SetupVertices vertices{screen + s.vertex_base[d], draw.varyings.data(),
                                       s.desc.num_varyings, draw.positions.size()};
          DrawSetup(s, worker, s.bin_entries[w], draw, first_draw + static_cast<uint32_t>(d),
                    vertices, outcode + s.vertex_base[d], volume)
              .run(b - draw_begin, e - draw_begin);
        }
        draw_begin += n;
      }
    });
  };
  setup_runs(workers);
  bool overflow = false;
  for (int w = 0; w < workers; ++w) overflow |= s.setup_workers[w].overflow;
  int parts = workers;
  if (overflow) {
    // Clipping made more pieces in some run than its triangles took slots: again on one worker,
    // which may grow the arrays.
    for (int w = 0; w < workers; ++w) {
      s.bin_entries[w].entries.clear();
      std::fill(s.bin_entries[w].count.begin(), s.bin_entries[w].count.end(), 0);
    }
    parts = 1;
    setup_runs(1);
  }

  plan_bins(std::span<BinEntries>(s.bin_entries.data(), static_cast<std::size_t>(parts)), s.bins,
            s.num_tiles());
  run_parts(parts, [&](int w) { scatter_bins(s.bin_entries[w], s.bins); });
  std::size_t used = first_slot;
  for (int w = 0; w < parts; ++w) {
    used = std::max(used, s.setup_workers[w].used);
    s.stats += s.setup_workers[w].stats;
  }
  s.slot_draw.resize(used);
  s.triangles.resize(used);
  s.planes.resize(used * stride);
  s.pending.clear();
  s.stats.setup_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace specula::raster
