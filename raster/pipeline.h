// The renderer: draws a Scene with the Phong/Blinn shader through the rasterizer (raster/frame.h).
// The only file in raster/ that walks a Scene. Shared by `specula render`, the tests and the
// benchmarks.
//
//   camera      scene camera `camera` (or the first; a framing camera when the scene has none);
//               the image's aspect ratio is always used (the camera's own aspect is ignored so
//               that pixels stay square)
//   vertices    per instance: clip-space positions and the varyings world position (3),
//               world normal by the inverse-transpose (3), vertex colour RGBA (4, only when a
//               mesh of the scene has colours)
//   draws       one per instance; cull back faces unless the material is double-sided (then
//               none, and the normal flips on back faces); an instance with a negative
//               determinant has its winding flipped
//   materials   cos^n method per material: a named method, or "auto" (the cheapest method by
//               Method::nominal_ns whose certified bound keeps every 8-bit level within
//               `tolerance`, DESIGN.md); overrides of model and shininess
//   threads     tiles are rendered by `threads` std::threads (bytes do not depend on it), each
//               with FTZ+DAZ set (ScopedFlushDenormals), restored on return
//
// Thread safety: render_scene may be called from several threads with different targets.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "raster/frame.h"
#include "scene/scene.h"
#include "shading/phong_blinn.h"
#include "shading/shading_material.h"

namespace specula {

struct RenderOptions {
  int width = 1280, height = 720;  // pixels, 1..16384 each
  int ssaa = 1;                    // 1, 2 or 4: ssaa x ssaa samples per pixel (ordered grid)
  int threads = 1;                 // >= 1
  int camera = -1;                 // index into Scene::cameras; -1: the first, or framing
  std::string cosn = "exact";      // a cos^n method name (cosn::find_method) or "auto"
  double tolerance = 1.0;          // 8-bit sRGB levels, for cosn == "auto"
  MaterialOverrides overrides;     // --model, --shininess
  float exposure = 1.0f;           // multiplies Scene::exposure
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};  // linear RGBA where nothing is drawn
};

// The cos^n method a material is shaded with, and the worst 8-bit error its bound allows.
struct MaterialChoice {
  std::string material;     // Material::name (or "material K")
  std::string method;       // cos^n method name
  double n = 0;             // exponent after overrides
  double bound = 0;         // certified max |S - x^n| (the method prepared for cosn_exponent;
                            // under auto, at least the skipped tail's)
  double bound_levels = 0;  // bound x max_channel Σ ks·IP·exposure x 255 x 12.92
  // Under auto: the cos^n input (Phong R·V, Blinn (N·H)^2) at or below which S is shaded as 0
  // without evaluating it, chosen so that the skipped x^n is worth at most half the tolerance;
  // 0 otherwise (named methods skip only where they return 0, with the same bits).
  double skip_below = 0;
};

struct RenderResult {
  raster::FrameStats stats;       // counters; stage times are summed over threads
  double vertex_seconds = 0;      // vertex transform (part of "setup" in reports)
  double wall_seconds = 0;        // whole render_scene call
  std::vector<MaterialChoice> materials;
  int width = 0, height = 0;
};

// The camera of a frame: clip from world (OpenGL conventions, see raster/frame.h), whether the
// projection has a far plane, and the viewer for V. Shared with the reference renderer in tests
// so that both rasterize the same clip-space vertices.
struct FrameCamera {
  glm::mat4 clip_from_world{1.0f};
  bool far_plane = true;
  Viewer viewer;
};
FrameCamera frame_camera(const Scene& scene, const RenderOptions& options);

// The clip-space position of an object-space point of an instance, exactly as render_scene
// computes it: (clip_from_world * world) * p in float.
glm::mat4 clip_from_object(const FrameCamera& camera, const Instance& instance);

// Checks `options` against `scene` (sizes, ssaa, threads, camera index, cos^n name, tolerance);
// throws std::invalid_argument naming the value and the problem. render_scene calls it first.
void validate_render_options(const Scene& scene, const RenderOptions& options);
// The checks that need no scene (everything but the camera index), for failing fast.
void validate_render_options(const RenderOptions& options);

// The method chosen for each material (what render_scene will use), without rendering.
std::vector<MaterialChoice> choose_cosn_methods(const Scene& scene, const RenderOptions& options);

// A scene prepared for drawing at one size and set of options: cameras, lights, cos^n methods
// per material, clip-space vertices, triangle setup and binning (stage 1). render() draws it
// (stages 2-4: rasterization, shading, resolve) and may be called again, e.g. to time those
// stages without setup or to redraw into another target. Keeps no reference to the Scene.
// Throws std::invalid_argument on bad options; nothing is drawn then.
class PreparedScene {
 public:
  PreparedScene(const Scene& scene, const RenderOptions& options);
  ~PreparedScene();
  PreparedScene(PreparedScene&&) noexcept;
  PreparedScene& operator=(PreparedScene&&) noexcept;

  // Draws every tile into `target` (options.width x options.height pixels of target.format,
  // owned by the caller). Stats and times of this draw only (setup_seconds 0). Not to be
  // called concurrently on one PreparedScene.
  RenderResult render(const raster::Target& target) const;
  const std::vector<MaterialChoice>& materials() const;
  const RenderResult& prepared() const;  // setup counters and times, materials

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Renders `scene` into `target` (options.width x options.height pixels of target.format, owned by
// the caller). Throws std::invalid_argument on bad options; nothing is written then.
RenderResult render_scene(const Scene& scene, const RenderOptions& options,
                          const raster::Target& target);

// Convenience for tests and tools: an RGBA8 sRGB image, rows top to bottom, tightly packed.
struct Rgba8Image {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // 4 per pixel
  RenderResult result;
};
Rgba8Image render_rgba8(const Scene& scene, const RenderOptions& options);

}  // namespace specula
