// The public Renderer (include/specula/renderer.h): checks the caller's view and options, turns
// them into FrameOptions, and draws through a reused SceneFrame on a persistent WorkerPool. No
// exception leaves this file: each is turned into an error value here.
#include "specula/renderer.h"

#include <algorithm>
#include <cstring>
#include <new>
#include <stdexcept>
#include <thread>

#include "renderer/scene_frame.h"
#include "renderer/worker_pool.h"

namespace specula {
namespace {

// Public options -> the frame's, into `out` (assigned member by member, so that its strings and
// vectors keep their capacity from frame to frame).
void to_frame_options(const RenderOptions& in, int width, int height, int threads,
                      FrameOptions& out) {
  out.width = width;
  out.height = height;
  out.ssaa = in.ssaa;
  out.threads = threads;
  out.camera = in.camera;
  out.cosn = in.cosn;
  out.material_cosn.resize(in.material_cosn.size());
  for (size_t i = 0; i < in.material_cosn.size(); ++i) {
    out.material_cosn[i].material = in.material_cosn[i].material;
    out.material_cosn[i].method = in.material_cosn[i].method;
  }
  out.tolerance = in.tolerance;
  out.overrides.has_model = in.model.has_value();
  out.overrides.model = in.model.value_or(ShadingModel::blinn);
  out.overrides.has_shininess = in.shininess.has_value();
  out.overrides.shininess = in.shininess.value_or(0.0f);
  out.exposure = in.exposure;
  out.background = in.background;
}

void fill_report(const RenderResult& setup, const DrawResult& drawn, int threads,
                 FrameReport& r) {
  r.wall_seconds = setup.wall_seconds + drawn.wall_seconds;
  r.setup_seconds = setup.stats.setup_seconds + setup.vertex_seconds;
  r.raster_seconds = drawn.stats.raster_seconds;
  r.shade_seconds = drawn.stats.shade_seconds;
  r.resolve_seconds = drawn.stats.resolve_seconds;
  r.triangles_in = setup.stats.triangles_in;
  r.triangles_culled = setup.stats.triangles_culled;
  r.triangles_clipped = setup.stats.triangles_clipped;
  r.triangles_invalid = setup.stats.triangles_invalid;
  r.triangles_rasterized = setup.stats.triangles_rasterized;
  r.samples_shaded = drawn.stats.samples_shaded;
  r.threads = threads;
  r.materials.resize(setup.materials.size());
  for (size_t i = 0; i < setup.materials.size(); ++i) {
    const MaterialChoice& c = setup.materials[i];
    MaterialReport& m = r.materials[i];
    m.material = c.material;
    m.method = c.method;
    m.n = c.n;
    m.bound = c.bound;
    m.bound_certified = c.bound_certified;
    m.bound_levels = c.bound_levels;
  }
}

// Releases the busy flag when render() returns, however it returns.
struct BusyGuard {
  std::atomic<bool>& busy;
  ~BusyGuard() { busy.store(false, std::memory_order_release); }
};

}  // namespace

struct Renderer::State {
  Status status;
  std::unique_ptr<WorkerPool> pool;
  std::atomic<bool> busy{false};
  std::atomic<bool> cancel{false};
  SceneFrame frame;
  FrameOptions frame_options;
  std::vector<unsigned char> band;  // one tile row of the whole image, for viewports
  std::vector<float> band_depth;     // its depth, when a depth view is given
};

Renderer::Renderer(const RendererOptions& options) : state_(std::make_unique<State>()) {
  try {
    if (options.executor) {
      if (!options.executor->submit)
        state_->status = Error{"executor: submit is empty"};
      else if (options.executor->concurrency < 1 || options.executor->concurrency > 1024)
        state_->status = Error{"executor: concurrency " +
                               std::to_string(options.executor->concurrency) +
                               " is outside 1..1024"};
      else
        state_->pool = std::make_unique<WorkerPool>(*options.executor);
    } else if (options.threads < 0 || options.threads > 1024) {
      state_->status = Error{"threads " + std::to_string(options.threads) +
                             " is outside 0..1024 (0: every CPU this process may run on)"};
    } else {
      state_->pool = std::make_unique<WorkerPool>(options.threads == 0 ? usable_cpus()
                                                                       : options.threads);
    }
  } catch (const std::system_error& e) {
    state_->status = Error{std::string("cannot start the worker threads: ") + e.what()};
  } catch (const std::bad_alloc&) {
    state_->status = Error{"out of memory starting the renderer"};
  }
}

Renderer::~Renderer() = default;

Status Renderer::status() const { return state_->status; }
int Renderer::threads() const { return state_->pool ? state_->pool->size() : 0; }

void Renderer::cancel() {
  if (state_->busy.load(std::memory_order_acquire)) state_->cancel.store(true);
}

Status Renderer::render(const Scene& scene, const RenderOptions& options, const ImageView& view,
                        FrameReport* report, const DepthView* depth) {
  State& st = *state_;
  if (!st.status) return st.status;
  if (st.busy.exchange(true, std::memory_order_acq_rel))
    return Error{"busy: render() was called while another render() of this Renderer runs"};
  BusyGuard guard{st.busy};
  st.cancel.store(false);

  const std::size_t pixel_bytes = bytes_per_pixel(view.format);
  if (view.format != PixelFormat::rgba8_srgb && view.format != PixelFormat::rgba32f_linear)
    return Error{"view: unknown pixel format"};
  if (view.pixels == nullptr) return Error{"view: pixels is null"};
  if (view.width < 1 || view.height < 1)
    return Error{"view: size " + std::to_string(view.width) + "x" + std::to_string(view.height) +
                 " is empty"};
  if (view.row_stride_bytes < static_cast<std::size_t>(view.width) * pixel_bytes)
    return Error{"view: row stride " + std::to_string(view.row_stride_bytes) +
                 " bytes is less than a row of " + std::to_string(view.width) + " pixels (" +
                 std::to_string(view.width * pixel_bytes) + " bytes)"};
  if (depth) {
    if (depth->depth == nullptr) return Error{"depth view: depth is null"};
    if (depth->width != view.width || depth->height != view.height)
      return Error{"depth view: size " + std::to_string(depth->width) + "x" +
                   std::to_string(depth->height) + " differs from the view's " +
                   std::to_string(view.width) + "x" + std::to_string(view.height)};
    if (depth->row_stride_bytes < static_cast<std::size_t>(view.width) * sizeof(float))
      return Error{"depth view: row stride " + std::to_string(depth->row_stride_bytes) +
                   " bytes is less than a row of " + std::to_string(view.width) + " floats"};
  }
  const Viewport& vp = options.viewport;
  const bool whole = vp.width == 0 && vp.height == 0;
  const int width = whole ? view.width : vp.width, height = whole ? view.height : vp.height;
  if (!whole && (vp.x < 0 || vp.y < 0 || vp.x + static_cast<int64_t>(view.width) > width ||
                 vp.y + static_cast<int64_t>(view.height) > height))
    return Error{"viewport: the view's " + std::to_string(view.width) + "x" +
                 std::to_string(view.height) + " pixels at (" + std::to_string(vp.x) + ", " +
                 std::to_string(vp.y) + ") do not fit the " + std::to_string(width) + "x" +
                 std::to_string(height) + " image"};

  try {
    to_frame_options(options, width, height, st.pool->size(), st.frame_options);
    st.frame.prepare(scene, st.frame_options, st.pool.get());
    raster::Target target;
    target.format = view.format == PixelFormat::rgba8_srgb ? raster::Target::Format::rgba8_srgb
                                                           : raster::Target::Format::rgba32f_linear;
    DrawResult drawn;
    if (whole || (vp.x == 0 && vp.y == 0 && view.width == width && view.height == height)) {
      target.pixels = view.pixels;
      target.row_stride_bytes = view.row_stride_bytes;
      if (depth) target.depth = depth->depth, target.depth_row_stride_bytes = depth->row_stride_bytes;
      drawn = st.frame.draw(target, *st.pool, {}, &st.cancel);
    } else {
      // One tile row of the whole image at a time into the band, then the view's part of it out.
      const int band_rows = st.frame.tile_rows_in_pixels();
      const std::size_t band_stride = static_cast<std::size_t>(width) * pixel_bytes;
      st.band.resize(band_stride * static_cast<std::size_t>(band_rows));
      target.pixels = st.band.data();
      target.row_stride_bytes = band_stride;
      if (depth) {
        st.band_depth.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(band_rows));
        target.depth = st.band_depth.data();
        target.depth_row_stride_bytes = static_cast<std::size_t>(width) * sizeof(float);
      }
      const int end_y = vp.y + view.height;
      for (int row0 = vp.y - vp.y % band_rows; row0 < end_y && !drawn.cancelled; row0 += band_rows) {
        target.first_row = row0;
        const DrawResult part = st.frame.draw(target, *st.pool, {row0, row0 + band_rows}, &st.cancel);
        drawn.stats += part.stats;
        drawn.wall_seconds += part.wall_seconds;
        drawn.cancelled = part.cancelled;
        for (int y = std::max(row0, vp.y); y < std::min(row0 + band_rows, end_y); ++y) {
          std::memcpy(static_cast<unsigned char*>(view.pixels) +
                          static_cast<std::size_t>(y - vp.y) * view.row_stride_bytes,
                      st.band.data() + static_cast<std::size_t>(y - row0) * band_stride +
                          static_cast<std::size_t>(vp.x) * pixel_bytes,
                      static_cast<std::size_t>(view.width) * pixel_bytes);
          if (depth)
            std::memcpy(reinterpret_cast<unsigned char*>(depth->depth) +
                            static_cast<std::size_t>(y - vp.y) * depth->row_stride_bytes,
                        &st.band_depth[static_cast<std::size_t>(y - row0) * width + vp.x],
                        static_cast<std::size_t>(view.width) * sizeof(float));
        }
      }
    }
    if (drawn.cancelled) return Error{"cancelled"};
    if (report) fill_report(st.frame.prepared(), drawn, st.pool->size(), *report);
  } catch (const std::invalid_argument& e) {
    return Error{e.what()};
  } catch (const std::bad_alloc&) {
    return Error{"out of memory"};
  } catch (const std::exception& e) {
    return Error{std::string("render failed: ") + e.what()};
  }
  return {};
}

}  // namespace specula
