#include "scene/scene.h"

namespace specula {

Bounds world_bounds(const Scene& scene) {
  Bounds b;
  for (const Instance& inst : scene.instances) {
    for (const glm::vec3& p : scene.meshes[inst.mesh].positions) {
      const glm::vec3 w = glm::vec3(inst.world * glm::vec4(p, 1.0f));
      b.min = glm::min(b.min, w);
      b.max = glm::max(b.max, w);
    }
  }
  return b;
}

uint64_t triangle_count(const Scene& scene) {
  uint64_t n = 0;
  for (const Instance& inst : scene.instances) n += scene.meshes[inst.mesh].indices.size() / 3;
  return n;
}

}  // namespace specula
