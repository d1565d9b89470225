// Material mapping for the glTF importer: glTF materials (glTF 2.0 §3.9 "Materials":
// pbrMetallicRoughness, emissive, alpha coverage, double-sided, the default material of §3.9.6)
// become Blinn materials of the scene by the rule documented in gltf_import.h and docs/design.md
// "Lights and materials". Each glTF material is converted once, on first use, in the order the
// primitives use it.
//
// Textures are the extension point: a material's texture references are seen (and counted for a
// warning) in GltfMaterials::convert, where sampling them would be added.
//
// Errors: a material index out of range, a baseColorFactor that is not 4 finite numbers, a
// non-finite metallic or roughness factor, an emissiveFactor that is not 3 numbers, a negative
// alphaCutoff and an unknown alphaMode fail through GltfSource::fail naming the material.
#pragma once

#include "scene/gltf_import_context.h"
#include "shading/material.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace specula::gltf {

class GltfMaterials {
 public:
  // Converted materials are appended to `materials` (the scene's).
  GltfMaterials(const GltfSource& source, std::vector<Material>& materials)
      : source_(source), materials_(materials) {}

  // Index in the scene's materials of glTF material `gltf_material` (-1: the glTF default
  // material), converting it on first use.
  uint32_t scene_index(int gltf_material);

  // One warning for the materials drawn opaque although BLEND, one for those whose textures are
  // not applied; none when there are none.
  void add_warnings(std::vector<std::string>& warnings) const;

 private:
  Material convert(const tinygltf::Material& g);

  const GltfSource& source_;
  std::vector<Material>& materials_;
  std::map<int, uint32_t> converted_;  // glTF material (-1: default) -> scene material
  int blend_materials_ = 0;
  int textured_materials_ = 0;
};

}  // namespace specula::gltf
