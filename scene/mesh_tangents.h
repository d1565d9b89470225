// Per-vertex tangents for normal mapping, computed from positions, normals and uvs when a glTF
// mesh has no TANGENT (glTF 2.0 §3.7.2.1: "client implementations SHOULD calculate tangents
// using default MikkTSpace algorithms").
//
// Method, after MikkTSpace (Morten S. Mikkelsen, "Simulation of Wrinkled Surfaces Revisited",
// 2008): per triangle, the tangent T = dP/du and bitangent B = dP/dv from its edge and uv
// differences; at each corner both are projected onto the plane of that vertex's normal,
// normalised and weighted by the corner's angle, then summed per vertex; the sum of T is made
// orthogonal to the unit normal (Gram-Schmidt) and normalised. Handedness w = +1 where
// cross(N, T) points along -B, -1 otherwise: glTF's bitangent is cross(N, T) * w and points up
// the normal map's image, toward decreasing v in glTF's uv (origin top-left), so a mirrored uv
// layout flips w. Unlike MikkTSpace, vertices are not split where neighbouring triangles
// disagree (the mesh keeps its indexing): there the tangent is the weighted mean.
//
// Degenerate input never gives NaN: triangles of zero area or whose uvs have zero signed area
// contribute nothing; a vertex left with no usable tangent (or a zero normal) gets any unit
// vector orthogonal to its normal, w = +1.
#pragma once

#include "scene/scene.h"

namespace specula {

// Fills mesh.tangents (one per position, xyz unit, w = +-1), replacing what was there. Needs
// mesh.uvs and mesh.normals with one entry per position (else throws std::invalid_argument);
// indices must be in range (the importer checks them). Not thread-safe on the same mesh.
void generate_tangents(Mesh& mesh);

}  // namespace specula
