// What the CPU offers the lane sets (dispatch/lane_choice.h).
#pragma once

namespace specula {

// True when the CPU (and the OS, for the ymm state) supports AVX2 and FMA, everything the AVX2
// lanes use. Safe to call on any x86-64 CPU: its translation unit is baseline glue, compiled
// without AVX, so nothing here can raise SIGILL.
bool cpu_has_avx2_fma();

}  // namespace specula
