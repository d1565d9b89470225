#include "renderer/view_renderer.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "renderer/scene_frame.h"
#include "renderer/worker_pool.h"

namespace specula {
namespace {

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

class SceneFrameViewRenderer final : public ViewRenderer {
 public:
  bool render(const Scene& scene, const FrameOptions& options, const ImageView& view,
              const DepthView* depth, const Viewport& vp, WorkerPool& pool,
              const std::atomic<bool>* cancel, FrameReport* report) override {
    const std::size_t pixel_bytes = bytes_per_pixel(view.format);
    const int width = options.width, height = options.height;
    frame_.prepare(scene, options, &pool);
    raster::Target target;
    target.format = view.format == PixelFormat::rgba8_srgb ? raster::Target::Format::rgba8_srgb
                                                           : raster::Target::Format::rgba32f_linear;
    DrawResult drawn;
    if (vp.x == 0 && vp.y == 0 && view.width == width && view.height == height) {
      target.pixels = view.pixels;
      target.row_stride_bytes = view.row_stride_bytes;
      if (depth) target.depth = depth->depth, target.depth_row_stride_bytes = depth->row_stride_bytes;
      drawn = frame_.draw(target, pool, {}, cancel);
    } else {
      // One tile row of the whole image at a time into the band, then the view's part of it out.
      const int band_rows = frame_.tile_rows_in_pixels();
      const std::size_t band_stride = static_cast<std::size_t>(width) * pixel_bytes;
      band_.resize(band_stride * static_cast<std::size_t>(band_rows));
      target.pixels = band_.data();
      target.row_stride_bytes = band_stride;
      if (depth) {
        band_depth_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(band_rows));
        target.depth = band_depth_.data();
        target.depth_row_stride_bytes = static_cast<std::size_t>(width) * sizeof(float);
      }
      const int end_y = vp.y + view.height;
      for (int row0 = vp.y - vp.y % band_rows; row0 < end_y && !drawn.cancelled; row0 += band_rows) {
        target.first_row = row0;
        const DrawResult part = frame_.draw(target, pool, {row0, row0 + band_rows}, cancel);
        drawn.stats += part.stats;
        drawn.wall_seconds += part.wall_seconds;
        drawn.cancelled = part.cancelled;
        for (int y = std::max(row0, vp.y); y < std::min(row0 + band_rows, end_y); ++y) {
          std::memcpy(static_cast<unsigned char*>(view.pixels) +
                          static_cast<std::size_t>(y - vp.y) * view.row_stride_bytes,
                      band_.data() + static_cast<std::size_t>(y - row0) * band_stride +
                          static_cast<std::size_t>(vp.x) * pixel_bytes,
                      static_cast<std::size_t>(view.width) * pixel_bytes);
          if (depth)
            std::memcpy(reinterpret_cast<unsigned char*>(depth->depth) +
                            static_cast<std::size_t>(y - vp.y) * depth->row_stride_bytes,
                        &band_depth_[static_cast<std::size_t>(y - row0) * width + vp.x],
                        static_cast<std::size_t>(view.width) * sizeof(float));
        }
      }
    }
    if (drawn.cancelled) return false;
    if (report) fill_report(frame_.prepared(), drawn, pool.size(), *report);
    return true;
  }

 private:
  SceneFrame frame_;
  std::vector<unsigned char> band_;  // one tile row of the whole image, for viewports
  std::vector<float> band_depth_;    // its depth, when a depth view is given
};

}  // namespace

std::unique_ptr<ViewRenderer> make_view_renderer() {
  return std::make_unique<SceneFrameViewRenderer>();
}

}  // namespace specula
