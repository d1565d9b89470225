// Baseline glue (CMakeLists.txt): an old CPU runs it and gets the portable lanes, never SIGILL.
#include "shading/cpu_support.h"

namespace specula {

bool cpu_has_avx2_fma() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

}  // namespace specula
