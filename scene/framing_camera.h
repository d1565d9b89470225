// A camera for a scene that brings none: it frames the world bounding sphere.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace specula {

// The fixed direction the framing camera looks from, towards the scene's centre: in front
// (+Z, where a glTF asset faces), a little right and above, so that flat models in any axis
// plane are seen at an angle, never edge-on.
inline constexpr glm::vec3 kFramingDirection{0.4f, 0.5f, 1.0f};  // normalised where used

// Perspective camera (yfov 0.7 rad) on the line centre + t * normalize(kFramingDirection),
// looking at the centre of the bounding sphere of world_bounds(scene) (centre of the box, radius
// half its diagonal), +Y up, at the distance where the sphere fits the narrower of the vertical
// and horizontal fields of view with a 5% margin. znear and zfar bracket the sphere, so depth
// precision follows the scene's size (Avocado is 6 cm, OrientationTest 10 m). An empty scene,
// or one whose bounds are not finite, gets a unit sphere at the origin; a scene that is a single
// point gets a radius of 1e-3 of its distance from the origin (or 1).
// `aspect` is width / height (> 0); the camera's own aspect is left 0 (use the image's).
Camera framing_camera(const Scene& scene, float aspect);

}  // namespace specula
