// The vertex pass (see renderer/vertex_pass.h).
#include "renderer/vertex_pass.h"

#include <glm/gtc/matrix_inverse.hpp>

namespace specula {

InstanceTransform instance_transform(const glm::mat4& world, const glm::mat4& clip_matrix) {
  return {world, clip_matrix, glm::inverseTranspose(glm::mat3(world))};
}

void size_instance_vertices(const Mesh& mesh, const VaryingLayout& layout, InstanceVertices& out) {
  const size_t count = mesh.positions.size();
  out.clip.resize(count);
  out.varyings.resize(count * layout.count);
}

void transform_vertices(const Mesh& mesh, const InstanceTransform& transform,
                        const VaryingLayout& layout, std::size_t begin, std::size_t end,
                        InstanceVertices& out, Bounds& bounds) {
  const int num_varyings = layout.count;
  const glm::mat4& world = transform.world;
  const glm::mat4& clip_matrix = transform.clip_matrix;
  const glm::mat3& normal_matrix = transform.normal_matrix;
  // A mirroring world matrix flips the bitangent N x T: the sign compensates.
  const float mirror = glm::determinant(glm::mat3(world)) < 0.0f ? -1.0f : 1.0f;
  glm::vec3 lo = bounds.min, hi = bounds.max;
  for (size_t v = begin; v < end; ++v) {
    const glm::vec4 p(mesh.positions[v], 1.0f);
    out.clip[v] = clip_matrix * p;
    float* o = &out.varyings[v * num_varyings];
    const glm::vec3 w = glm::vec3(world * p);
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
    const glm::vec3 n = normal_matrix * mesh.normals[v];
    if (layout.position >= 0)
      o[layout.position + 0] = w.x, o[layout.position + 1] = w.y, o[layout.position + 2] = w.z;
    o[layout.normal + 0] = n.x, o[layout.normal + 1] = n.y, o[layout.normal + 2] = n.z;
    if (layout.color >= 0) {
      const glm::vec4 c = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v];
      o[layout.color + 0] = c.r, o[layout.color + 1] = c.g, o[layout.color + 2] = c.b,
      o[layout.color + 3] = c.a;
    }
    if (layout.uv0 >= 0) {
      const glm::vec2 uv = mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[v];
      o[layout.uv0 + 0] = uv.x, o[layout.uv0 + 1] = uv.y;
    }
    if (layout.uv1 >= 0) {
      const glm::vec2 uv = mesh.uvs1.empty() ? glm::vec2(0.0f) : mesh.uvs1[v];
      o[layout.uv1 + 0] = uv.x, o[layout.uv1 + 1] = uv.y;
    }
    if (layout.tangent >= 0) {
      // Tangents transform with the model matrix (they lie in the surface), w is the sign.
      const glm::vec4 t = mesh.tangents.empty() ? glm::vec4(1.0f, 0.0f, 0.0f, 1.0f) : mesh.tangents[v];
      const glm::vec3 tw = glm::mat3(world) * glm::vec3(t);
      o[layout.tangent + 0] = tw.x, o[layout.tangent + 1] = tw.y, o[layout.tangent + 2] = tw.z,
      o[layout.tangent + 3] = t.w * mirror;
    }
  }
  bounds.min = lo, bounds.max = hi;
}


}  // namespace specula
