// The lane set this process uses, chosen once (thread-safe) from the CPU and SPECULA_LANES:
//   unset or empty  AVX2+FMA lanes when the CPU has both and the build has them, else portable
//   avx2            the AVX2+FMA lanes; an error when the CPU or the build lacks them
//   portable        the portable lanes; an error when the build lacks them
// Any other value is an error. Choosing a set runs its deferred static initialisers
// (cmake/lane_sets.cmake) before it is returned. Compiled for baseline x86-64.
#pragma once

#include "dispatch/lane_set.h"
#include "specula/result.h"

namespace specula {

// The chosen set, or the reason none can run (the same value for the life of the process).
const Result<const LaneSet*>& chosen_lane_set();

}  // namespace specula
