// Material mapping (contract in gltf_materials.h, the formulas in gltf_import.h).
#include "scene/gltf_materials.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace specula::gltf {

uint32_t GltfMaterials::scene_index(int gltf_material) {
  const tinygltf::Model& model = source_.model;
  if (gltf_material < -1 || gltf_material >= int(model.materials.size()))
    source_.fail("material index " + std::to_string(gltf_material) +
                 " is out of range (the file has " + std::to_string(model.materials.size()) +
                 " materials)");
  if (const auto it = converted_.find(gltf_material); it != converted_.end()) return it->second;
  Material m;
  if (gltf_material >= 0) {
    m = convert(model.materials[size_t(gltf_material)]);
  } else {
    m = convert(tinygltf::Material());  // tinygltf's defaults are the spec's
    m.name = "glTF default material";
  }
  const uint32_t index = uint32_t(materials_.size());
  materials_.push_back(m);
  converted_[gltf_material] = index;
  return index;
}

Material GltfMaterials::convert(const tinygltf::Material& g) {
  const std::string where = "material \"" + g.name + "\"";
  const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() != 4) source_.fail(where + ": baseColorFactor must have 4 numbers");
  for (double v : pbr.baseColorFactor)
    if (!std::isfinite(v)) source_.fail(where + ": baseColorFactor is not finite");
  if (!std::isfinite(pbr.metallicFactor) || !std::isfinite(pbr.roughnessFactor))
    source_.fail(where + ": metallicFactor and roughnessFactor must be finite");
  const glm::dvec3 base = glm::clamp(
      glm::dvec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]), 0.0, 1.0);
  const double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
  const double roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);

  Material m;
  m.name = g.name;
  m.model = ShadingModel::blinn;
  m.kd = glm::vec3(base * (1.0 - metallic));
  m.ks = glm::vec3(glm::mix(glm::dvec3(0.04), base, metallic));
  m.ks_tinted = glm::vec3(base * metallic);  // COLOR_0 tints the base colour, metals' ks too
  m.ka = glm::min(m.kd + m.ks, glm::vec3(1.0f));
  // n_blinn = 2 / alpha^2 - 2 with alpha = roughness^2 (Walter et al. 2007, the Blinn-Phong
  // equivalent of a microfacet lobe); alpha^2 = roughness^4, clamped so roughness 0 gives 10000.
  const double alpha2 = roughness * roughness * roughness * roughness;
  m.shininess = alpha2 > 2.0 / 10002.0 ? float(std::clamp(2.0 / alpha2 - 2.0, 0.0, 10000.0)) : 10000.0f;
  if (!g.emissiveFactor.empty()) {
    if (g.emissiveFactor.size() != 3) source_.fail(where + ": emissiveFactor must have 3 numbers");
    m.emissive = glm::clamp(glm::vec3(float(g.emissiveFactor[0]), float(g.emissiveFactor[1]),
                                      float(g.emissiveFactor[2])),
                            0.0f, 1.0f);
  }
  // emissive = factor * texture. Without the texture the factor alone would light the whole
  // surface (emissive maps are mostly black), so it is dropped while textures are not applied.
  if (g.emissiveTexture.index >= 0) m.emissive = glm::vec3(0.0f);
  m.double_sided = g.doubleSided;
  m.alpha = float(std::clamp(pbr.baseColorFactor[3], 0.0, 1.0));
  if (g.alphaMode == "MASK") {
    m.alpha_mode = AlphaMode::mask;
    if (!std::isfinite(g.alphaCutoff) || g.alphaCutoff < 0.0)
      source_.fail(where + ": alphaCutoff must be >= 0");
    m.alpha_cutoff = float(g.alphaCutoff);
  } else if (g.alphaMode == "BLEND") {
    m.alpha_mode = AlphaMode::blend;
    ++blend_materials_;
  } else if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty()) {
    source_.fail(where + " has the unknown alphaMode \"" + g.alphaMode + "\"");
  }
  if (pbr.baseColorTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0 ||
      g.emissiveTexture.index >= 0 || g.normalTexture.index >= 0)
    ++textured_materials_;
  return m;
}

void GltfMaterials::add_warnings(std::vector<std::string>& warnings) const {
  if (blend_materials_ > 0)
    warnings.push_back(std::to_string(blend_materials_) +
                       " material(s) with alphaMode BLEND drawn opaque");
  if (textured_materials_ > 0)
    warnings.push_back(std::to_string(textured_materials_) +
                       " material(s) have textures, which are not applied yet: their factors are used");
}

}  // namespace specula::gltf
