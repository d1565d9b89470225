// Scene camera -> clip-space transform of a frame (see renderer/frame_camera.h).
#include "renderer/frame_camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include "scene/framing_camera.h"

namespace specula {

FrameCamera frame_camera(const Scene& scene, const FrameOptions& options) {
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  const Camera cam = scene.cameras.empty() ? framing_camera(scene, aspect)
                                           : scene.cameras[options.camera < 0 ? 0 : options.camera];
  FrameCamera out;
  glm::mat4 projection;
  if (cam.type == Camera::Type::perspective) {
    if (cam.zfar > cam.znear) {
      projection = glm::perspective(cam.yfov, aspect, cam.znear, cam.zfar);
    } else {
      projection = glm::infinitePerspective(cam.yfov, aspect, cam.znear);
      out.far_plane = false;
    }
  } else {
    const float zfar = cam.zfar > cam.znear ? cam.zfar : cam.znear + 1e6f;
    projection = glm::ortho(-cam.xmag, cam.xmag, -cam.ymag, cam.ymag, cam.znear, zfar);
  }
  out.clip_from_world = projection * glm::inverse(cam.world);
  out.viewer.position = glm::vec3(cam.world[3]);
  out.viewer.orthographic = cam.type == Camera::Type::orthographic;
  out.viewer.to_viewer = glm::normalize(glm::vec3(cam.world[2]));
  return out;
}

glm::mat4 clip_from_object(const FrameCamera& camera, const Instance& instance) {
  return camera.clip_from_world * instance.world;
}

}  // namespace specula
