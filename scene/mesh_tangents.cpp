// Tangent generation (contract and method in mesh_tangents.h).
#include "scene/mesh_tangents.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

namespace specula {
namespace {

// v minus its component along unit n, normalised; zero when that leaves (almost) nothing.
glm::vec3 tangent_plane_direction(glm::vec3 v, glm::vec3 n) {
  const glm::vec3 t = v - n * glm::dot(n, v);
  const float len = glm::length(t);
  return len > 1e-20f && std::isfinite(len) ? t / len : glm::vec3(0.0f);
}

// The angle (radians) at corner p between the edges to a and b; 0 for a zero-length edge.
float corner_angle(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 u = a - p, v = b - p;
  const float lu = glm::length(u), lv = glm::length(v);
  if (!(lu > 0.0f && lv > 0.0f)) return 0.0f;
  return std::acos(glm::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

// A unit vector orthogonal to unit n (n zero: the x axis).
glm::vec3 any_orthogonal(glm::vec3 n) {
  const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 t = tangent_plane_direction(axis, n);
  return t == glm::vec3(0.0f) ? glm::vec3(1, 0, 0) : t;
}

glm::vec3 unit_or_zero(glm::vec3 v) {
  const float len = glm::length(v);
  return len > 0.0f && std::isfinite(len) ? v / len : glm::vec3(0.0f);
}

}  // namespace

void generate_tangents(Mesh& mesh) {
  const size_t count = mesh.positions.size();
  if (mesh.uvs.size() != count || mesh.normals.size() != count)
    throw std::invalid_argument("generate_tangents: the mesh needs one normal and one uv per position");
  std::vector<glm::vec3> normal(count), sum_t(count, glm::vec3(0.0f)), sum_b(count, glm::vec3(0.0f));
  for (size_t v = 0; v < count; ++v) normal[v] = unit_or_zero(mesh.normals[v]);

  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t corner[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    const glm::vec3 p0 = mesh.positions[corner[0]], p1 = mesh.positions[corner[1]],
                    p2 = mesh.positions[corner[2]];
    const glm::vec2 uv0 = mesh.uvs[corner[0]];
    const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
    const glm::vec2 d1 = mesh.uvs[corner[1]] - uv0, d2 = mesh.uvs[corner[2]] - uv0;
    // Twice the uv triangle's signed area; T and B solve e1 = d1.x T + d1.y B, e2 = d2.x T + d2.y B.
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 0.0f) || glm::length(glm::cross(e1, e2)) == 0.0f) continue;
    const glm::vec3 t = (e1 * d2.y - e2 * d1.y) / det, b = (e2 * d1.x - e1 * d2.x) / det;
    const glm::vec3 p[3] = {p0, p1, p2};
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = corner[k];
      const float angle = corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
      sum_t[v] += angle * tangent_plane_direction(t, normal[v]);
      sum_b[v] += angle * tangent_plane_direction(b, normal[v]);
    }
  }

  mesh.tangents.resize(count);
  for (size_t v = 0; v < count; ++v) {
    glm::vec3 t = tangent_plane_direction(sum_t[v], normal[v]);
    if (t == glm::vec3(0.0f)) t = any_orthogonal(normal[v]);
    const float w = glm::dot(glm::cross(normal[v], t), sum_b[v]) > 0.0f ? -1.0f : 1.0f;
    mesh.tangents[v] = glm::vec4(t, w);
  }
}

}  // namespace specula
