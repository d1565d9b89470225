// The node walk of the glTF importer: the chosen scene's node tree flattened (glTF 2.0 §3.5
// "Scenes": node hierarchy and transformations), each node's world matrix = parent * local with
// local = its `matrix` or T * R * S (a slightly non-unit rotation quaternion is normalised).
// A node's mesh places one Instance per drawn primitive (gltf_primitives.h); its camera
// (§3.10 "Cameras", perspective or orthographic) is placed with the scale removed from the
// matrix; its KHR_lights_punctual light is placed by gltf_lights.h. Depth-first, children in
// order, iterative (a deep hierarchy cannot overflow the stack).
//
// Errors: a node, mesh or camera index out of range, a node reached twice (the hierarchy is not
// a tree), a transform with the wrong count of numbers or a non-finite one, a zero quaternion,
// a world transform element beyond kMaxCoordinate, a camera on a zero-scale node or with
// parameters the spec forbids fail through GltfSource::fail naming the node or camera.
#pragma once

#include "scene/gltf_import_context.h"
#include "scene/gltf_primitives.h"
#include "scene/scene.h"

#include <vector>

namespace specula::gltf {

// Places the trees under `roots` (node indices) in `scene`: instances, cameras and lights, in
// traversal order.
void walk_nodes(const GltfSource& source, const std::vector<int>& roots,
                GltfPrimitives& primitives, Scene& scene);

}  // namespace specula::gltf
