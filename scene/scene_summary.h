// A human-readable summary of a loaded scene, for `specula render --info`.
#pragma once

#include "scene/scene.h"

#include <string>

namespace specula {

// Several lines, each "key: value" or an indented item: triangles, instances, meshes, cameras
// (type and parameters), lights (type, intensity with its unit, colour, position/direction) and
// the exposure, ambient, materials (name, kd, ks, n with its model, flags), world bounds.
// Numbers are printed with 4 significant digits.
std::string describe_scene(const Scene& scene);

}  // namespace specula
