// The public Renderer (include/specula/renderer.h): checks the caller's view and options, turns
// them into FrameOptions, and draws through the chosen lane set's ViewRenderer
// (dispatch/lane_set.h) on a persistent WorkerPool. No exception leaves this file: each is
// turned into an error value here.
#include "specula/renderer.h"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <thread>

#include "dispatch/lane_choice.h"
#include "renderer/frame_options.h"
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
  std::unique_ptr<ViewRenderer> view_renderer;
  FrameOptions frame_options;
};

Renderer::Renderer(const RendererOptions& options) : state_(std::make_unique<State>()) {
  try {
    const Result<const LaneSet*> lanes = chosen_lane_set();
    if (!lanes) {
      state_->status = Error{lanes.error()};
      return;
    }
    state_->view_renderer = (*lanes)->make_view_renderer();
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
    if (!st.view_renderer->render(scene, st.frame_options, view, depth,
                                  whole ? Viewport{} : vp, *st.pool, &st.cancel, report))
      return Error{"cancelled"};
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
