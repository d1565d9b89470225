// A frame of the rasterizer: the API that the renderer's pipeline (and tests, benchmarks) code
// against; it takes clip-space vertices, so the vertex pass is the caller's.
//
// Stages, each a separate pass so that its time is real (FrameStats), each in its own file:
//   1. setup + binning  Frame::prepare() (raster/draw_setup.cpp): per draw, vertices to screen
//                       (raster/snap.h: snapped once to 24.8 fixed point), near/far and
//                       guard-band clipping (raster/clip.h), triangle setup eight at a time in
//                       lanes (raster/triangle_setup.h), binning into 64x64-sample tiles
//                       (raster/binning.h).
//   2. rasterization    per tile (raster/tile_raster.cpp): scanline spans, exact top-left rule,
//                       reversed-Z depth test, written into the tile's visibility buffer (depth +
//                       triangle per sample). Draws with `needs_discard` ask the shader's
//                       discard() here.
//   3. shading          per tile (raster/tile_shade.cpp): the visible samples, grouped by draw,
//                       in full batches of 8 (lanes from different triangles of one draw); each
//                       sample shaded once.
//   4. resolve          per tile (raster/tile_resolve.cpp): ssaa average, into the caller's
//                       RGBA8 (sRGB) or RGBA32F.
// Stages 2-4 run per tile with per-tile state only (TileWorker; the tile driver is
// raster/frame.cpp), so tiles can be rendered from any thread in any order with the same bytes;
// each tile draws its triangles in submission order.
//
// What the pipeline must provide, per draw (DrawInput):
//   - clip-space positions, one glm::vec4 per vertex, OpenGL conventions: a right-handed camera
//     looking down -Z and a projection giving w = -z_eye (perspective) or w = 1 (orthographic),
//     z/w in [-1, 1] from near to far (glm::perspective / glm::infinitePerspective / glm::ortho).
//     Depth written and tested is reversed-Z: depth = (w - z) / (2w) = 1 at near, 0 at far
//     (0 at infinity for an infinite far plane); the test is depth >= stored.
//   - num_varyings floats per vertex (FrameDesc::num_varyings, the same for every draw),
//     interpolated perspective-correct; for example world position, normal, uv.
//   - 3 indices per triangle, into the vertex arrays (out-of-range indices: the triangle is
//     dropped and counted in FrameStats::triangles_invalid; the caller should report them).
//   - cull mode, which winding is front (glTF: counter-clockwise in NDC, i.e. as seen by the
//     camera; flip it for instances whose world matrix has a negative determinant), a draw id
//     handed to the shader (e.g. the material), and whether the shader's discard() must run.
// The arrays must stay valid until prepare() returns; nothing is kept after that.
//
// Shader type (a template argument, no virtual calls per pixel):
//     void shade(const PixelBatch& batch, F8 rgb[3]) const;      // linear colour, batch.mask lanes
//     M8 discard(const PixelBatch& batch) const;                 // optional: lanes to drop
// shade() may be called from several threads at once (one per tile worker). discard() runs in the
// rasterization pass for draws with needs_discard only, with the same varyings shade() gets.
#pragma once

#include <glm/glm.hpp>

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "raster/pixel_batch.h"
#include "raster/shade_group.h"

namespace specula::raster {

inline constexpr int kMaxViewport = 16384;  // per side, in samples (width * ssaa)
inline constexpr int kTileSize = 64;         // tile side in samples

enum class CullMode : uint8_t { none, back, front };

struct FrameDesc {
  int width = 0, height = 0;  // output pixels, 1..16384; width*ssaa and height*ssaa <= 16384
  int ssaa = 1;               // 1, 2 or 4: ordered grid of ssaa x ssaa samples per pixel
  int num_varyings = 0;       // 0..kMaxVaryings floats per vertex
  bool needs_derivatives = false;  // fill PixelBatch::ddx/ddy
  bool far_plane = true;      // clip against z <= w; false for an infinite-far projection
  glm::vec4 background{0.0f, 0.0f, 0.0f, 0.0f};  // linear RGB + alpha where nothing is drawn
};

struct DrawInput {
  std::span<const glm::vec4> positions;  // clip space, one per vertex
  std::span<const float> varyings;       // num_varyings per vertex (empty when 0)
  std::span<const uint32_t> indices;     // 3 per triangle
  CullMode cull = CullMode::back;
  bool front_ccw = true;       // front faces are counter-clockwise in NDC (+y up)
  uint32_t draw_id = 0;        // PixelBatch::draw
  bool needs_discard = false;  // call Shader::discard() for this draw
};

// Caller-owned output image. RGBA8: 4 bytes per pixel, sRGB-encoded RGB through an exact table,
// alpha = coverage (255 where every sample is covered) over the background alpha. RGBA32F: 4 floats
// per pixel, linear. row_stride_bytes >= width * bytes per pixel; rows top to bottom.
struct Target {
  enum class Format : uint8_t { rgba8_srgb, rgba32f_linear };
  Format format = Format::rgba8_srgb;
  void* pixels = nullptr;
  std::size_t row_stride_bytes = 0;
  // `pixels` points at image row first_row (a band of the image, e.g. for a thread or a test);
  // only tiles whose pixel rows lie in the band may be rendered into it. 0: the whole image.
  int first_row = 0;
  // Optional depth image (null: none), rows as `pixels` (starting at first_row): per pixel the
  // reversed-Z depth (w - z) / (2w) of its nearest covered sample, 1 at the near plane, 0 at the
  // far plane (and at infinity); 0 where no sample is covered.
  float* depth = nullptr;
  std::size_t depth_row_stride_bytes = 0;
};

// Counters and per-stage times. Times are seconds of the thread(s) that ran the stage.
struct FrameStats {
  uint64_t triangles_in = 0;          // submitted
  uint64_t triangles_invalid = 0;     // index out of range, NaN/inf position, w <= 0 after clipping
  uint64_t triangles_culled = 0;      // back/front face, zero area, outside the view, off screen or
                                      // covering no sample
  uint64_t triangles_clipped = 0;     // needed near/far or guard-band clipping
  uint64_t triangles_rasterized = 0;  // set up and binned (clipped pieces count one each)
  uint64_t samples_depth_passed = 0;  // depth-test passes (> samples visible means overdraw)
  uint64_t samples_shaded = 0;        // samples handed to shade()
  double setup_seconds = 0, raster_seconds = 0, shade_seconds = 0, resolve_seconds = 0;
  FrameStats& operator+=(const FrameStats& o);
};

class Frame;

// Per-thread scratch for rendering tiles: tile buffers (cache sized) and stats. One per thread;
// reusable across frames.
class TileWorker {
 public:
  TileWorker();
  ~TileWorker();
  TileWorker(TileWorker&&) noexcept;
  TileWorker& operator=(TileWorker&&) noexcept;
  const FrameStats& stats() const;  // raster/shade/resolve times and sample counters so far
  void reset_stats();
  // Sizes the per-tile scratch for any tile of `frame`, so that rendering its tiles allocates
  // nothing, whichever tiles this worker gets.
  void reserve_for(const Frame& frame);
  struct State;

