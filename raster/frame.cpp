// Frame: validation, stage 1 (vertices to screen, clipping, setup, binning) and the per-tile
// driver of stages 2-4 (see frame.h).
#include "raster/frame.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "raster/clip.h"
#include "raster/frame_state.h"
#include "raster/snap.h"
#include "raster/triangle_setup.h"

namespace specula::raster {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
  s.bins.resize(static_cast<std::size_t>(s.tiles_x) * s.tiles_y);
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
  for (auto& bin : s.bins) bin.clear();
  s.stats = FrameStats{};
}
int Frame::tiles_x() const { return state_->tiles_x; }
int Frame::tiles_y() const { return state_->tiles_y; }
const FrameStats& Frame::stats() const { return state_->stats; }
void Frame::merge_stats(const FrameStats& worker_stats) { state_->stats += worker_stats; }

void Frame::add_draw(const DrawInput& draw) {
  const std::size_t nv = static_cast<std::size_t>(state_->desc.num_varyings);
  if (draw.varyings.size() < nv * draw.positions.size())
    throw std::invalid_argument("raster frame: draw " + std::to_string(draw.draw_id) + " has " +
                                std::to_string(draw.varyings.size()) + " varying floats, needs " +
                                std::to_string(nv * draw.positions.size()));
  state_->pending.push_back(draw);
}

