// A Scene prepared for drawing: cameras, lights, the cos^n method per material, the vertex pass,
// triangle setup and binning (stage 1 of raster/frame.h). draw() then runs stages 2-4 (raster,
// shade, resolve) on a pool of workers, and may be called again to redraw.
//
// Reuse: prepare() again (same or another scene and options) keeps every allocation it can; a
// second prepare at the same size and scene topology (meshes, instances, materials and lights
// may change their values, not their counts) allocates nothing beyond what the first did.
// Keeps no reference to the Scene after prepare() returns.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include "raster/frame.h"
#include "renderer/cosn_choice.h"
#include "renderer/frame_camera.h"
#include "renderer/frame_options.h"
#include "renderer/scene_shader.h"
#include "renderer/vertex_pass.h"
#include "renderer/worker_pool.h"
#include "scene/scene.h"

namespace specula {

struct RenderResult {
  raster::FrameStats stats;       // counters; stage times are summed over threads
  double vertex_seconds = 0;      // the vertex pass, wall time (part of "setup" in reports)
  double wall_seconds = 0;        // the whole call
  std::vector<MaterialChoice> materials;
  int width = 0, height = 0;
};

// What one draw() did: stage 2-4 counters and times (summed over workers).
struct DrawResult {
  raster::FrameStats stats;
  double wall_seconds = 0;
  bool cancelled = false;  // stopped early: some tiles were not drawn
};

// Which tiles draw() renders: those whose pixel rows intersect [first_row, end_row) (a band of
// the image; the target's Target::first_row must be the band's first tile row's first pixel row).
struct TileRows {
  int first_row = 0;
  int end_row = 1 << 30;
};

class SceneFrame {
 public:
  SceneFrame();
  ~SceneFrame();
  SceneFrame(SceneFrame&&) noexcept;
  SceneFrame& operator=(SceneFrame&&) noexcept;

  // Stage 1, the vertex pass, triangle setup and binning split over the workers of `pool` (null:
  // this thread alone; the bytes are the same for any pool). Throws std::invalid_argument on bad
  // options or scene indices; nothing is kept then.
  void prepare(const Scene& scene, const FrameOptions& options, WorkerPool* pool = nullptr);

  // Stages 2-4 for the tiles of `rows` into `target`, on every worker of `pool`. Stops between
  // tiles once `cancel` reads true (DrawResult::cancelled). Not to be called concurrently on one
  // SceneFrame.
  DrawResult draw(const raster::Target& target, WorkerPool& pool, TileRows rows = {},
                  const std::atomic<bool>* cancel = nullptr) const;

  const std::vector<MaterialChoice>& materials() const { return prepared_.materials; }
  const RenderResult& prepared() const { return prepared_; }  // setup counters and times
  const raster::Frame& frame() const { return *frame_; }
  // Pixel rows of one tile row.
  int tile_rows_in_pixels() const;

 private:
  struct Workers;
  SceneShader shader_;
  CosnChooser chooser_;
  ChosenMethods chosen_;
  std::optional<raster::Frame> frame_;
  std::vector<InstanceVertices> vertices_;
  std::vector<InstanceTransform> transforms_;  // per instance
  std::vector<char> drawn_;                    // per instance: not wholly discarded
  std::vector<Bounds> part_bounds_;            // per worker and instance, world bounds
  std::vector<Bounds> instance_bounds_;        // per instance (for the cos^n choice)
  std::unique_ptr<Workers> workers_;  // per-worker tile scratch, reused
  RenderResult prepared_;
};

// A scene prepared once and drawn with its own threads (options.threads): for tests, the
// command line and benchmarks. Throws std::invalid_argument on bad options; nothing is drawn then.
class PreparedScene {
 public:
  PreparedScene(const Scene& scene, const FrameOptions& options);
  // Draws every tile into `target` (options.width x options.height pixels of target.format,
  // owned by the caller). Not to be called concurrently on one PreparedScene.
  RenderResult render(const raster::Target& target) const;
  const std::vector<MaterialChoice>& materials() const { return frame_.materials(); }
  const RenderResult& prepared() const { return frame_.prepared(); }

 private:
  SceneFrame frame_;
  std::unique_ptr<WorkerPool> pool_;
};

// Prepares and draws `scene` into `target` (options.width x options.height pixels of
// target.format, owned by the caller). Throws std::invalid_argument on bad options; nothing is
// written then.
RenderResult render_scene(const Scene& scene, const FrameOptions& options,
                          const raster::Target& target);

}  // namespace specula
