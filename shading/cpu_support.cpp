// Compiled WITHOUT -mavx2/-mfma (see CMakeLists.txt) so that an old CPU can run it and get a
// clear "unsupported CPU" message instead of SIGILL.
#include "shading/cpu_support.h"

namespace specula {

bool cpu_supports_lanes() {
#if defined(SPECULA_SIMD_AVX2)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return true;
#endif
}

const char* lane_isa_name() {
#if defined(SPECULA_SIMD_AVX2)
  return "avx2";
#else
  return "scalar";
#endif
}

}  // namespace specula
