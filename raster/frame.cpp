// Frame: its validation and bookkeeping, and the tile driver of stages 2-4: per tile, on the
// calling thread, the raster, shade and resolve passes (tile_passes.h) in turn, with each pass
// timed. Stage 1, prepare(), is draw_setup.cpp.
#include "raster/frame.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "raster/frame_state.h"
#include "raster/tile_buffers.h"
#include "raster/tile_passes.h"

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
void TileWorker::reserve_for(const Frame& frame) {
  // tile_shade.cpp: seven lists of kTileSamples + 8 entries, and per tile one group per draw.
  state_->visible.reserve(7 * (kTileSamples + 8));
  state_->group_count.reserve(frame.num_draws() + 1);
  state_->group_fill.reserve(frame.num_draws());
}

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
  s.bins.start.assign(static_cast<std::size_t>(s.num_tiles()) + 1, 0);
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
  s.bins.slots.clear();
  std::fill(s.bins.start.begin(), s.bins.start.end(), 0);
  s.stats = FrameStats{};
}
void Frame::set_cull_uncovering(bool on) { state_->cull_uncovering = on; }
int Frame::tiles_x() const { return state_->tiles_x; }
int Frame::tiles_y() const { return state_->tiles_y; }
std::size_t Frame::num_draws() const { return state_->draws.size(); }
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

void Frame::render_tiles_erased(const ShaderCalls& shader, const Target& target, int first,
                                int last, TileWorker& worker) const {
  const State& s = *state_;
  TileWorker::State& w = *worker.state_;
  first = std::max(first, 0);
  last = std::min(last, s.num_tiles());
  for (int tile = first; tile < last; ++tile) {
    const auto t0 = std::chrono::steady_clock::now();
    rasterize_tile(s, tile, shader, w);
    // The next tile's triangle records: fetched during this tile's shade and resolve passes, they
    // are in the cache when its raster pass starts. Issued here, apart from the plane records
    // below: both at once would be one burst of misses in the resolve's way.
    if (tile + 1 < last) prefetch_raster_records(s, tile + 1);
    const auto t1 = std::chrono::steady_clock::now();
    shade_tile(s, tile, shader, w);
    const auto t2 = std::chrono::steady_clock::now();
    // The next tile's plane records: fetched during this resolve and the next raster pass, they
    // are in the cache when its shade pass starts.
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
