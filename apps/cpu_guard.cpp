// Refuses to start on a CPU that lacks what this build's lanes need, before any AVX2 code can
// run: this translation unit is compiled without AVX (apps/CMakeLists.txt) and its check runs as
// an ELF constructor of priority 101, i.e. before the C++ static initialisers of the other apps
// files (which are compiled with -mavx2 and may use AVX instructions). The library itself never
// exits: embedders call specula::cpu_supports_lanes() and get an error value.
#include <cstdio>
#include <cstdlib>

#include "shading/cpu_support.h"

namespace {

__attribute__((constructor(101))) void refuse_unsupported_cpu() {
  if (specula::cpu_supports_lanes()) return;
  std::fputs(
      "specula: unsupported CPU: this build needs AVX2 and FMA; rebuild with "
      "-DSPECULA_SIMD=scalar\n",
      stderr);
  std::_Exit(2);
}

}  // namespace
