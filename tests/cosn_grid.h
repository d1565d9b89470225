// Test helper for the cos^n tests: max |eval - reference| of a prepared method over a grid of x.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "shading/cosn/cosn.h"

namespace specula::test {

// `uniform` + 1 points i/uniform in [0, 1], plus every float in [1 - near_one_width, 1),
// padded with 1s to a multiple of 8.
inline std::vector<float> cosn_grid(int uniform, float near_one_width) {
  std::vector<float> xs;
  for (int i = 0; i <= uniform; ++i) xs.push_back(static_cast<float>(i) / uniform);
  for (float x = 1.0f - near_one_width; x < 1.0f; x = std::nextafter(x, 2.0f)) xs.push_back(x);
  while (xs.size() % 8) xs.push_back(1.0f);
  return xs;
}

struct GridError {
  double max = 0.0;
  float at = 0.0f;
};

// Against the double reference for the requested (not float-rounded) n.
inline GridError cosn_max_error(const cosn::Prepared& p, double n, const std::vector<float>& xs) {
  GridError e;
  for (std::size_t i = 0; i < xs.size(); i += 8) {
    const F8 y = cosn::eval(p, F8::loadu(&xs[i]));
    for (int l = 0; l < 8; ++l) {
      const double d = std::abs(static_cast<double>(y[l]) - cosn::reference(xs[i + l], n));
      if (d > e.max) e = {d, xs[i + l]};
    }
  }
  return e;
}

}  // namespace specula::test
