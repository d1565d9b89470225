// glTF image decoding (contract in gltf_images.h).
#include "scene/gltf_images.h"

#include <cstring>
#include <span>
#include <stdexcept>

#include "scene/image_decode.h"

namespace specula::gltf {

uint64_t texture_storage_bytes(int width, int height) {
  const uint64_t level0 = uint64_t(width) * uint64_t(height) * 4 * sizeof(uint16_t);
  return level0 + level0 / 3 + 64;  // the mip levels add at most a third (plus rounding)
}

std::string describe_image(const tinygltf::Image& image, int index) {
  std::string s = "image " + std::to_string(index);
  if (!image.name.empty()) s += " \"" + image.name + "\"";
  if (image.bufferView >= 0)
    s += " (buffer view " + std::to_string(image.bufferView) + ")";
  else if (!image.uri.empty())
    s += " (" + image.uri + ")";
  else
    s += " (data URI)";
  return s;
}

bool decode_gltf_image(tinygltf::Image* image, const int image_index, std::string* err,
                       std::string*, int, int, const unsigned char* bytes, int size,
                       void* user_data) {
  auto& context = *static_cast<ImageDecodeContext*>(user_data);
  try {
    if (image->bufferView >= 0) {
      // tinygltf hands the view's bytes without checking them against the buffer.
      const tinygltf::Model& model = *context.model;
      const tinygltf::BufferView& view = model.bufferViews[size_t(image->bufferView)];
      const tinygltf::Buffer& buffer = model.buffers[size_t(view.buffer)];
      if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
        throw std::runtime_error("its buffer view runs past the end of buffer " +
                                 std::to_string(view.buffer));
    }
    if (size <= 0 || bytes == nullptr) throw std::runtime_error("has no data");
    const std::span<const unsigned char> data(bytes, size_t(size));
    const ImageHeader header = read_image_header(data);
    const uint64_t need = texture_storage_bytes(header.width, header.height);
    if (need > kTextureMemoryBudget - context.bytes_used)
      throw std::runtime_error(
          "is " + std::to_string(header.width) + "x" + std::to_string(header.height) +
          ": the scene's images would need more than the texture memory budget of " +
          std::to_string(kTextureMemoryBudget >> 20) + " MiB");
    context.bytes_used += need;
    const DecodedImage decoded = decode_image_bytes(data);
    image->width = decoded.width;
    image->height = decoded.height;
    image->component = decoded.channels;
    image->bits = decoded.bits;
    image->pixel_type = decoded.bits == 16 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                           : TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.resize(decoded.samples.size() * sizeof(uint16_t));
    std::memcpy(image->image.data(), decoded.samples.data(), image->image.size());
    image->as_is = false;
    return true;
  } catch (const std::exception& e) {
    if (err) *err += describe_image(*image, image_index) + ": " + e.what() + "\n";
    return false;
  }
}

}  // namespace specula::gltf
