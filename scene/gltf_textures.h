// Textures for the glTF importer (glTF 2.0 §3.8 "Texture Data", §3.9.2 textureInfo, and
// KHR_texture_transform): a material's textureInfo becomes a TextureSlot naming a scene Texture,
// converted once per (glTF texture, use) from the image gltf_images.cpp decoded.
//
// Storage: 4 channels of linear unorm16 per texel (grey g -> (g, g, g, 1), grey+alpha, RGB with
// alpha 1, RGBA). Colour textures (base colour, emissive) are sRGB-decoded at load, so sampling
// does no sRGB work; data textures (normal, metallic-roughness, occlusion) keep their values.
// Alpha is always linear. Mip levels are built at load (scene/texture_mipmaps.h).
//
// Errors (through GltfSource::fail, naming the material and the texture or image): a texture or
// sampler index out of range, a texture without an image, an image that is missing (an external
// file not found) or empty, a texCoord other than 0 or 1, a malformed KHR_texture_transform, and
// the scene's textures past kTextureMemoryBudget.
#pragma once

#include "scene/gltf_import_context.h"
#include "scene/texture_mipmaps.h"

#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace specula::gltf {

enum class TextureUse : uint8_t { srgb_color, data, normal_map };

class GltfTextures {
 public:
  GltfTextures(const GltfSource& source, std::vector<Texture>& textures)
      : source_(source), textures_(textures) {}

  // The slot for a textureInfo (index, texCoord, extensions); `scale` is the normal scale or
  // occlusion strength. `alpha_cutoff` >= 0: base colour of a MASK material (coverage-kept mips).
  TextureSlot slot(const std::string& where, int index, int texcoord,
                   const tinygltf::ExtensionMap& extensions, double scale, TextureUse use,
                   float alpha_cutoff = -1.0f);

  const Texture& texture(int scene_index) const { return textures_[size_t(scene_index)]; }

 private:
  int convert(const std::string& where, int index, TextureUse use, float alpha_cutoff);

  const GltfSource& source_;
  std::vector<Texture>& textures_;
  std::map<std::tuple<int, TextureUse, float>, int> converted_;
  uint64_t bytes_ = 0;
};

}  // namespace specula::gltf
