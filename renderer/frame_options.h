// What one frame of a Scene is drawn with: image size, supersampling, threads, camera, the cos^n
// choice and the material overrides. The public specula::FrameOptions (include/specula/
// renderer.h) is converted into this; the command line, tests and benchmarks fill it directly.
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

#include "scene/scene.h"
#include "shading/shading_material.h"

namespace specula {

// A per-material cos^n method that replaces FrameOptions::cosn for that material.
struct MaterialCosnOverride {
  int material = 0;    // index into Scene::materials
  std::string method;  // a method name (cosn::find_method) or "auto"
};

struct FrameOptions {
  int width = 1280, height = 720;  // pixels, 1..16384 each
  int ssaa = 1;                    // 1, 2 or 4: ssaa x ssaa samples per pixel (ordered grid)
  int threads = 1;                 // >= 1
  int camera = -1;                 // index into Scene::cameras; -1: the first, or framing
  std::string cosn = "exact";      // a cos^n method name (cosn::find_method) or "auto"
  std::vector<MaterialCosnOverride> material_cosn;  // per material, replaces `cosn`
  double tolerance = 1.0;          // 8-bit sRGB levels, for cosn == "auto"
  MaterialOverrides overrides;     // --model, --shininess
  float exposure = 1.0f;           // multiplies Scene::exposure
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};  // linear RGBA where nothing is drawn
};

// Checks `options` against `scene` (sizes, ssaa, threads, camera index, cos^n names, material
// indices, tolerance); throws std::invalid_argument naming the value and the problem.
void validate_frame_options(const Scene& scene, const FrameOptions& options);
// The checks that need no scene (everything but the camera and material indices), for failing
// fast before a file is loaded.
void validate_frame_options(const FrameOptions& options);

}  // namespace specula
