// The framing camera (see framing_camera.h). The fit: a sphere of radius r seen under a half
// angle h fills it at distance d = r / sin(h).
#include "scene/framing_camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace specula {

Camera framing_camera(const Scene& scene, float aspect) {
  constexpr double kYfov = 0.7;      // radians
  constexpr double kMargin = 1.05;   // the sphere fills 1/1.05 of the narrower field

  const Bounds b = world_bounds(scene);
  glm::dvec3 centre(0.0);
  double radius = 1.0;
  if (!b.empty()) {
    const glm::dvec3 lo(b.min), hi(b.max);
    const glm::dvec3 c = 0.5 * (lo + hi);
    const double r = 0.5 * glm::length(hi - lo);
    if (std::isfinite(r) && std::isfinite(c.x + c.y + c.z)) {
      centre = c;
      const double from_origin = glm::length(c);
      radius = r > 0.0 ? r : (from_origin > 0.0 ? 1e-3 * from_origin : 1.0);
    }
  }
  const double a = aspect > 0.0f && std::isfinite(aspect) ? double(aspect) : 1.0;
  const double half_y = 0.5 * kYfov;
  const double half_x = std::atan(a * std::tan(half_y));
  const double distance = kMargin * radius / std::sin(std::min(half_x, half_y));

  const glm::dvec3 dir = glm::normalize(glm::dvec3(kFramingDirection));
  const glm::dvec3 eye = centre + distance * dir;
  Camera cam;
  cam.name = "framing camera";
  cam.type = Camera::Type::perspective;
  cam.yfov = float(kYfov);
  cam.aspect = 0.0f;
  cam.world = glm::mat4(glm::inverse(glm::lookAt(eye, centre, glm::dvec3(0.0, 1.0, 0.0))));
  // The sphere lies in [distance - radius, distance + radius] along the view axis.
  cam.znear = float(std::max(0.5 * (distance - radius), 1e-6 * distance));
  cam.zfar = float(distance + 2.0 * radius);
  return cam;
}

}  // namespace specula
