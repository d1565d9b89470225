// Accessor decoding for the glTF importer: an accessor (glTF 2.0 §3.6.2 "Accessors", with
// sparse substitution, §3.6.2.3) decoded into floats or 32-bit indices, after its type and
// component type are checked against what the attribute allows and its bytes against its view
// (gltf_byte_ranges.h).
//
// Errors: an accessor index out of range, a type or component type the attribute does not allow,
// a count above 2^31, bad sparse indices or values, any byte out of range, and (for floats) a NaN
// or infinite value fail through GltfSource::fail, naming the accessor and the attribute.
#pragma once

#include "scene/gltf_import_context.h"

#include <cstdint>
#include <vector>

namespace specula::gltf {

// What an attribute accepts: element sizes and component types.
struct AccessorRule {
  const char* what;  // "POSITION", "indices", ... for messages
  int min_components, max_components;
  bool allow_float;
  bool allow_normalized_unsigned;  // normalized u8/u16 (colours, uvs)
  bool indices;                    // unsigned u8/u16/u32, not normalized
};

inline constexpr AccessorRule kPositionRule{"POSITION", 3, 3, true, false, false};
inline constexpr AccessorRule kNormalRule{"NORMAL", 3, 3, true, false, false};
inline constexpr AccessorRule kColorRule{"COLOR_0", 3, 4, true, true, false};
inline constexpr AccessorRule kTexcoordRule{"TEXCOORD_0", 2, 2, true, true, false};
inline constexpr AccessorRule kTexcoord1Rule{"TEXCOORD_1", 2, 2, true, true, false};
inline constexpr AccessorRule kTangentRule{"TANGENT", 4, 4, true, false, false};

// Bytes of one component of glTF componentType `component_type`; 0 for a type glTF 2.0 does
// not allow (INT and DOUBLE included).
int component_size(int component_type);

// Decodes accessor `accessor_index` into out (count x components floats, element-major);
// normalized integers map to [0, 1] (unsigned) or [-1, 1] (signed). Returns the component count.
int read_floats(const GltfSource& source, int accessor_index, const AccessorRule& rule,
                std::vector<float>& out);

// Decodes an index accessor (unsigned u8/u16/u32, not normalized) into out. The caller checks the
// values against the vertex count.
void read_indices(const GltfSource& source, int accessor_index, std::vector<uint32_t>& out);

}  // namespace specula::gltf
