// Accessor decoding (contract in gltf_accessors.h). glTF data need not be aligned for the host:
// every element is read with memcpy.
#include "scene/gltf_accessors.h"

#include "scene/gltf_byte_ranges.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace specula::gltf {
namespace {

constexpr AccessorRule kIndexRule{"indices", 1, 1, false, false, true};


int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices: no attribute we read has them
  }
}

const char* component_name(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "an invalid component type";
  }
}

// Decodes `count` elements of `components` components each, `stride` bytes apart, into floats.
// Normalized integers map to [0, 1] (unsigned) or [-1, 1] (signed) as the spec says. The caller
// has checked that every byte read lies inside the buffer.
template <class T>
void decode_as_float(const unsigned char* src, size_t stride, size_t count, int components,
                     bool normalized, float* out) {
  for (size_t i = 0; i < count; ++i, src += stride) {
    for (int c = 0; c < components; ++c) {
      T v;
      std::memcpy(&v, src + c * sizeof(T), sizeof(T));
      float f = float(v);
      if constexpr (std::is_integral_v<T>) {
        if (normalized) {
          f = f / float(std::numeric_limits<T>::max());
          if constexpr (std::is_signed_v<T>) f = std::max(f, -1.0f);
        }
      }
      *out++ = f;
    }
  }
}

void decode_floats(int component_type, const unsigned char* src, size_t stride, size_t count,
                   int components, bool normalized, float* out) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      decode_as_float<float>(src, stride, count, components, false, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      decode_as_float<int8_t>(src, stride, count, components, normalized, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      decode_as_float<uint8_t>(src, stride, count, components, normalized, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      decode_as_float<int16_t>(src, stride, count, components, normalized, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      decode_as_float<uint16_t>(src, stride, count, components, normalized, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      decode_as_float<uint32_t>(src, stride, count, components, normalized, out);
      break;
  }
}

template <class T>
void decode_as_u32(const unsigned char* src, size_t stride, size_t count, uint32_t* out) {
  for (size_t i = 0; i < count; ++i, src += stride) {
    T v;
    std::memcpy(&v, src, sizeof(T));
    out[i] = uint32_t(v);
  }
}

void decode_unsigned(int component_type, const unsigned char* src, size_t stride, size_t count,
                     uint32_t* out) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: decode_as_u32<uint8_t>(src, stride, count, out); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: decode_as_u32<uint16_t>(src, stride, count, out); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: decode_as_u32<uint32_t>(src, stride, count, out); break;
  }
}

// Validates an accessor against a rule; returns its component count.
int check_accessor(const GltfSource& source, int accessor_index, const AccessorRule& rule) {
  const tinygltf::Model& model = source.model;
  if (accessor_index < 0 || size_t(accessor_index) >= model.accessors.size())
    source.fail(std::string(rule.what) + ": accessor " + std::to_string(accessor_index) +
                " is out of range (the file has " + std::to_string(model.accessors.size()) + ")");
  const tinygltf::Accessor& a = model.accessors[size_t(accessor_index)];
  const std::string where = "accessor " + std::to_string(accessor_index) + " (" + rule.what + ")";
  const int components = component_count(a.type);
  if (components < rule.min_components || components > rule.max_components)
    source.fail(where + " has the wrong type: " + std::to_string(rule.min_components) +
                (rule.max_components != rule.min_components
                     ? " to " + std::to_string(rule.max_components)
                     : std::string()) +
                " components expected");
  const int ct = a.componentType;
  const bool is_float = ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool is_norm_unsigned = a.normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                 ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const bool is_index = !a.normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                          ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                          ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  if (!((rule.allow_float && is_float) || (rule.allow_normalized_unsigned && is_norm_unsigned) ||
        (rule.indices && is_index)))
    source.fail(where + " has the component type " + component_name(ct) +
                (a.normalized ? " (normalized)" : "") + ", which glTF does not allow here");
  if (a.count > (size_t(1) << 31))
    source.fail(where + " has an unreasonable count " + std::to_string(a.count));
  return components;
}

// Sparse substitution (glTF 2.0 §3.6.2.3): `count` (index, value) pairs overwrite elements.
// `write_values(dst_index, src_bytes)` decodes one tightly packed value element.
template <class Decode>
void apply_sparse(const GltfSource& source, int accessor_index, size_t element_size,
                  Decode&& write_values) {
  const tinygltf::Accessor& a = source.model.accessors[size_t(accessor_index)];
  if (!a.sparse.isSparse) return;
  const std::string where = "accessor " + std::to_string(accessor_index) + " sparse";
  const int n = a.sparse.count;
  if (n < 1 || size_t(n) > a.count)
    source.fail(where + " count " + std::to_string(n) + " must be in [1, " +
                std::to_string(a.count) + "]");
  const int ict = a.sparse.indices.componentType;
  if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    source.fail(where + " indices have the component type " + component_name(ict));
  if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
    source.fail(where + " has a negative byteOffset");
  const size_t isize = size_t(component_size(ict));
  const unsigned char* ibytes =
      view_bytes(source, a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset),
                 size_t(n), isize, isize, where + " indices");
  const unsigned char* vbytes =
      view_bytes(source, a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset),
                 size_t(n), element_size, element_size, where + " values");
  std::vector<uint32_t> indices(static_cast<size_t>(n));
  decode_unsigned(ict, ibytes, isize, size_t(n), indices.data());
  for (size_t i = 0; i < size_t(n); ++i) {
    if (indices[i] >= a.count)
      source.fail(where + " index " + std::to_string(indices[i]) + " is beyond the accessor's " +
                  std::to_string(a.count) + " elements");
    write_values(indices[i], vbytes + i * element_size);
  }
}

}  // namespace

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // not allowed in glTF 2.0 (INT and DOUBLE included)
  }
}

