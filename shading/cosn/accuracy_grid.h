// The x at which the cos^n accuracy table is measured (`specula cosn accuracy`,
// docs/data/cosn_accuracy.csv, tests/test_cosn_accuracy.cpp): 2^20 + 1 uniform points i / 2^20
// in [0, 1], then every float in [0.99, 1), where x^n changes fastest for large n.
#pragma once

#include <cmath>
#include <vector>

namespace specula::cosn {

inline std::vector<float> accuracy_grid() {
  std::vector<float> xs;
  constexpr int kUniform = 1 << 20;
  for (int i = 0; i <= kUniform; ++i) xs.push_back(static_cast<float>(i) / kUniform);
  for (float x = 0.99f; x < 1.0f; x = std::nextafter(x, 2.0f)) xs.push_back(x);
  return xs;
}

}  // namespace specula::cosn
