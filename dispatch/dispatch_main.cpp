// The baseline main of a dispatched program (cmake/lane_sets.cmake): chooses the lane set
// (dispatch/lane_choice.h), which runs that set's static initialisers, then calls the program's
// own main as compiled for that set. Exits 2 with the reason when no set can run here
// (SPECULA_LANES names a path this CPU or build lacks), never SIGILL.
#include <cstdio>
#include <cstring>

#include "dispatch/lane_choice.h"

int specula_main_avx2(int argc, char** argv);
int specula_main_portable(int argc, char** argv);

int main(int argc, char** argv) {
  const specula::Result<const specula::LaneSet*>& lanes = specula::chosen_lane_set();
  if (!lanes) {
    std::fprintf(stderr, "specula: %s\n", lanes.error().c_str());
    return 2;
  }
#if defined(SPECULA_LANE_SETS_AVX2)
  if (std::strcmp((*lanes)->name, "avx2") == 0) return specula_main_avx2(argc, argv);
#endif
#if defined(SPECULA_LANE_SETS_PORTABLE)
  if (std::strcmp((*lanes)->name, "portable") == 0) return specula_main_portable(argc, argv);
#endif
  std::fprintf(stderr, "specula: lane set %s has no main\n", (*lanes)->name);
  return 2;
}
