// glTF textures (contract in gltf_textures.h).
#include "scene/gltf_textures.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "scene/gltf_images.h"

namespace specula::gltf {
namespace {

// sRGB EOTF (IEC 61966-2-1), exact in double.
double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Sampler::Wrap wrap_mode(const GltfSource& source, const std::string& where, int mode) {
  switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT: return Sampler::Wrap::repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Sampler::Wrap::clamp_to_edge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Sampler::Wrap::mirrored_repeat;
    default: source.fail(where + ": unknown sampler wrap mode " + std::to_string(mode));
  }
}

// glTF sampler -> Sampler. Undefined filters: LINEAR magnification, trilinear minification.
Sampler convert_sampler(const GltfSource& source, const std::string& where, const tinygltf::Sampler& s) {
  Sampler out;
  out.wrap_s = wrap_mode(source, where, s.wrapS);
  out.wrap_t = wrap_mode(source, where, s.wrapT);
  out.mag_filter = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Sampler::Filter::nearest
                                                                  : Sampler::Filter::linear;
  using F = Sampler::Filter;
  switch (s.minFilter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST: out.min_filter = F::nearest, out.mipmaps = false; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: out.min_filter = F::linear, out.mipmaps = false; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: out.min_filter = F::nearest, out.mip_filter = F::nearest; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: out.min_filter = F::linear, out.mip_filter = F::nearest; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: out.min_filter = F::nearest, out.mip_filter = F::linear; break;
    default: out.min_filter = F::linear, out.mip_filter = F::linear; break;  // incl. undefined
  }
  return out;
}

double number(const tinygltf::Value& v) { return v.IsNumber() ? v.GetNumberAsDouble() : NAN; }

}  // namespace

TextureSlot GltfTextures::slot(const std::string& where, int index, int texcoord,
                               const tinygltf::ExtensionMap& extensions, double scale,
                               TextureUse use, float alpha_cutoff) {
  TextureSlot slot;
  if (index < 0) return slot;
  if (index >= int(source_.model.textures.size()))
    source_.fail(where + ": texture " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(source_.model.textures.size()) + ")");
  slot.texcoord = texcoord;
  if (!std::isfinite(scale)) source_.fail(where + ": the texture's scale or strength is not finite");
  slot.scale = float(scale);
  if (const auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
    const tinygltf::Value& t = it->second;
    auto vec2 = [&](const char* key, glm::vec2 fallback) {
      if (!t.Has(key)) return fallback;
      const tinygltf::Value& a = t.Get(key);
      const glm::vec2 v(float(number(a.Get(0))), float(number(a.Get(1))));
      if (!a.IsArray() || a.ArrayLen() != 2 || !std::isfinite(v.x) || !std::isfinite(v.y))
        source_.fail(where + ": KHR_texture_transform " + key + " must be 2 finite numbers");
      return v;
    };
    slot.offset = vec2("offset", glm::vec2(0.0f));
    slot.uv_scale = vec2("scale", glm::vec2(1.0f));
    if (t.Has("rotation")) {
      slot.rotation = float(number(t.Get("rotation")));
      if (!std::isfinite(slot.rotation))
        source_.fail(where + ": KHR_texture_transform rotation must be a finite number");
    }
    if (t.Has("texCoord")) slot.texcoord = int(number(t.Get("texCoord")));
  }
  if (slot.texcoord != 0 && slot.texcoord != 1)
    source_.fail(where + ": texCoord " + std::to_string(slot.texcoord) +
                 " is not supported (TEXCOORD_0 and TEXCOORD_1 are)");
  slot.texture = convert(where, index, use, alpha_cutoff);
  return slot;
}

int GltfTextures::convert(const std::string& where, int index, TextureUse use, float alpha_cutoff) {
  const auto key = std::make_tuple(index, use, alpha_cutoff);
  if (const auto it = converted_.find(key); it != converted_.end()) return it->second;
  const tinygltf::Model& model = source_.model;
  const tinygltf::Texture& gt = model.textures[size_t(index)];
  const std::string what = where + ": texture " + std::to_string(index);
  if (gt.source < 0 || gt.source >= int(model.images.size()))
    source_.fail(what + " has no image (source " + std::to_string(gt.source) + ")");
  const tinygltf::Image& image = model.images[size_t(gt.source)];
  const std::string image_name = describe_image(image, gt.source);
  if (image.image.empty() || image.width <= 0 || image.height <= 0)
    source_.fail(what + ": " + image_name + " is missing or could not be read");
  const size_t count = size_t(image.width) * size_t(image.height);
  const int channels = image.component;
  if (channels < 1 || channels > 4 || image.image.size() != count * channels * sizeof(uint16_t))
    source_.fail(what + ": " + image_name + " was not decoded");
  bytes_ += texture_storage_bytes(image.width, image.height);
  if (bytes_ > kTextureMemoryBudget)
    source_.fail(what + ": the scene's textures need more than the texture memory budget of " +
                 std::to_string(kTextureMemoryBudget >> 20) + " MiB");

  Texture t;
  t.name = gt.name.empty() ? image.name : gt.name;
  t.width = image.width;
  t.height = image.height;
  t.channels = 4;
  if (gt.sampler >= int(model.samplers.size()))
    source_.fail(what + ": sampler " + std::to_string(gt.sampler) + " does not exist");
  if (gt.sampler >= 0) t.sampler = convert_sampler(source_, what, model.samplers[size_t(gt.sampler)]);

  // Value of a stored sample as unorm16: linear scale or the sRGB table.
  const double max_in = image.bits == 16 ? 65535.0 : 255.0;
  std::vector<uint16_t> color_table(size_t(max_in) + 1), linear_table(size_t(max_in) + 1);
  for (size_t v = 0; v < color_table.size(); ++v) {
    const double c = v / max_in;
    linear_table[v] = uint16_t(std::lround(c * 65535.0));
    color_table[v] = use == TextureUse::srgb_color ? uint16_t(std::lround(srgb_to_linear(c) * 65535.0))
                                                    : linear_table[v];
  }
  // The decoded samples are native uint16 in image.image (read with memcpy: it is byte storage).
  const unsigned char* samples = image.image.data();
  auto in = [&](size_t i) {
    uint16_t v;
    std::memcpy(&v, samples + i * sizeof(uint16_t), sizeof v);
    return std::min<size_t>(v, size_t(max_in));
  };
  t.texels.resize(count * 4);
  uint16_t* d = t.texels.data();
  for (size_t i = 0; i < count; ++i, d += 4) {
    const size_t s = i * size_t(channels);
    if (channels <= 2) {
      d[0] = d[1] = d[2] = color_table[in(s)];
    } else {
      for (size_t c = 0; c < 3; ++c) d[c] = color_table[in(s + c)];
    }
    d[3] = channels == 2 ? linear_table[in(s + 1)] : channels == 4 ? linear_table[in(s + 3)] : uint16_t(65535);
  }
  const MipContent content = use == TextureUse::normal_map ? MipContent::normal_map
                             : alpha_cutoff >= 0.0f        ? MipContent::alpha_coverage
                                                           : MipContent::color;
  if (t.sampler.mipmaps) build_texture_mipmaps(t, content, std::max(alpha_cutoff, 0.0f));
  else if (content == MipContent::normal_map)
    for (size_t i = 3; i < t.texels.size(); i += 4) t.texels[i] = 65535;
  const int scene_index = int(textures_.size());
  textures_.push_back(std::move(t));
  converted_[key] = scene_index;
  return scene_index;
}

}  // namespace specula::gltf
