// What the glTF 2.0 specification and its JSON schema require of a file, beyond the checks the
// import stages make on what they read (indices, byte ranges, finite values: see
// gltf_import_context.h). Source: The Khronos Group, "glTF 2.0 Specification", 2021
// (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html) and its JSON schema; section
// numbers below are the specification's.
//
// A violation that leaves the drawing undefined fails through GltfSource::fail (SceneLoadError),
// naming the rule. Every other violation of a MUST is returned as one line naming the object,
// the problem and the rule; the importer makes them warnings, or refuses the file with the
// first of them when loading strictly. Reads the whole model once; allocates only the lines.
#pragma once

#include "scene/gltf_import_context.h"

#include <string>
#include <vector>

namespace specula::gltf {

// Refused: asset.version with a major version other than 2, or an asset.minVersion above 2.0
// (§3.2: a client MUST NOT load a file whose version it does not support).
// Returned (one line each, in this order, objects by index):
//   accessors     count >= 1 (schema); byteOffset a multiple of the component size, and of 4
//                 for vertex attributes (§3.6.2.4), also with the bufferView's byteOffset;
//                 min and max with one number per component (schema); normalized not set on
//                 FLOAT or UNSIGNED_INT (schema)
//   bufferViews   byteLength >= 1 (schema; tinygltf refuses a byteStride that is not a
//                 multiple of 4 up to 252)
//   buffers       byteLength >= 1 (schema)
//   meshes        at least one primitive (schema); POSITION accessors with min and max (§3.7.2.1)
//   nodes         rotation a unit quaternion (§3.5.3); the node walk refuses a drawn hierarchy
//                 that is not a tree (tinygltf drops translation, rotation and scale beside a
//                 matrix, so that rule cannot be seen here: the matrix is used)
//   scenes        at least one node (schema)
//   materials     baseColorFactor, metallicFactor, roughnessFactor, emissiveFactor and
//                 occlusion strength in [0, 1]; texture indices in range and texCoord >= 0
//                 (schema)
//   textures      source and sampler indices in range (schema)
//   extensions    every extensionsRequired entry also in extensionsUsed (§3.12)
std::vector<std::string> specification_violations(const GltfSource& source);

}  // namespace specula::gltf
