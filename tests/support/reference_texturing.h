// The double-precision reference of textured glTF materials (shading/texture_sampling.h and
// shading/textured_material.h), written independently of the lane code: the level of detail
// lambda = log2(rho) with exact log2 from uv derivatives taken by central differences of the
// exact perspective-correct barycentrics, the same filter and wrap rules, bilinear blends in
// double of the same unorm16 texels, the same metallic-roughness mapping, normal mapping and
// Toksvig factor. Its result is a Material (kd, ks, ka, emissive for that pixel), an exponent and
// the perturbed normal, for reference_shade.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace specula::test {

// uv of one set at a sample, with its derivatives per output pixel.
struct ReferenceUv {
  glm::dvec2 uv{0.0}, ddx{0.0}, ddy{0.0};
  bool present = false;
};

// RGBA in [0, 1] of `texture` at uv (untransformed derivatives ddx, ddy per pixel).
glm::dvec4 reference_sample(const Texture& texture, glm::dvec2 uv, glm::dvec2 ddx, glm::dvec2 ddy);

// The slot's texel (KHR_texture_transform applied) for uv sets uv[0], uv[1].
glm::dvec4 reference_sample_slot(const Scene& scene, const TextureSlot& slot, const ReferenceUv uv[2]);

struct ReferenceTexturedPoint {
  Material material;    // kd, ks, ka (occlusion applied), emissive of this pixel; ks_tinted 0
  double n = 0.0;       // the exponent (Toksvig applied)
  glm::dvec3 normal{0.0};  // world normal after the normal map
  double alpha = 1.0;   // base colour alpha (MASK)
};

// `normal` (world, any length), `tangent` (world xyz, w sign; has_tangent) and `color` (vertex
// colour RGBA) at the point; `overrides` as the renderer's.
ReferenceTexturedPoint reference_textured_point(const Scene& scene, const Material& m,
                                                const ReferenceUv uv[2], glm::dvec3 normal,
                                                glm::dvec4 tangent, bool has_tangent,
                                                glm::dvec4 color, bool has_shininess,
                                                double shininess);

}  // namespace specula::test
