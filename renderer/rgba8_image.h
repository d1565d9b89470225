// A whole frame into a new, tightly packed RGBA8 sRGB image: for the command line's tools and the
// tests, which want pixels in a vector rather than in memory of their own.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/scene_frame.h"

namespace specula {

struct Rgba8Image {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // 4 per pixel, rows top to bottom
  RenderResult result;
};

// render_scene into a new image of options.width x options.height. Throws
// std::invalid_argument on bad options.
Rgba8Image render_rgba8(const Scene& scene, const FrameOptions& options);

}  // namespace specula