int read_floats(const GltfSource& source, int accessor_index, const AccessorRule& rule,
                std::vector<float>& out) {
  const int components = check_accessor(source, accessor_index, rule);
  const tinygltf::Accessor& a = source.model.accessors[size_t(accessor_index)];
  const std::string where = "accessor " + std::to_string(accessor_index) + " (" + rule.what + ")";
  const size_t element_size = size_t(component_size(a.componentType)) * size_t(components);
  size_t stride = 0;
  const unsigned char* src = accessor_bytes(source, a, element_size, where, stride);
  out.assign(a.count * size_t(components), 0.0f);  // no bufferView: zeros (then sparse)
  if (src) decode_floats(a.componentType, src, stride, a.count, components, a.normalized, out.data());
  apply_sparse(source, accessor_index, element_size, [&](uint32_t dst, const unsigned char* value) {
    decode_floats(a.componentType, value, element_size, 1, components, a.normalized,
                  out.data() + size_t(dst) * size_t(components));
  });
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i]))
      source.fail(where + " has a NaN or infinite value at element " +
                  std::to_string(i / size_t(components)));
  return components;
}

void read_indices(const GltfSource& source, int accessor_index, std::vector<uint32_t>& out) {
  check_accessor(source, accessor_index, kIndexRule);
  const tinygltf::Accessor& a = source.model.accessors[size_t(accessor_index)];
  const std::string where = "accessor " + std::to_string(accessor_index) + " (indices)";
  const size_t element_size = size_t(component_size(a.componentType));
  size_t stride = 0;
  const unsigned char* src = accessor_bytes(source, a, element_size, where, stride);
  out.assign(a.count, 0u);
  if (src) decode_unsigned(a.componentType, src, stride, a.count, out.data());
  apply_sparse(source, accessor_index, element_size, [&](uint32_t dst, const unsigned char* value) {
    decode_unsigned(a.componentType, value, element_size, 1, out.data() + dst);
  });
}

}  // namespace specula::gltf
