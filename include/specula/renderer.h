// Rendering a Scene into memory the caller owns.
//
//   specula::Renderer renderer;                       // every CPU it may run on
//   specula::Result<specula::Scene> scene = specula::builtin_scene("default");
//   std::vector<uint32_t> pixels(1280 * 720);
//   specula::ImageView view{pixels.data(), 1280, 720, 1280 * 4, specula::PixelFormat::rgba8_srgb};
//   specula::Status s = renderer.render(*scene, {}, view);
//   if (!s) std::fprintf(stderr, "%s\n", s.error().c_str());
//
// A Renderer is made once and reused frame after frame: it owns its worker threads (started in
// the constructor, none per frame) and its frame memory, which only grows. At a given size and
// scene topology (the counts of meshes, vertices, triangles, instances, materials, lights),
// render() allocates no heap memory once its memory has grown to the frame's needs: a frame
// that puts no more triangles into more screen tiles, and clips no more triangles at the near
// plane, than an earlier frame allocates nothing. Cameras, transforms, lights and materials may
// change their values between frames. Images are deterministic: the same scene, options,
// library build and CPU give the same bytes for any thread count.
//
// Threads: two Renderers may render at once on different threads, and may share one Scene (a
// render only reads it). One Renderer renders one frame at a time: a render() that starts while
// another is running on the same Renderer returns an error value at once ("busy") and leaves
// both views alone. cancel() may be called from any thread.
//
// Floating point: rendering runs with flush-to-zero and denormals-are-zero set on every thread
// that takes part; the calling thread takes part, and its floating-point mode (MXCSR) is
// restored before render() returns.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "specula/export.h"
#include "specula/glm_layout.h"
#include "specula/image.h"
#include "specula/result.h"
#include "specula/scene.h"

namespace specula {

// Runs tasks for the renderer, when the caller wants its own threads to do the work (a job
// system, a thread pool it already has). During render(), on the calling thread, the renderer
// calls submit() `concurrency - 1` times, each with a task that renders tiles until none are
// left; the calling thread renders tiles too. render() returns only after every submitted task
// has returned, so the tasks may run on any threads, in any order, even inside submit() itself;
// a task never waits for another task. Tasks set FTZ/DAZ for their duration and restore the
// running thread's MXCSR.
struct Executor {
  int concurrency = 1;                                    // threads that may render at once, >= 1
  std::function<void(std::function<void()> task)> submit;  // must run each task exactly once
};

struct RendererOptions {
  int threads = 0;  // 0: every CPU this process may run on (its affinity mask); else 1..1024
                    // (ignored with an executor)
  std::optional<Executor> executor;  // when set, the renderer starts no thread of its own
};

// A material's own cos^n method, replacing RenderOptions::cosn for it.
struct MaterialCosn {
  int material = 0;    // index into Scene::materials
  std::string method;  // a method name (specula/cosn.h) or "auto"
};

// The part of a larger, virtual image that a render draws: the frame is set up for the whole
// width x height, and the view receives the pixels [x, x + view.width) x [y, y + view.height).
// Rendering a big image in strips this way gives the bytes of one whole render, with memory
// bounded by the strip. width = height = 0: the view is the whole image.
struct Viewport {
  int width = 0, height = 0;  // the whole image, pixels, 1..16384 each (width * ssaa too)
  int x = 0, y = 0;           // the view's top-left pixel in it
};

struct RenderOptions {
  int camera = -1;  // index into Scene::cameras; -1: the first, or a framing camera if none
  // The cos^n method of every material: a name from specula/cosn.h, "exact", or "auto" (per
  // material, the cheapest method whose bound keeps every 8-bit sRGB level within `tolerance`;
  // auto trusts each method's bound as stated: certified or estimated).
  std::string cosn = "auto";
  double tolerance = 1.0;                 // 8-bit sRGB levels, > 0
  std::vector<MaterialCosn> material_cosn;
  std::optional<ShadingModel> model;      // replaces every material's model
  std::optional<float> shininess;         // replaces every material's n, [0, 10000]
  int ssaa = 1;                           // 1, 2 or 4: ssaa x ssaa samples per pixel
  float exposure = 1.0f;                  // multiplies Scene::exposure, >= 0
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};  // linear RGBA where nothing is drawn
  Viewport viewport;
};

// The cos^n method a material was shaded with.
struct MaterialReport {
  std::string material;      // its name, or "material K"
  std::string method;
  double n = 0;              // the exponent after overrides
  double bound = 0;          // max |S - x^n| the method's bound allows (auto: with the tail)
  bool bound_certified = false;  // proved (true) or estimated by sampling (false)
  double bound_levels = 0;   // that bound in 8-bit sRGB levels of this scene
};

// What a frame cost and what it drew. Times in seconds; stage times are summed over threads.
struct FrameReport {
  double wall_seconds = 0;
  double setup_seconds = 0;    // vertex pass, triangle setup and binning
  double raster_seconds = 0, shade_seconds = 0, resolve_seconds = 0;
  uint64_t triangles_in = 0, triangles_culled = 0, triangles_clipped = 0,
           triangles_invalid = 0, triangles_rasterized = 0;
  uint64_t samples_shaded = 0;
  int threads = 0;
  std::vector<MaterialReport> materials;
};

class SPECULA_API Renderer {
 public:
  // Starts the worker threads. A bad option or a thread that cannot be started is reported by
  // status() (and every render() then returns it).
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Whether the renderer is usable, and if not, why.
  Status status() const;
  // Worker count (the calling thread included).
  int threads() const;

  // Draws `scene` into `view` (and the report into *report, the depth into *depth when given; a
  // reused report's vectors keep their capacity, so it allocates nothing). Errors are values, with nothing written to
  // the view: bad options (a message naming the value), a view whose size, stride or pointer
  // does not fit, scene indices out of range, "busy", out of memory. A cancelled frame returns
  // the error "cancelled" and leaves the view partly drawn.
  Status render(const Scene& scene, const RenderOptions& options, const ImageView& view,
                FrameReport* report = nullptr, const DepthView* depth = nullptr);

  // Stops the frame in progress, if any, between tiles; render() then returns "cancelled".
  // Thread-safe; no effect when no frame is running.
  void cancel();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace specula
