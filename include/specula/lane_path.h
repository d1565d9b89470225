// Which lane implementation this process renders with. The library carries the AVX2+FMA lanes
// and the portable lanes and chooses once per process, at the first call that needs them: AVX2
// when the CPU has AVX2 and FMA, else portable. The environment variable SPECULA_LANES=avx2 or
// SPECULA_LANES=portable forces one; the images of both paths are byte-identical, the AVX2
// path is faster.
#pragma once

#include <string_view>

#include "specula/export.h"
#include "specula/result.h"

namespace specula {

// "avx2" or "portable": the lanes every Renderer and cos^n call of this process uses. An error
// (and the same error from Renderer::status(), cos^n prepare and eval) when SPECULA_LANES
// names a path this CPU or build lacks, or another value. Thread-safe; the same value for the
// life of the process.
SPECULA_API Result<std::string_view> lane_path();

}  // namespace specula
