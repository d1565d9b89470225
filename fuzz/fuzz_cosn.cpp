// libFuzzer target: every cos^n method of <specula/cosn.h> on arbitrary (x, n). The input is a
// method index (1 byte), n (a double: any bit pattern), then the floats x. Expected, for every
// method: prepare() refuses n NaN or outside [0, 10000] and accepts the rest; eval() gives a
// finite result in [0, 1], 0 for x <= 0 or NaN, 1 for x >= 1 when n > 0, no subnormal, and
// within bound() of the double reference for x in [0, 1] when the bound is certified.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "specula/cosn.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 9) return 0;
  static const std::vector<specula::cosn::MethodInfo> methods = specula::cosn::list_methods();
  const specula::cosn::MethodInfo& method = methods[data[0] % methods.size()];
  double n;
  std::memcpy(&n, data + 1, sizeof n);
  data += 9;
  size -= 9;
  auto prepared = specula::cosn::prepare(method.name, n);
  const bool in_range = n >= 0.0 && n <= 10000.0;
  if (prepared.ok() != in_range) std::abort();  // prepare() took a bad n or refused a good one
  if (!prepared.ok()) return 0;
  std::vector<float> x(size / 4), y(x.size());
  if (!x.empty()) std::memcpy(x.data(), data, x.size() * 4);
  if (!specula::cosn::eval(*prepared, x, y).ok()) std::abort();
  const double n_used = prepared->exponent();
  const bool certified = prepared->bound_kind() == specula::cosn::BoundKind::certified;
  for (size_t i = 0; i < x.size(); ++i) {
    const float v = y[i];
    if (!std::isfinite(v) || v < 0.0f || v > 1.0f) std::abort();          // finite, in [0, 1]
    if (v != 0.0f && std::fpclassify(v) == FP_SUBNORMAL) std::abort();     // no subnormal
    if (!(x[i] > 0.0f) && v != 0.0f) std::abort();                        // x <= 0 or NaN: 0
    if (x[i] >= 1.0f && n_used > 0.0 && v != 1.0f) std::abort();           // x >= 1: 1
    if (certified && x[i] >= 0.0f && x[i] <= 1.0f &&
        std::abs(double(v) - specula::cosn::reference(x[i], n_used)) > prepared->bound())
      std::abort();  // beyond the certified bound
  }
  return 0;
}
