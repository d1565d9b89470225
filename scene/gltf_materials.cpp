// Material mapping (contract in gltf_materials.h, the formulas in gltf_import.h).
#include "scene/gltf_materials.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace specula::gltf {

float blinn_exponent(double roughness) {
  const double alpha2 = roughness * roughness * roughness * roughness;
  return alpha2 > 2.0 / 10002.0 ? float(std::clamp(2.0 / alpha2 - 2.0, 0.0, 10000.0)) : 10000.0f;
}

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
  m.shininess = blinn_exponent(roughness);
  if (!g.emissiveFactor.empty()) {
    if (g.emissiveFactor.size() != 3) source_.fail(where + ": emissiveFactor must have 3 numbers");
    m.emissive = glm::clamp(glm::vec3(float(g.emissiveFactor[0]), float(g.emissiveFactor[1]),
                                      float(g.emissiveFactor[2])),
                            0.0f, 1.0f);
  }
  if (const auto it = g.extensions.find("KHR_materials_emissive_strength"); it != g.extensions.end()) {
    const tinygltf::Value& strength = it->second.Get("emissiveStrength");
    const double value = strength.IsNumber() ? strength.GetNumberAsDouble() : 1.0;
    if (!std::isfinite(value) || value < 0.0)
      source_.fail(where + ": KHR_materials_emissive_strength must be a finite number >= 0");
    m.emissive *= float(value);
  }
  for (const auto& [name, value] : g.extensions)
    if (name.starts_with("KHR_materials_") && name != "KHR_materials_emissive_strength")
      ignored_extensions_.insert(name);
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
  m.base_color = glm::vec4(glm::vec3(base), m.alpha);
  m.metallic = float(metallic);
  m.roughness = float(roughness);
  m.shininess_min = m.shininess_max = m.shininess;
  // emissive = factor x texture, base colour = factor x texture x COLOR_0, metallic = factor x B,
  // roughness = factor x G, per pixel (renderer/scene_shader.h).
  auto slot = [&](const char* what, const auto& info, double scale, TextureUse use, float cutoff = -1.0f) {
    return textures_.slot(where + " " + what, info.index, info.texCoord, info.extensions, scale, use, cutoff);
  };
  m.base_color_texture = slot("baseColorTexture", pbr.baseColorTexture, 1.0, TextureUse::srgb_color,
                              m.alpha_mode == AlphaMode::mask ? m.alpha_cutoff : -1.0f);
  m.metallic_roughness_texture = slot("metallicRoughnessTexture", pbr.metallicRoughnessTexture, 1.0, TextureUse::data);
  m.normal_texture = slot("normalTexture", g.normalTexture, g.normalTexture.scale, TextureUse::normal_map);
  m.occlusion_texture = slot("occlusionTexture", g.occlusionTexture, g.occlusionTexture.strength, TextureUse::data);
  m.emissive_texture = slot("emissiveTexture", g.emissiveTexture, 1.0, TextureUse::srgb_color);
  if (m.metallic_roughness_texture.used()) {
    // The range of n the texture holds: n falls as roughness rises, and filtering only averages.
    const Texture& t = textures_.texture(m.metallic_roughness_texture.texture);
    uint16_t lo = 65535, hi = 0;
    for (size_t i = 1; i < t.texels.size(); i += 4) lo = std::min(lo, t.texels[i]), hi = std::max(hi, t.texels[i]);
    m.shininess_min = blinn_exponent(roughness * hi / 65535.0);
    m.shininess_max = blinn_exponent(roughness * lo / 65535.0);
  }
  return m;
}

void GltfMaterials::add_warnings(std::vector<std::string>& warnings) const {
  if (blend_materials_ > 0)
    warnings.push_back(std::to_string(blend_materials_) +
                       " material(s) with alphaMode BLEND drawn opaque");
  for (const std::string& name : ignored_extensions_)
    warnings.push_back("the material extension " + name + " is ignored");
}

}  // namespace specula::gltf
