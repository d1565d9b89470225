// The built-in scenes (docs/design.md "The built-in scenes"), built in code so that a first render
// and the benchmarks need no files:
//
//   default           two rows of six spheres, n = 1, 8, 32, 128, 512, 1000 left to right, Phong
//                     on top, Blinn below; three coloured point lights and ambient; fixed camera
//                     (render at 1280x720 unless asked)
//   large             about one million triangles: a 10 x 5 field of finely tessellated spheres
//                     (~20k triangles each), the same lights and exponents
//   sphere:N[:L]      one UV sphere of about N triangles (N >= 8) whose disc covers about a
//                     third of a 16:9 frame, Blinn n = 32, lit by L = 1..4 directional lights
//                     (default 4); the scene of the llvmpipe comparison
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace specula {

// True when `name` names a built-in scene (it may still be malformed: see builtin_scene).
bool is_builtin_scene_name(std::string_view name);

// The built-in scene `name`; throws std::invalid_argument with a message naming the value and
// the problem for a malformed name (e.g. "sphere:0", "sphere:100:9").
Scene make_builtin_scene(std::string_view name);

// A UV sphere of `segments` x `rings` (2 * segments * (rings - 1) triangles), unit radius,
// centred at the origin, counter-clockwise seen from outside, smooth unit normals.
Mesh uv_sphere(int segments, int rings);

// One line per built-in scene, for --help.
std::string builtin_scene_help();

}  // namespace specula
