// The vertex pass (see renderer/vertex_pass.h).
#include "renderer/vertex_pass.h"

#include <glm/gtc/matrix_inverse.hpp>

namespace specula {

void transform_instance(const Mesh& mesh, const glm::mat4& world, const glm::mat4& clip_matrix,
                        const VaryingLayout& layout, InstanceVertices& out) {
  const int num_varyings = layout.count;
  const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(world));
  const size_t count = mesh.positions.size();
  out.clip.resize(count);
  out.varyings.resize(count * num_varyings);
  for (size_t v = 0; v < count; ++v) {
    const glm::vec4 p(mesh.positions[v], 1.0f);
    out.clip[v] = clip_matrix * p;
    float* o = &out.varyings[v * num_varyings];
    const glm::vec3 w = glm::vec3(world * p);
    const glm::vec3 n = normal_matrix * mesh.normals[v];
    if (layout.position >= 0)
      o[layout.position + 0] = w.x, o[layout.position + 1] = w.y, o[layout.position + 2] = w.z;
    o[layout.normal + 0] = n.x, o[layout.normal + 1] = n.y, o[layout.normal + 2] = n.z;
    if (layout.color >= 0) {
      const glm::vec4 c = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v];
      o[layout.color + 0] = c.r, o[layout.color + 1] = c.g, o[layout.color + 2] = c.b,
      o[layout.color + 3] = c.a;
    }
  }
}

}  // namespace specula
