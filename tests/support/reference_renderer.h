// The reference renderer: draws a Scene like render_scene (raster/pipeline.h) but slowly and in
// double precision: coverage and perspective-correct barycentrics from the scalar oracle
// rasterizer (tests/support/oracle_rasterizer.h), attributes interpolated in double from the
// mesh (not from the fast path's float varyings), shading by reference_shade (exact std::pow with
// the cosn rule), exact sRGB encoding. It shares with the fast path only the clip-space vertices
// (frame_camera, clip_from_object), which define what is covered.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/scene_frame.h"
#include "scene/scene.h"

namespace specula::test {

struct ReferenceImage {
  int width = 0, height = 0;
  std::vector<double> linear;  // 3 per pixel, linear RGB after the ssaa average (unclamped)
  std::vector<double> srgb;    // 3 per pixel, sRGB in [0, 255] before rounding
};

// Uses options.width/height/ssaa/camera/overrides/exposure/background; ignores cosn and threads.
ReferenceImage reference_render(const Scene& scene, const FrameOptions& options);

// Max over pixels and RGB channels of |round(reference) - fast| (fast: RGBA8).
int max_level_difference(const ReferenceImage& reference, const std::vector<uint8_t>& rgba8);

}  // namespace specula::test
