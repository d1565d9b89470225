// The vertex pass: an instance's mesh to clip-space positions and the varyings of
// renderer/scene_shader.h (world position, world normal by the inverse-transpose, colour, uv sets,
// world tangent), and the world-space bounds of the vertices it transformed. Split into ranges of
// vertices so that several threads can share an instance.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

#include "raster/default_init_allocator.h"
#include "renderer/scene_shader.h"
#include "scene/scene.h"

namespace specula {

// Clip-space positions and varyings of one instance; reused frame after frame (resize keeps the
// capacity, so a second frame of the same topology allocates nothing). Not zeroed when they grow:
// the vertex pass writes every element, so each page is first touched by the worker that fills it.
struct InstanceVertices {
  raster::UninitializedVector<glm::vec4> clip;
  raster::UninitializedVector<float> varyings;  // layout.count per vertex
};

// What the vertex pass needs of an instance besides its mesh.
struct InstanceTransform {
  glm::mat4 world{1.0f};
  glm::mat4 clip_matrix{1.0f};    // clip from object (clip_from_object)
  glm::mat3 normal_matrix{1.0f};  // inverse-transpose of world's upper 3x3
};
InstanceTransform instance_transform(const glm::mat4& world, const glm::mat4& clip_matrix);

// Sizes `out` for every vertex of `mesh` (allocates only beyond its capacity).
void size_instance_vertices(const Mesh& mesh, const VaryingLayout& layout, InstanceVertices& out);

// Vertices [begin, end) of `mesh` into `out` (sized by size_instance_vertices), writing nothing
// of other vertices, so threads may share `out` over disjoint ranges: clip = clip_matrix * p,
// varyings per `layout`, bit for bit as glm computes them one vertex at a time. Widens `bounds` by
// their world positions (world * p in float, as world_bounds(scene) computes them), to the same
// bits as glm::min / glm::max applied in vertex order.
void transform_vertices(const Mesh& mesh, const InstanceTransform& transform,
                        const VaryingLayout& layout, std::size_t begin, std::size_t end,
                        InstanceVertices& out, Bounds& bounds);

}  // namespace specula
