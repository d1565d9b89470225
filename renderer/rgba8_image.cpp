#include "renderer/rgba8_image.h"

namespace specula {

Rgba8Image render_rgba8(const Scene& scene, const FrameOptions& options) {
  validate_frame_options(scene, options);
  Rgba8Image image;
  image.width = options.width;
  image.height = options.height;
  image.pixels.assign(static_cast<size_t>(options.width) * options.height * 4, 0);
  raster::Target target;
  target.format = raster::Target::Format::rgba8_srgb;
  target.pixels = image.pixels.data();
  target.row_stride_bytes = static_cast<size_t>(options.width) * 4;
  image.result = render_scene(scene, options, target);
  return image;
}

}  // namespace specula
