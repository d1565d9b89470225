// Byte-range checks (contract in gltf_byte_ranges.h).
#include "scene/gltf_byte_ranges.h"

namespace specula::gltf {

const unsigned char* view_bytes(const GltfSource& source, int view_index, size_t offset,
                                size_t count, size_t element_size, size_t stride,
                                const std::string& context) {
  const tinygltf::Model& model = source.model;
  if (view_index < 0 || size_t(view_index) >= model.bufferViews.size())
    source.fail(context + ": bufferView " + std::to_string(view_index) +
                " is out of range (the file has " + std::to_string(model.bufferViews.size()) + ")");
  const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
  const std::string vwhere = "bufferView " + std::to_string(view_index);
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    source.fail(vwhere + ": buffer " + std::to_string(view.buffer) +
                " is out of range (the file has " + std::to_string(model.buffers.size()) + ")");
  const size_t buffer_size = model.buffers[size_t(view.buffer)].data.size();
  if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset)
    source.fail(vwhere + " (offset " + std::to_string(view.byteOffset) + ", length " +
                std::to_string(view.byteLength) + ") runs past the end of buffer " +
                std::to_string(view.buffer) + " (" + std::to_string(buffer_size) + " bytes)");
  if (count == 0) return nullptr;
  // Last byte read: offset + stride * (count - 1) + element_size, computed without overflow.
  const size_t length = view.byteLength;
  bool fits = offset <= length && element_size <= length - offset;
  if (fits && count > 1) {
    const size_t room = length - offset - element_size;
    fits = stride == 0 || (count - 1) <= room / stride;
  }
  if (!fits)
    source.fail(context + " (" + std::to_string(count) + " elements of " +
                std::to_string(element_size) + " bytes, stride " + std::to_string(stride) +
                ", offset " + std::to_string(offset) + ") reads past the end of " + vwhere + " (" +
                std::to_string(length) + " bytes)");
  return model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + offset;
}

size_t element_stride(const GltfSource& source, int view_index, size_t element_size,
                      const std::string& context) {
  const tinygltf::Model& model = source.model;
  if (view_index < 0 || size_t(view_index) >= model.bufferViews.size())
    source.fail(context + ": bufferView " + std::to_string(view_index) +
                " is out of range (the file has " + std::to_string(model.bufferViews.size()) + ")");
  const size_t view_stride = model.bufferViews[size_t(view_index)].byteStride;
  const size_t stride = view_stride != 0 ? view_stride : element_size;  // 0: tightly packed
  if (stride < element_size)
    source.fail(context + ": byteStride " + std::to_string(stride) + " of bufferView " +
                std::to_string(view_index) + " is smaller than its element (" +
                std::to_string(element_size) + " bytes)");
  return stride;
}

const unsigned char* accessor_bytes(const GltfSource& source, const tinygltf::Accessor& a,
                                    size_t element_size, const std::string& where, size_t& stride) {
  if (a.bufferView < -1)
    source.fail(where + ": bufferView " + std::to_string(a.bufferView) + " is out of range");
  if (a.bufferView == -1) {
    if (a.count > kMaxUnbackedElements)
      source.fail(where + " has no bufferView and " + std::to_string(a.count) +
                  " elements (more than " + std::to_string(kMaxUnbackedElements) + ")");
    return nullptr;
  }
  if (a.count == 0) return nullptr;
  stride = element_stride(source, a.bufferView, element_size, where);
  return view_bytes(source, a.bufferView, a.byteOffset, a.count, element_size, stride, where);
}

}  // namespace specula::gltf
