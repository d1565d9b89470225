// Stage 1, Frame::prepare(): every pending draw set up and binned (draw_setup.h), then the bins
// sorted (binning.h). The frame's per-slot arrays are sized for every triangle up front and
// written in place.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>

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

// Stage 1 for one draw: its triangles eight at a time, straight into the frame's arrays.
class DrawSetup {
 public:
  DrawSetup(Frame::State& s, const DrawInput& draw, const ClipVolume& volume, std::size_t& used)
      : s_(s), draw_(draw), volume_(volume), used_(used),
        binner_(s.bin_entries, s.tiles_x), nv_(s.desc.num_varyings), stride_(plane_stride(nv_)),
        setup_{s.viewport, draw.cull, draw.front_ccw, static_cast<uint32_t>(s.draws.size() - 1),
               draw.needs_discard} {}

  void run() {
    SetupScratch& scratch = s_.setup_scratch;
    const std::size_t num_vertices = draw_.positions.size();
    const std::size_t num_triangles = draw_.indices.size() / 3;
    binner_.room(num_triangles + 16);  // about one entry per small triangle; grown when needed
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
    binner_.finish_draw();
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
    binner_.add_batch(out, kept_bits, box, used_);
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
      planes |= s_.setup_scratch.outcode[idx[k]];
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
    ScreenVertices& clipped = s_.setup_scratch.clipped;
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
  const DrawInput& draw_;
  const ClipVolume& volume_;
  std::size_t& used_;  // slots taken in the frame
  TileBinner binner_;
  const int nv_, stride_;
  const SetupDraw setup_;
};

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
  finish_bins(s.bin_entries, s.bins, s.num_tiles());
  s.slot_draw.resize(used);
  s.triangles.resize(used);
  s.planes.resize(used * stride);
  s.pending.clear();
  s.stats.setup_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace specula::raster
