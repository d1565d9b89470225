// Primitives (contract in gltf_primitives.h).
#include "scene/gltf_primitives.h"

#include "scene/gltf_accessors.h"
#include "scene/mesh_tangents.h"

#include <glm/glm.hpp>

namespace specula::gltf {

int GltfPrimitives::scene_mesh(int mesh_index, int primitive_index) {
  const std::pair<int, int> key{mesh_index, primitive_index};
  if (const auto it = converted_.find(key); it != converted_.end()) return it->second;
  const int mesh = convert(mesh_index, primitive_index);
  converted_[key] = mesh;
  return mesh;
}

int GltfPrimitives::convert(int mesh_index, int primitive_index) {
  const tinygltf::Primitive& prim =
      source_.model.meshes[size_t(mesh_index)].primitives[size_t(primitive_index)];
  const std::string where = "mesh " + std::to_string(mesh_index) + " primitive " +
                            std::to_string(primitive_index);
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode <= TINYGLTF_MODE_LINE_STRIP) {
    ++skipped_primitives_;
    return -1;
  }
  if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
    source_.fail(where + " has the unknown mode " + std::to_string(mode));
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) {
    warnings_.push_back(where + " has no POSITION: skipped");
    return -1;
  }

  std::vector<float> positions, normals, colors, uvs, uvs1, tangents;
  read_floats(source_, position->second, kPositionRule, positions);
  const size_t vertex_count = positions.size() / 3;
  auto read_matching = [&](const char* name, const AccessorRule& rule, std::vector<float>& out) {
    const auto it = prim.attributes.find(name);
    if (it == prim.attributes.end()) return 0;
    const int components = read_floats(source_, it->second, rule, out);
    if (out.size() / size_t(components) != vertex_count)
      source_.fail(where + ": " + name + " has " + std::to_string(out.size() / size_t(components)) +
                   " elements but POSITION has " + std::to_string(vertex_count));
    return components;
  };
  read_matching("NORMAL", kNormalRule, normals);
  const int color_components = read_matching("COLOR_0", kColorRule, colors);
  read_matching("TEXCOORD_0", kTexcoordRule, uvs);
  read_matching("TEXCOORD_1", kTexcoord1Rule, uvs1);
  read_matching("TANGENT", kTangentRule, tangents);

  // Vertex indices in drawing order, then as a triangle list.
  std::vector<uint32_t> order;
  if (prim.indices >= 0) {
    read_indices(source_, prim.indices, order);
    for (size_t i = 0; i < order.size(); ++i)
      if (order[i] >= vertex_count)
        source_.fail(where + ": index " + std::to_string(order[i]) + " (at position " +
                     std::to_string(i) + ") is beyond the " + std::to_string(vertex_count) +
                     " vertices");
  } else {
    order.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i) order[i] = uint32_t(i);
  }
  std::vector<uint32_t> triangles;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    triangles = std::move(order);
    triangles.resize(triangles.size() / 3 * 3);
  } else if (order.size() >= 3) {
    const size_t n = order.size() - 2;
    triangles.reserve(n * 3);
    for (size_t i = 0; i < n; ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        const size_t odd = i % 2;
        triangles.insert(triangles.end(), {order[i], order[i + 1 + odd], order[i + 2 - odd]});
      } else {
        triangles.insert(triangles.end(), {order[i + 1], order[i + 2], order[0]});
      }
    }
  }

  Mesh mesh;
  mesh.material = materials_.scene_index(prim.material);
  auto vec3_at = [](const std::vector<float>& v, size_t i) {
    return glm::vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  };
  auto color_at = [&](size_t i) {
    const float* c = colors.data() + size_t(color_components) * i;
    return glm::vec4(c[0], c[1], c[2], color_components == 4 ? c[3] : 1.0f);
  };
  auto tangent_at = [&](size_t i) {
    const float* t = tangents.data() + 4 * i;
    return glm::vec4(t[0], t[1], t[2], t[3] < 0.0f ? -1.0f : 1.0f);
  };
  if (!normals.empty()) {
    mesh.positions.resize(vertex_count);
    mesh.normals.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i) {
      mesh.positions[i] = vec3_at(positions, i);
      mesh.normals[i] = vec3_at(normals, i);
    }
    if (!colors.empty()) {
      mesh.colors.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) mesh.colors[i] = color_at(i);
    }
    if (!uvs.empty()) {
      mesh.uvs.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) mesh.uvs[i] = glm::vec2(uvs[2 * i], uvs[2 * i + 1]);
    }
    if (!uvs1.empty()) {
      mesh.uvs1.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) mesh.uvs1[i] = glm::vec2(uvs1[2 * i], uvs1[2 * i + 1]);
    }
    if (!tangents.empty()) {
      mesh.tangents.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) mesh.tangents[i] = tangent_at(i);
    }
    mesh.indices = std::move(triangles);
  } else {
    // Flat normals (glTF 2.0 §3.7.2.1): de-index so each triangle has its own three vertices.
    const size_t n = triangles.size();
    mesh.positions.resize(n);
    mesh.normals.resize(n);
    mesh.indices.resize(n);
    if (!colors.empty()) mesh.colors.resize(n);
    if (!uvs.empty()) mesh.uvs.resize(n);
    if (!uvs1.empty()) mesh.uvs1.resize(n);
    for (size_t t = 0; t < n; t += 3) {
      const glm::vec3 a = vec3_at(positions, triangles[t]);
      const glm::vec3 b = vec3_at(positions, triangles[t + 1]);
      const glm::vec3 c = vec3_at(positions, triangles[t + 2]);
      const glm::vec3 cross = glm::cross(b - a, c - a);
      const float len = glm::length(cross);
      const glm::vec3 normal = len > 0.0f ? cross / len : glm::vec3(0.0f);  // degenerate: zero
      for (size_t k = 0; k < 3; ++k) {
        const uint32_t v = triangles[t + k];
        mesh.positions[t + k] = vec3_at(positions, v);
        mesh.normals[t + k] = normal;
        mesh.indices[t + k] = uint32_t(t + k);
        if (!colors.empty()) mesh.colors[t + k] = color_at(v);
        if (!uvs.empty()) mesh.uvs[t + k] = glm::vec2(uvs[2 * v], uvs[2 * v + 1]);
        if (!uvs1.empty()) mesh.uvs1[t + k] = glm::vec2(uvs1[2 * v], uvs1[2 * v + 1]);
      }
    }
  }
  // A normal map needs tangents: computed where the file gives none (mesh_tangents.h).
  if (mesh.tangents.empty() && !mesh.uvs.empty() && prim.material >= 0 &&
      source_.model.materials[size_t(prim.material)].normalTexture.index >= 0)
    generate_tangents(mesh);
  meshes_.push_back(std::move(mesh));
  return int(meshes_.size()) - 1;
}

void GltfPrimitives::add_warnings(std::vector<std::string>& warnings) const {
  if (skipped_primitives_ > 0)
    warnings.push_back(std::to_string(skipped_primitives_) +
                       " point/line primitive(s) skipped: only triangles, strips and fans are drawn");
}

}  // namespace specula::gltf
