// The vertex pass: an instance's mesh to clip-space positions and the varyings of
// renderer/scene_shader.h (world position, world normal by the inverse-transpose, colour, uv sets,
// world tangent).
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "renderer/scene_shader.h"
#include "scene/scene.h"

namespace specula {

// Clip-space positions and varyings of one instance; reused frame after frame (resize keeps the
// capacity, so a second frame of the same topology allocates nothing).
struct InstanceVertices {
  std::vector<glm::vec4> clip;
  std::vector<float> varyings;  // layout.count per vertex
};

// Fills `out` for every vertex of `mesh`: clip = clip_matrix * p, varyings per `layout`.
void transform_instance(const Mesh& mesh, const glm::mat4& world, const glm::mat4& clip_matrix,
                        const VaryingLayout& layout, InstanceVertices& out);

}  // namespace specula
