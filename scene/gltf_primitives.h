// Primitives for the glTF importer: each drawn mesh primitive (glTF 2.0 §3.7.2.1) becomes one
// scene Mesh, converted once however many nodes instance it. Modes: TRIANGLES, TRIANGLE_STRIP and
// TRIANGLE_FAN become triangle lists by the spec's rules (gltf_import.h states them); POINTS and
// LINES* are skipped and counted for one warning. Attributes: POSITION, NORMAL, COLOR_0,
// TEXCOORD_0, TEXCOORD_1 and TANGENT (kept only with NORMAL, as glTF says); a primitive without
// NORMAL is de-indexed and gets flat normals
// normalize(cross(b - a, c - a)) (zero for a degenerate triangle).
//
// Errors: an unknown mode, an attribute whose element count differs from POSITION's, an index at
// or beyond the vertex count, and every accessor problem (gltf_accessors.h) fail through
// GltfSource::fail naming the mesh and primitive. A primitive without POSITION is skipped with a
// warning.
#pragma once

#include "scene/gltf_import_context.h"
#include "scene/gltf_materials.h"
#include "scene/scene.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace specula::gltf {

class GltfPrimitives {
 public:
  // Converted meshes are appended to `meshes` (the scene's), their materials taken from
  // `materials`; `warnings` receives the lines for skipped primitives.
  GltfPrimitives(const GltfSource& source, GltfMaterials& materials, std::vector<Mesh>& meshes,
                 std::vector<std::string>& warnings)
      : source_(source), materials_(materials), meshes_(meshes), warnings_(warnings) {}

  // Index in the scene's meshes of primitive `primitive_index` of glTF mesh `mesh_index`
  // (converted on first use), or -1 when the primitive is not drawn.
  int scene_mesh(int mesh_index, int primitive_index);

  // One warning for the point and line primitives skipped, when there were any.
  void add_warnings(std::vector<std::string>& warnings) const;

 private:
  int convert(int mesh_index, int primitive_index);

  const GltfSource& source_;
  GltfMaterials& materials_;
  std::vector<Mesh>& meshes_;
  std::vector<std::string>& warnings_;
  std::map<std::pair<int, int>, int> converted_;  // (glTF mesh, primitive) -> scene mesh or -1
  int skipped_primitives_ = 0;
};

}  // namespace specula::gltf
