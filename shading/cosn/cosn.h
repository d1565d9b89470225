// The cos^n method library: fast approximations of x^n for the specular term, each measured
// against exact pow (DESIGN.md "cos^n methods").
//
// Contract of every method (tests/test_cosn_contract.cpp):
//   cosn(x, n) = x^n for x > 0, and 0 for x <= 0 or NaN (also when n = 0: cosn(x, 0) is 1 for
//   x > 0 and 0 for x <= 0);
//   n is clamped to [0, 10000]; for any input x (negative, -0, subnormal, NaN, +-inf, > 1) eval
//   returns a finite value in [0, 1]: 0 for x <= 0 or NaN, 1 for x >= 1 when n > 0; results
//   below 2^-24 are returned as 0, so no method produces subnormals.
//
// Use: prepare(method, n) once per material (per exponent), then eval(prepared, x) per eight
// pixels, or eval(prepared, xs, ys) for a whole span of values collected first (faster: the
// method's kernel runs inlined in one loop with its constants in registers, no call per eight). `Prepared::bound` is a certified upper bound of max |eval(x) - x^n| over x in [0, 1]
// for that exact n, so the renderer can pick the cheapest method a scene cannot tell apart.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "shading/lanes.h"

namespace specula::cosn {

struct Method;

// Per-exponent constants for one method. Cheap to copy; lives as long as the material uses it.
struct Prepared {
  const Method* method = nullptr;
  float n = 0.0f;       // the exponent after clamping to [0, 10000]
  double bound = 1.0;   // certified max |eval(x) - x^n| over x in [0, 1] for this n
  alignas(32) float c[16] = {};  // method-specific constants (documented per method)
  int k = 0;                     // method-specific integer (squarings, table size, ...)
  // eval(x) == 0 for every x <= zero_below (always >= 0; 0 where the method states no more than
  // the contract's x <= 0). Methods whose eval is non-decreasing in x (exact, pow-float, the
  // limit family) state the largest such float: where x^n flushes below 2^-24, or limit's clamp
  // to 0. A caller may skip eval for eight lanes at or below it (the shader does) and get the
  // same bits.
  float zero_below = 0.0f;
  std::shared_ptr<const std::vector<float>> table;  // method-specific table, or null
};

// One method of the library, described for the `specula cosn` tables and the docs.
struct Method {
  std::string_view name;     // command-line name, e.g. "exp2-poly3", "schlick"
  std::string_view formula;  // one line, e.g. "x / (n - n*x + x)"
  std::string_view source;   // author, year
  // Relative cost used by --cosn auto to order candidates (ns per eight lanes measured on the
  // reference machine; only the order matters).
  double nominal_ns;
  Prepared (*prepare)(double n);
  // Eight lanes, one call each (p.method must be this method).
  F8 (*eval)(const Prepared& p, F8 x);
  // y[i] = eval(p, x[i]) lane for lane, bit for bit, for i in [0, count); any count (the tail
  // below a multiple of 8 uses masked loads/stores: nothing outside x[0, count) is read, nothing
  // outside y[0, count) is written). x == y (in place) is allowed, other overlap is not. No
  // alignment needed. Thread-safe (reads p only).
  void (*eval_span)(const Prepared& p, const float* x, float* y, std::size_t count);
};

// Every method, in a stable order (the order of the tables).
std::span<const Method* const> all_methods();

// The method with this command-line name, or nullptr.
const Method* find_method(std::string_view name);

inline Prepared prepare(const Method& m, double n) { return m.prepare(n); }
inline F8 eval(const Prepared& p, F8 x) { return p.method->eval(p, x); }
// y[i] = cosn(x[i], n) for every i, as Method::eval_span; y.size() must equal x.size() (else
// std::invalid_argument, nothing written). x and y may be the same span.
inline void eval(const Prepared& p, std::span<const float> x, std::span<float> y) {
  if (x.size() != y.size())
    throw std::invalid_argument("cosn::eval: " + std::to_string(x.size()) + " inputs but " +
                                std::to_string(y.size()) + " outputs");
  p.method->eval_span(p, x.data(), y.data(), x.size());
}

// The double-precision reference with the cosn rule: 0 for x <= 0 or NaN, 1 for x >= 1, else
// std::pow(x, n) with n clamped to [0, 10000]. No flush below 2^-24 (that is the methods' rule).
double reference(double x, double n);

}  // namespace specula::cosn
