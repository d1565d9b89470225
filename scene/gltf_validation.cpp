// The checks of gltf_validation.h, one function per kind of object.
#include "scene/gltf_validation.h"

#include "scene/gltf_accessors.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

namespace specula::gltf {
namespace {

using Lines = std::vector<std::string>;

std::string num(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

std::string at(const char* kind, size_t index) { return std::string(kind) + " " + std::to_string(index); }

void check_version(const GltfSource& source) {
  // "X.Y": the major version is what precedes the dot.
  auto major = [](const std::string& v) { return std::atoi(v.c_str()); };
  const tinygltf::Asset& asset = source.model.asset;
  if (major(asset.version) != 2)
    source.fail("asset.version \"" + asset.version +
                "\" is not a glTF 2.x version (glTF 2.0 §3.2: a client MUST NOT load a major version it does not support)");
  if (!asset.minVersion.empty() && asset.minVersion != "2.0")
    source.fail("asset.minVersion \"" + asset.minVersion +
                "\" is above 2.0 (glTF 2.0 §3.2: a client MUST NOT load a file whose minVersion it does not support)");
}

// The accessors a primitive reads as vertex attributes.
std::set<int> vertex_attribute_accessors(const tinygltf::Model& model) {
  std::set<int> used;
  for (const tinygltf::Mesh& m : model.meshes)
    for (const tinygltf::Primitive& p : m.primitives)
      for (const auto& [name, accessor] : p.attributes) used.insert(accessor);
  return used;
}

void check_accessors(const tinygltf::Model& model, Lines& out) {
  const std::set<int> attributes = vertex_attribute_accessors(model);
  for (size_t i = 0; i < model.accessors.size(); ++i) {
    const tinygltf::Accessor& a = model.accessors[i];
    const std::string where = at("accessor", i);
    if (a.count < 1) out.push_back(where + ": count 0 is below the minimum 1 (glTF 2.0 schema, accessor.count)");
    const int size = component_size(a.componentType);
    if (size > 0 && a.bufferView >= 0 && size_t(a.bufferView) < model.bufferViews.size()) {
      const size_t view_offset = model.bufferViews[size_t(a.bufferView)].byteOffset;
      const size_t alignment = attributes.count(int(i)) ? 4 : size_t(size);
      if (a.byteOffset % size_t(size) != 0 || (a.byteOffset + view_offset) % size_t(size) != 0)
        out.push_back(where + ": byteOffset " + std::to_string(a.byteOffset) + " (bufferView offset " +
                      std::to_string(view_offset) + ") is not a multiple of the component size " +
                      std::to_string(size) + " (glTF 2.0 §3.6.2.4)");
      else if (a.byteOffset % alignment != 0)
        out.push_back(where + ": byteOffset " + std::to_string(a.byteOffset) +
                      " of a vertex attribute is not a multiple of 4 (glTF 2.0 §3.6.2.4)");
    }
    const int components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (components > 0 && ((!a.minValues.empty() && a.minValues.size() != size_t(components)) ||
                           (!a.maxValues.empty() && a.maxValues.size() != size_t(components))))
      out.push_back(where + ": min and max need " + std::to_string(components) +
                    " numbers, one per component (glTF 2.0 schema, accessor.min/max)");
    if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
      out.push_back(where + ": normalized is set on a FLOAT or UNSIGNED_INT accessor (glTF 2.0 schema, accessor.normalized)");
  }
}

void check_buffers(const tinygltf::Model& model, Lines& out) {
  for (size_t i = 0; i < model.bufferViews.size(); ++i) {
    if (model.bufferViews[i].byteLength < 1) out.push_back(at("bufferView", i) + ": byteLength 0 is below the minimum 1 (glTF 2.0 schema, bufferView.byteLength)");
  }
  for (size_t i = 0; i < model.buffers.size(); ++i)
    if (model.buffers[i].data.empty())
      out.push_back(at("buffer", i) + ": byteLength 0 is below the minimum 1 (glTF 2.0 schema, buffer.byteLength)");
}

void check_meshes(const tinygltf::Model& model, Lines& out) {
  for (size_t i = 0; i < model.meshes.size(); ++i) {
    const tinygltf::Mesh& m = model.meshes[i];
    if (m.primitives.empty())
      out.push_back(at("mesh", i) + " has no primitive (glTF 2.0 schema, mesh.primitives: at least 1)");
    for (size_t p = 0; p < m.primitives.size(); ++p) {
      const auto position = m.primitives[p].attributes.find("POSITION");
      if (position == m.primitives[p].attributes.end()) continue;
      const int ai = position->second;
      if (ai < 0 || size_t(ai) >= model.accessors.size()) continue;  // refused by the import
      const tinygltf::Accessor& a = model.accessors[size_t(ai)];
      if (a.minValues.empty() || a.maxValues.empty())
        out.push_back(at("mesh", i) + " primitive " + std::to_string(p) + ": its POSITION accessor " +
                      std::to_string(ai) + " has no min and max (glTF 2.0 §3.7.2.1: it MUST have both)");
    }
  }
}

void check_nodes(const tinygltf::Model& model, Lines& out) {
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const tinygltf::Node& n = model.nodes[i];
    const std::string where = at("node", i);
    if (n.rotation.size() == 4) {
      double len2 = 0.0;
      for (double q : n.rotation) len2 += q * q;
      if (std::isfinite(len2) && std::abs(std::sqrt(len2) - 1.0) > 1e-3)
        out.push_back(where + ": rotation has length " + num(std::sqrt(len2)) +
                      ", not a unit quaternion (glTF 2.0 §3.5.3)");
    }
  }
  for (size_t s = 0; s < model.scenes.size(); ++s) {
    if (model.scenes[s].nodes.empty()) out.push_back(at("scene", s) + " lists no node (glTF 2.0 schema, scene.nodes: at least 1)");
  }
}

void check_unit(const std::string& where, const char* what, double v, Lines& out) {
  if (!(v >= 0.0 && v <= 1.0))
    out.push_back(where + ": " + what + " " + num(v) + " is outside [0, 1] (glTF 2.0 schema, material)");
}

void check_texture_info(const tinygltf::Model& model, const std::string& where, const char* what,
                        int index, int texcoord, Lines& out) {
  if (index == -1) return;
  if (index < 0 || size_t(index) >= model.textures.size())
    out.push_back(where + ": " + what + " index " + std::to_string(index) + " is out of range (the file has " +
                  std::to_string(model.textures.size()) + " textures) (glTF 2.0 schema, textureInfo.index)");
  if (texcoord < 0)
    out.push_back(where + ": " + what + " texCoord " + std::to_string(texcoord) +
                  " is negative (glTF 2.0 schema, textureInfo.texCoord)");
}

void check_materials(const tinygltf::Model& model, Lines& out) {
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& m = model.materials[i];
    const std::string where = at("material", i);
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    for (double v : pbr.baseColorFactor) check_unit(where, "a baseColorFactor component", v, out);
    check_unit(where, "metallicFactor", pbr.metallicFactor, out);
    check_unit(where, "roughnessFactor", pbr.roughnessFactor, out);
    for (double v : m.emissiveFactor) check_unit(where, "an emissiveFactor component", v, out);
    check_unit(where, "occlusionTexture.strength", m.occlusionTexture.strength, out);
    check_texture_info(model, where, "baseColorTexture", pbr.baseColorTexture.index,
                       pbr.baseColorTexture.texCoord, out);
    check_texture_info(model, where, "metallicRoughnessTexture", pbr.metallicRoughnessTexture.index,
                       pbr.metallicRoughnessTexture.texCoord, out);
    check_texture_info(model, where, "normalTexture", m.normalTexture.index, m.normalTexture.texCoord, out);
    check_texture_info(model, where, "occlusionTexture", m.occlusionTexture.index, m.occlusionTexture.texCoord, out);
    check_texture_info(model, where, "emissiveTexture", m.emissiveTexture.index, m.emissiveTexture.texCoord, out);
  }
  for (size_t i = 0; i < model.textures.size(); ++i) {
    const tinygltf::Texture& t = model.textures[i];
    if (t.source < -1 || t.source >= int(model.images.size()))
      out.push_back(at("texture", i) + ": source " + std::to_string(t.source) + " is out of range (the file has " +
                    std::to_string(model.images.size()) + " images) (glTF 2.0 schema, texture.source)");
    if (t.sampler < -1 || t.sampler >= int(model.samplers.size()))
      out.push_back(at("texture", i) + ": sampler " + std::to_string(t.sampler) + " is out of range (the file has " +
                    std::to_string(model.samplers.size()) + " samplers) (glTF 2.0 schema, texture.sampler)");
  }
}

void check_extensions(const tinygltf::Model& model, Lines& out) {
  for (const std::string& e : model.extensionsRequired)
    if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), e) == model.extensionsUsed.end())
      out.push_back("extensionsRequired lists " + e + ", which extensionsUsed does not (glTF 2.0 §3.12)");
}

}  // namespace

std::vector<std::string> specification_violations(const GltfSource& source) {
  check_version(source);
  Lines out;
  check_accessors(source.model, out);
  check_buffers(source.model, out);
  check_meshes(source.model, out);
  check_nodes(source.model, out);
  check_materials(source.model, out);
  check_extensions(source.model, out);
  return out;
}

}  // namespace specula::gltf
