// Byte-range checks for the glTF importer: every byte an accessor reads lies inside its
// bufferView, and every bufferView inside its buffer (glTF 2.0 §3.6.1 "Buffers and Buffer Views",
// §3.6.2 "Accessors"). Sizes are in bytes; all arithmetic is overflow-free on size_t.
//
// Errors: an index out of range, a view past the end of its buffer, a stride smaller than its
// element, or elements past the end of their view fail through GltfSource::fail, naming the
// accessor (the `context` string), the view and the sizes involved.
#pragma once

#include "scene/gltf_import_context.h"

#include <cstddef>
#include <string>

namespace specula::gltf {

// Pointer to `count` elements of `element_size` bytes, `stride` bytes apart, starting `offset`
// bytes into buffer view `view_index`, after checking that the view lies inside its buffer and
// that the last element ends inside the view. nullptr when `count` is 0 (the view is checked).
const unsigned char* view_bytes(const GltfSource& source, int view_index, size_t offset,
                                size_t count, size_t element_size, size_t stride,
                                const std::string& context);

// The byte distance between elements in view `view_index`: its byteStride, or `element_size`
// when the view has none (tightly packed). Fails when it is smaller than `element_size`.
size_t element_stride(const GltfSource& source, int view_index, size_t element_size,
                      const std::string& context);

// The most elements an accessor without a bufferView may claim: nothing in the file bounds the
// size of its zeros.
inline constexpr size_t kMaxUnbackedElements = size_t(1) << 22;

// The checked bytes behind accessor `a` (`where` names it in messages), or nullptr when it has
// no bufferView (all zeros until sparse values replace some) or no elements; sets `stride`.
// Call it before allocating anything for the accessor.
const unsigned char* accessor_bytes(const GltfSource& source, const tinygltf::Accessor& a,
                                    size_t element_size, const std::string& where, size_t& stride);

}  // namespace specula::gltf
