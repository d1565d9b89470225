// Lights for the glTF importer: KHR_lights_punctual lights placed by their nodes (point and spot
// in candela, directional in lux, shining down the node's -Z; "KHR_lights_punctual" extension
// specification), the exposure that keeps a lit file from clipping to white, and the default
// rig for a file without lights (the formulas and the rig are documented in gltf_import.h).
//
// Errors: a node's extension without a light index, an index out of range, an unknown type, spot
// cone angles outside 0 <= inner < outer <= pi/2, a colour that is not 3 finite non-negative
// numbers, a negative or non-finite intensity or range, and a degenerate node matrix fail
// through GltfSource::fail naming the node or the light.
#pragma once

#include "scene/gltf_import_context.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

namespace specula::gltf {

// The light that node `node_index` (with world matrix `world`) places through its
// KHR_lights_punctual `extension` object.
Light placed_light(const GltfSource& source, int node_index, const tinygltf::Value& extension,
                   const glm::dmat4& world);

// 1 / (the irradiance all of scene.lights give at the centre of the scene's bounding sphere),
// each point or spot light taken at no less than the sphere's radius; 1 when that is not finite.
float balanced_exposure(const Scene& scene);

// Appends the three directional lights of the default rig and sets the exposure to 1.
void add_default_light_rig(Scene& scene);

}  // namespace specula::gltf
