// Image decoding inside glTF loading: the callback tinygltf calls for every image (glTF 2.0 §3.8.3
// "Images": data URI, buffer view or external file; tinygltf reads the bytes), decoding PNG and
// JPEG through scene/image_decode.h into tinygltf::Image (bits 8 or 16, `component` channels,
// `image` holding uint16 samples in native byte order) for scene/gltf_textures.cpp to convert.
//
// Memory: every image's storage as a texture (4 channels of uint16 plus its mip levels, about
// 8 x 4/3 bytes per texel) counts against kTextureMemoryBudget per scene; the image that would
// pass it is refused, naming the budget, before it is decoded.
//
// Errors (returned to tinygltf, which stops loading with them): an image whose header is not PNG
// or JPEG, is corrupt, truncated or beyond 16384 per side, a buffer view that does not fit its
// buffer, or the budget; each message names the image ("image 2 \"name\" (file.png)").
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>

namespace specula::gltf {

inline constexpr uint64_t kTextureMemoryBudget = uint64_t(1) << 30;  // bytes per scene

// Bytes a w x h image takes as a texture with its mip levels (the budget's measure).
uint64_t texture_storage_bytes(int width, int height);

struct ImageDecodeContext {
  const tinygltf::Model* model = nullptr;  // the model being parsed (its buffer views)
  uint64_t bytes_used = 0;                 // against kTextureMemoryBudget
};

// "image 2 \"name\" (file.png)" (or "(data URI)", "(buffer view 3)").
std::string describe_image(const tinygltf::Image& image, int index);

// tinygltf::LoadImageDataFunction; user_data is an ImageDecodeContext.
bool decode_gltf_image(tinygltf::Image* image, const int image_index, std::string* err,
                       std::string* warn, int req_width, int req_height, const unsigned char* bytes,
                       int size, void* user_data);

}  // namespace specula::gltf
