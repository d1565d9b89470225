// Material mapping for the glTF importer: glTF materials (glTF 2.0 §3.9 "Materials":
// pbrMetallicRoughness, emissive, alpha coverage, double-sided, the default material of §3.9.6)
// become Blinn materials of the scene by the rule documented in gltf_import.h and docs/design.md
// "Lights and materials". Each glTF material is converted once, on first use, in the order the
// primitives use it.
//
// Textures (base colour, metallic-roughness, normal, occlusion, emissive) become TextureSlots
// through gltf_textures.h; KHR_materials_emissive_strength scales the emissive factor; other
// KHR_materials_* extensions are ignored with one warning each.
//
// Errors: a material index out of range, a baseColorFactor that is not 4 finite numbers, a
// non-finite metallic or roughness factor, an emissiveFactor that is not 3 numbers, a negative
// alphaCutoff and an unknown alphaMode fail through GltfSource::fail naming the material.
#pragma once

#include "scene/gltf_import_context.h"
#include "scene/gltf_textures.h"
#include "shading/material.h"

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace specula::gltf {

// n_blinn = 2 / alpha^2 - 2 with alpha = roughness^2 (Walter et al. 2007, the Blinn-Phong
// equivalent of a microfacet lobe), clamped to [0, 10000] (roughness 0 gives 10000).
float blinn_exponent(double roughness);

class GltfMaterials {
 public:
  // Converted materials are appended to `materials` (the scene's).
  GltfMaterials(const GltfSource& source, std::vector<Material>& materials, GltfTextures& textures)
      : source_(source), materials_(materials), textures_(textures) {}

  // Index in the scene's materials of glTF material `gltf_material` (-1: the glTF default
  // material), converting it on first use.
  uint32_t scene_index(int gltf_material);

  // One warning for the materials drawn opaque although BLEND, one per ignored material
  // extension; none when there are none.
  void add_warnings(std::vector<std::string>& warnings) const;

 private:
  Material convert(const tinygltf::Material& g);

  const GltfSource& source_;
  std::vector<Material>& materials_;
  std::map<int, uint32_t> converted_;  // glTF material (-1: default) -> scene material
  GltfTextures& textures_;
  int blend_materials_ = 0;
  std::set<std::string> ignored_extensions_;
};

}  // namespace specula::gltf
