// The pow implementations a user would otherwise pick, as eight-lane functions for
// `specula cosn bench`: a scalar powf loop, and in the AVX2 build glibc's libmvec powf and SLEEF
// (powf8_u10, fastpowf8_u3500, exp2f8_u35(n * log2f8_u35)). They compute plain powf: no cosn
// contract, no flush.
#pragma once

#include <vector>

#include "shading/lanes.h"

namespace specula::cli::cosn_cli {

struct PowPeer {
  const char* name;    // column name, e.g. "sleef-u10"
  const char* detail;  // what it calls
  F8 (*pow8)(F8 x, F8 n);
};

// Available peers in this build, in column order (the scalar loop always first).
const std::vector<PowPeer>& pow_peers();

}  // namespace specula::cli::cosn_cli
