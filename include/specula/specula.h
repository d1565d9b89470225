// specula: a CPU software rasterizer with Phong/Blinn shading in eight-wide SIMD lanes and a
// library of fast cos^n approximations. Everything an embedder needs:
//   specula/scene.h     the scene model, glTF loading, built-in scenes
//   specula/renderer.h  Renderer: draws a scene into memory the caller owns
//   specula/image.h     image views and pixel formats
//   specula/cosn.h      the cos^n methods on arrays: list, prepare, evaluate, bounds
//   specula/lane_path.h lane_path(): the lanes (AVX2 or portable) chosen for this CPU
//   specula/result.h    Result<T> and Status: errors as values, no exceptions
//   specula/version.h   version macros and version()
#pragma once

#include "specula/cosn.h"
#include "specula/image.h"
#include "specula/lane_path.h"
#include "specula/renderer.h"
#include "specula/result.h"
#include "specula/scene.h"
#include "specula/version.h"