 private:
  std::unique_ptr<State> state_;
  friend class Frame;
};

// Type-erased shader calls: one indirect call per group of samples of a draw in a tile, with
// shade() inlined into that group's loop (raster/shade_group.h); discard() one call per batch.
struct ShaderCalls {
  const void* shader = nullptr;
  void (*shade_group)(const void* shader, const ShadeGroup& group) = nullptr;
  M8 (*discard)(const void* shader, const PixelBatch& batch) = nullptr;  // null: none
};

template <class Shader>
ShaderCalls shader_calls(const Shader& shader) {
  ShaderCalls calls;
  calls.shader = &shader;
  calls.shade_group = [](const void* s, const ShadeGroup& group) {
    shade_group_any(*static_cast<const Shader*>(s), group);
  };
  if constexpr (requires(const Shader& s, const PixelBatch& b) {
                  { s.discard(b) } -> std::same_as<M8>;
                }) {
    calls.discard = [](const void* s, const PixelBatch& b) {
      return static_cast<const Shader*>(s)->discard(b);
    };
  }
  return calls;
}

// Threads for Frame::prepare(): run(pool, job, call) calls call(job, w) once for every worker w in
// [0, count), all at once (a pool's workers, the calling thread among them), and returns when
// all have returned; `call` does not throw. The default: the calling thread alone.
struct SetupThreads {
  int count = 1;
  const void* pool = nullptr;
  void (*run)(const void* pool, const void* job, void (*call)(const void* job, int worker)) = nullptr;
  template <class Job>
  void operator()(const Job& job) const {
    if (count <= 1 || run == nullptr) return job(0);
    run(pool, &job, [](const void* j, int w) { (*static_cast<const Job*>(j))(w); });
  }
};

// One frame: describe it, add draws, prepare() (stage 1), then render its tiles (stages 2-4).
// Errors (bad sizes, ssaa, num_varyings, a draw of more than 2^31 - 1 vertices, varyings array
// too short) throw std::invalid_argument
// with a message naming the value; nothing is drawn then.
class Frame {
 public:
  explicit Frame(const FrameDesc& desc);
  ~Frame();
  Frame(Frame&&) noexcept;
  Frame& operator=(Frame&&) noexcept;

  const FrameDesc& desc() const;
  // Drops every draw, triangle and bin and zeroes stats(), keeping the allocations: one Frame
  // can serve a render loop without reallocating.
  void reset();
  void add_draw(const DrawInput& draw);  // keeps the spans until prepare()
  // Whether prepare() drops, before setup, the triangles whose sample box holds one sample
  // centre that they do not cover (on by default; off only to show that no pixel changes).
  void set_cull_uncovering(bool on);
  // Stage 1 for every draw added since construction (or the last prepare()), split over
  // `threads`: the same triangles in every bin, in submission order (so the same bytes), for any
  // count.
  void prepare(const SetupThreads& threads = {});

  int tiles_x() const;
  int tiles_y() const;
  std::size_t num_draws() const;  // draws prepared
  int num_tiles() const { return tiles_x() * tiles_y(); }

  // Stages 2-4 for tiles [first, last) in row-major tile order, into target. Thread safe for
  // disjoint tile ranges with one TileWorker per thread; Frame is only read.
  template <class Shader>
  void render_tiles(const Shader& shader, const Target& target, int first, int last,
                    TileWorker& worker) const {
    render_tiles_erased(shader_calls(shader), target, first, last, worker);
  }
  // Stage 2 only, without a shader (a depth pre-pass; also how bench/ measures raster speed): the
  // tiles' visibility buffers are filled and thrown away; draws with needs_discard are drawn as
  // if they discarded nothing.
  void rasterize_tiles(int first, int last, TileWorker& worker) const;
  // All tiles on the calling thread; worker stats merged into stats().
  template <class Shader>
  void render(const Shader& shader, const Target& target) {
    TileWorker worker;
    render_tiles(shader, target, 0, num_tiles(), worker);
    merge_stats(worker.stats());
  }

  const FrameStats& stats() const;  // setup counters/time, plus merged worker stats
  void merge_stats(const FrameStats& worker_stats);

  void render_tiles_erased(const ShaderCalls& shader, const Target& target, int first, int last,
                           TileWorker& worker) const;
  struct State;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace specula::raster
