// glTF 2.0 import (.gltf with external or data-URI buffers, and .glb) into the scene model.
//
// What a file becomes (the mapping, documented here once; docs/gltf.md repeats it):
//
// Geometry. The chosen scene's node tree is flattened: each node's world matrix is
// parent * local, local = its `matrix`, or T * R * S. Every drawn primitive becomes one Mesh
// (a Mesh carries one material); a glTF mesh used by several nodes is converted once and
// instanced. TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN are converted to triangle lists (strip
// triangle i = (v_i, v_{i+1+i%2}, v_{i+2-i%2}), fan triangle i = (v_{i+1}, v_{i+2}, v_0), as the
// spec says); POINTS and LINES* are skipped with one warning. A primitive without NORMAL gets
// flat normals (its triangles are de-indexed, normal = normalize(cross(b - a, c - a))).
// COLOR_0 (float or normalized u8/u16, VEC3 or VEC4) and TEXCOORD_0 are kept.
//
// Mirroring. An instance whose det(mat3(world)) < 0 (an odd number of negative scales) shows
// its triangles with the opposite winding in world space: the pipeline flips its front-face
// test for that instance (it reads the sign of the determinant; the importer does not reorder
// indices).
//
// Cameras (perspective and orthographic) are placed by their nodes, in traversal order; any
// scale in the node's matrix is removed (the columns are normalised).
//
// Materials (docs/design.md "Lights and materials"): pbrMetallicRoughness with base colour b,
// metallic m and roughness r becomes, for the Blinn model,
//     kd = b * (1 - m),  ks = mix(0.04, b, m),  alpha = r^2,
//     n_blinn = clamp(2 / alpha^2 - 2, 0, 10000)   (the Phong exponent of that lobe is n_blinn/4),
//     ka = min(kd + ks, 1): under a uniform ambient light a surface returns its diffuse plus its
//     specular reflectance (so metals, which have kd = 0, are not black in ambient light);
// emissiveFactor is kept (but dropped when an emissiveTexture would modulate it); alphaMode MASK keeps its cutoff; BLEND is drawn opaque (one warning);
// doubleSided is kept. A primitive without a material gets the glTF default material (white,
// metallic 1, roughness 1 -> kd = 0, ks = 1, n = 0). Textures are not applied (images are not
// even decoded): a textured material renders with its factors, and one warning says so.
//
// Lights: KHR_lights_punctual point, spot and directional lights placed by their nodes (a light
// shines down its node's -Z). Scene::exposure is chosen so the file does not clip to white:
//     exposure = 1 / sum_i E_i,  E_i = intensity_i / max(d_i, R)^2 (point, spot, in candela),
//                                E_i = intensity_i (directional, in lux),
// d_i the light's distance to the centre of the scene's bounding sphere and R its radius: the
// irradiance all lights together give at the middle of the scene maps to 1.
// A file without lights gets the default rig (and a warning): three white directional lights,
// key 0.6 lux travelling along -(0.5, 1, 0.7), fill 0.25 lux along -(-0.8, 0.3, 0.6), back
// 0.15 lux along -(0, -0.4, -1) (directions normalised), exposure 1.
//
// Errors: anything the importer cannot use safely (unreadable or empty file, invalid JSON, a
// bad .glb header, missing buffers, out-of-range indices of any kind, views or accessors past
// the end of their data, strides smaller than an element, indices beyond the vertex count,
// NaN or infinite positions, normals or colours, an unsupported entry of extensionsRequired,
// a bad scene index) throws SceneLoadError naming the file and the problem. Every byte read
// is bounds-checked first, so malformed input cannot make the importer read out of bounds.
#pragma once

#include "scene/scene.h"
#include "scene/scene_load_error.h"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace specula {

struct GltfImportOptions {
  int scene = -1;  // the glTF scene to draw; -1: the file's `scene`, else scene 0
  bool strict = false;  // refuse every violation of the specification (gltf_validation.h)
};

// Loads `file` (.gltf or .glb; the format is told by the content, not the extension).
// `warnings` receives one line per thing that was ignored or replaced (skipped point/line
// primitives, BLEND drawn opaque, textures not applied, the default light rig, ...).
// Throws SceneLoadError. Thread-safe: touches no global state.
Scene import_gltf(const std::filesystem::path& file, const GltfImportOptions& options,
                  std::vector<std::string>& warnings);

// The same from a file's bytes in memory (.gltf JSON or a whole .glb): `name` stands for the file
// in messages, external buffers are resolved against `base_folder`.
Scene import_gltf(std::span<const unsigned char> bytes, const std::filesystem::path& name,
                  const std::filesystem::path& base_folder, const GltfImportOptions& options,
                  std::vector<std::string>& warnings);

}  // namespace specula
