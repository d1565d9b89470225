// The camera of a frame: the scene camera chosen by FrameOptions::camera (or the first; a framing
// camera when the scene has none), with the image's aspect ratio (the camera's own aspect is
// ignored so that pixels stay square).
#pragma once

#include <glm/glm.hpp>

#include "renderer/frame_options.h"
#include "scene/scene.h"
#include "shading/phong_blinn.h"

namespace specula {

// Clip from world (OpenGL conventions, see raster/frame.h), whether the projection has a far
// plane, and the viewer for V. Shared with the reference renderer in tests so that both
// rasterize the same clip-space vertices.
struct FrameCamera {
  glm::mat4 clip_from_world{1.0f};
  bool far_plane = true;
  Viewer viewer;
};
FrameCamera frame_camera(const Scene& scene, const FrameOptions& options);

// The clip-space position of an object-space point of an instance, exactly as the vertex pass
// computes it: (clip_from_world * world) * p in float.
glm::mat4 clip_from_object(const FrameCamera& camera, const Instance& instance);

}  // namespace specula
