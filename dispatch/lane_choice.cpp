#include "dispatch/lane_choice.h"

#include <cstdlib>
#include <string>
#include <string_view>

#include "shading/cpu_support.h"
#include "specula/lane_path.h"

// The start and end of each set's deferred initialisers (cmake/lane_sets.cmake), defined by the
// linker when the section exists; weak, so a set without initialisers (or one linked unlocalized,
// whose initialisers ran at load) reads as an empty range.
extern "C" {
using SpeculaInitializer = void (*)();
extern const SpeculaInitializer __start_specula_init_avx2[] __attribute__((weak));
extern const SpeculaInitializer __stop_specula_init_avx2[] __attribute__((weak));
extern const SpeculaInitializer __start_specula_init_portable[] __attribute__((weak));
extern const SpeculaInitializer __stop_specula_init_portable[] __attribute__((weak));
}

namespace specula {
namespace {

void run_initializers(const SpeculaInitializer* begin, const SpeculaInitializer* end) {
  if (begin == nullptr || end == nullptr) return;
  for (const SpeculaInitializer* f = begin; f != end; ++f) (*f)();
}

const LaneSet* avx2_set() {
#if defined(SPECULA_LANE_SETS_AVX2)
  return specula_lane_set_avx2();
#else
  return nullptr;
#endif
}

const LaneSet* portable_set() {
#if defined(SPECULA_LANE_SETS_PORTABLE)
  return specula_lane_set_portable();
#else
  return nullptr;
#endif
}

Result<const LaneSet*> choose() {
  const char* env = std::getenv("SPECULA_LANES");
  const std::string_view forced = env ? env : "";
  const bool cpu_avx2 = cpu_has_avx2_fma();
  const LaneSet* chosen = nullptr;
  if (forced == "avx2") {
    if (!avx2_set())
      return Error{"SPECULA_LANES=avx2, but this build has no AVX2 lanes (SPECULA_SIMD=scalar)"};
    if (!cpu_avx2)
      return Error{"SPECULA_LANES=avx2, but this CPU lacks AVX2 or FMA (unset SPECULA_LANES "
                   "or set it to portable)"};
    chosen = avx2_set();
  } else if (forced == "portable") {
    if (!portable_set())
      return Error{"SPECULA_LANES=portable, but this build has only the AVX2 lanes "
                   "(SPECULA_SIMD=avx2)"};
    chosen = portable_set();
  } else if (forced.empty()) {
    chosen = cpu_avx2 && avx2_set() ? avx2_set() : portable_set();
    if (!chosen)
      return Error{"unsupported CPU: this build has only the AVX2 lanes (SPECULA_SIMD=avx2) and "
                   "this CPU lacks AVX2 or FMA; rebuild with SPECULA_SIMD=dispatch or scalar"};
  } else {
    return Error{"SPECULA_LANES='" + std::string(forced) + "' is neither avx2 nor portable"};
  }
  if (chosen == avx2_set())
    run_initializers(__start_specula_init_avx2, __stop_specula_init_avx2);
  else
    run_initializers(__start_specula_init_portable, __stop_specula_init_portable);
  return chosen;
}

}  // namespace

const Result<const LaneSet*>& chosen_lane_set() {
  static const Result<const LaneSet*> chosen = choose();
  return chosen;
}

Result<std::string_view> lane_path() {
  const Result<const LaneSet*>& lanes = chosen_lane_set();
  if (!lanes) return Error{lanes.error()};
  return std::string_view((*lanes)->name);
}

}  // namespace specula