void Frame::prepare() {
  const auto t0 = std::chrono::steady_clock::now();
  State& s = *state_;
  const int nv = s.desc.num_varyings;
  const int stride = plane_stride(nv);
  const ClipVolume volume(s.viewport, s.desc.far_plane);
  // Scratch kept in State: a frame drawn again (Frame::reset) allocates and page-faults nothing.
  PrepareScratch& scratch = s.scratch;
  ScreenVertices &screen = scratch.screen, &clipped = scratch.clipped;
  auto& outcode = scratch.outcode;
  auto &batch_index = scratch.batch_index, &batch_slot = scratch.batch_slot;
  auto &clip_index = scratch.clip_index, &clip_slot = scratch.clip_slot;
  auto& keep_slot = scratch.keep_slot;
  // Room for every triangle up front (only clipping can add more): growing per draw copied the
  // arrays and faulted in fresh pages again and again (1M-triangle scenes, 50 draws). Reserved,
  // not touched: only kept triangles' pages are ever faulted in.
  {
    std::size_t total = s.slot_draw.size();
    for (const DrawInput& draw : s.pending) total += draw.indices.size() / 3;
    s.slot_draw.reserve(total);
    s.triangles.reserve(total);
    s.planes.reserve(total * static_cast<std::size_t>(stride));
  }

  for (const DrawInput& draw : s.pending) {
    const uint32_t draw_index = static_cast<uint32_t>(s.draws.size());
    s.draws.push_back({draw.draw_id, draw.needs_discard});
    const std::size_t num_vertices = draw.positions.size();
    const std::size_t num_triangles = draw.indices.size() / 3;
    s.stats.triangles_in += num_triangles;
    const SetupDraw setup{s.viewport, draw.cull, draw.front_ccw, draw_index, draw.needs_discard};

    // Vertices: outcode, and the snapped position of those inside every plane.
    screen.resize(num_vertices);
    outcode.resize(num_vertices);
    classify_and_snap(draw.positions, volume, s.viewport, outcode.data(), screen.x.data(),
                      screen.y.data(), screen.depth.data(), screen.inv_w.data());

    // Triangles in chunks, so that the chunk's set-up results are still in cache when they are
    // copied out. Within a chunk, slots count from 0 in submission order (clipped triangles
    // become fans of pieces); kept triangles then get the frame's next slots, culled ones none.
    constexpr std::size_t kChunk = 1024;
    for (std::size_t chunk = 0; chunk < num_triangles; chunk += kChunk) {
      batch_index.clear(), batch_slot.clear(), clip_index.clear(), clip_slot.clear();
      clipped.resize(0);
      clipped.varyings.clear();
      uint32_t next_slot = 0;
      for (std::size_t t = chunk; t < std::min(num_triangles, chunk + kChunk); ++t) {
        const uint32_t* idx = &draw.indices[3 * t];
        if (idx[0] >= num_vertices || idx[1] >= num_vertices || idx[2] >= num_vertices) {
          ++s.stats.triangles_invalid;
          continue;
        }
        const unsigned c0 = outcode[idx[0]], c1 = outcode[idx[1]], c2 = outcode[idx[2]];
        if ((c0 | c1 | c2) & kClipInvalid) {
          ++s.stats.triangles_invalid;
          continue;
        }
        if (c0 & c1 & c2) {  // entirely outside one plane
          ++s.stats.triangles_culled;
          continue;
        }
        if ((c0 | c1 | c2) == 0) {
          batch_index.push_back(idx[0]), batch_index.push_back(idx[1]), batch_index.push_back(idx[2]);
          batch_slot.push_back(next_slot++);
          continue;
        }
        ++s.stats.triangles_clipped;
        ClipVertex corner[3];
        for (int k = 0; k < 3; ++k) {
          corner[k].position = glm::dvec4(draw.positions[idx[k]]);
          for (int j = 0; j < nv; ++j)
            corner[k].attribute[j] = draw.varyings[static_cast<std::size_t>(idx[k]) * nv + j];
        }
        ClipVertex poly[kMaxClipVertices];
        const int n = clip_triangle(volume, corner, nv, c0 | c1 | c2, poly);
        if (n == 0) {
          ++s.stats.triangles_culled;
          continue;
        }
        const uint32_t first = static_cast<uint32_t>(clipped.x.size());
        for (int i = 0; i < n; ++i) {
          clipped.push(snap_vertex(poly[i].position, s.viewport));
          for (int j = 0; j < nv; ++j) clipped.varyings.push_back(static_cast<float>(poly[i].attribute[j]));
        }
        for (int i = 1; i + 1 < n; ++i) {
          clip_index.insert(clip_index.end(), {first, first + i, first + i + 1});
          clip_slot.push_back(next_slot++);
        }
      }

      // Setup, eight at a time, into the chunk's scratch.
      scratch.triangles.resize(next_slot);
      scratch.planes.resize(static_cast<std::size_t>(next_slot) * stride);
      keep_slot.assign(next_slot, 0);
      auto run = [&](const SetupVertices& vertices, const std::vector<uint32_t>& index,
                     const std::vector<uint32_t>& slot) {
        for (std::size_t i = 0; i < slot.size(); i += 8) {
          const int count = static_cast<int>(std::min<std::size_t>(8, slot.size() - i));
          const unsigned bits = setup_triangles(vertices, &index[3 * i], &slot[i], count, setup,
                                                scratch.triangles.data(), scratch.planes.data());
          for (int k = 0; k < count; ++k) keep_slot[slot[i + k]] = (bits >> k) & 1u;
        }
      };
      run(screen.view(nv, draw.varyings.data()), batch_index, batch_slot);
      run(clipped.view(nv, clipped.varyings.data()), clip_index, clip_slot);

      // Kept triangles in slot order: frame slot, planes, bins.
      std::size_t planes_end = s.planes.size();
      s.planes.resize(planes_end + static_cast<std::size_t>(next_slot) * stride);  // trimmed below
      for (uint32_t slot = 0; slot < next_slot; ++slot) {
        if (!keep_slot[slot]) {
          ++s.stats.triangles_culled;
          continue;
        }
        ++s.stats.triangles_rasterized;
        RasterTriangle& t = scratch.triangles[slot];
        const uint32_t frame_slot = static_cast<uint32_t>(s.slot_draw.size());
        t.slot = frame_slot;
        s.slot_draw.push_back(draw_index);
        s.triangles.push_back(t);
        std::copy_n(&scratch.planes[static_cast<std::size_t>(slot) * stride], stride, &s.planes[planes_end]);
        planes_end += stride;
        if (t.y_begin >= t.y_end) continue;
        const int tx0 = t.x_begin / kTileSize, tx1 = (t.x_end - 1) / kTileSize;
        const int ty0 = t.y_begin / kTileSize, ty1 = (t.y_end - 1) / kTileSize;
        if (tx0 == tx1 && ty0 == ty1) {
          s.bins[static_cast<std::size_t>(ty0) * s.tiles_x + tx0].push_back(frame_slot);
          continue;
        }
        // Several tiles: only those with a sample centre on the inner side of all three edges
        // (the box test is exact, so no tile that the triangle covers a sample of is left out).
        const EdgeEquations edges = edge_equations(t);
        for (int ty = ty0; ty <= ty1; ++ty) {
          const int y0 = std::max<int>(t.y_begin, ty * kTileSize);
          const int y1 = std::min<int>(t.y_end, (ty + 1) * kTileSize);
          for (int tx = tx0; tx <= tx1; ++tx) {
            const int x0 = std::max<int>(t.x_begin, tx * kTileSize);
            const int x1 = std::min<int>(t.x_end, (tx + 1) * kTileSize);
            bool outside = false;
            for (int k = 0; k < 3; ++k) outside |= edge_range(edges, k, x0, x1, y0, y1).max < 0;
            if (!outside) s.bins[static_cast<std::size_t>(ty) * s.tiles_x + tx].push_back(frame_slot);
          }
        }
      }
      s.planes.resize(planes_end);
    }
  }
  s.pending.clear();
  s.stats.setup_seconds += seconds_since(t0);
}

void Frame::render_tiles_erased(const ShaderCalls& shader, const Target& target, int first,
                                int last, TileWorker& worker) const {
  const State& s = *state_;
  TileWorker::State& w = *worker.state_;
  first = std::max(first, 0);
  last = std::min(last, static_cast<int>(s.bins.size()));
  for (int tile = first; tile < last; ++tile) {
    const auto t0 = std::chrono::steady_clock::now();
    rasterize_tile(s, tile, shader, w);
    const auto t1 = std::chrono::steady_clock::now();
    shade_tile(s, tile, shader, w);
    const auto t2 = std::chrono::steady_clock::now();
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
  last = std::min(last, static_cast<int>(s.bins.size()));
  const ShaderCalls none;
  const auto t0 = std::chrono::steady_clock::now();
  for (int tile = first; tile < last; ++tile) rasterize_tile(s, tile, none, w);
  w.stats.raster_seconds += seconds_since(t0);
}

}  // namespace specula::raster
