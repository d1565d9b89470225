// specula's cos^n library: fast approximations of cosn(x, n) = x^n, the specular term of the
// Phong and Blinn reflection models, each with an error bound for the exponent it was prepared
// for. This header is all an embedder needs: it includes only the standard library and
// <specula/result.h>, and exposes no lane types and no intrinsics.
//
// The function every method approximates:
//   cosn(x, n) = x^n for x > 0, and 0 for x <= 0 or NaN (also when n = 0: cosn(x, 0) is 1 for
//   x > 0 and 0 for x <= 0).
// Contract of every method, for every float x (negative, -0, subnormal, NaN, +-inf, > 1) and every
// n in [0, 10000] (fractional too): the result is finite and in [0, 1]; it is 0 for x <= 0 or NaN
// and 1 for x >= 1 when n > 0; results below 2^-24 are returned as 0, so no method produces
// subnormals. The error of a method is |eval(x) - x^n| over x in [0, 1] against the double
// reference below; `bound()` of a prepared method is an upper bound of it for that exact n, of
// the kind `bound_kind()` says.
//
// Use:
//   auto p = specula::cosn::prepare("exp2-poly-mid", 64.0);   // once per exponent
//   if (!p) { log(p.error()); return; }
//   specula::Status s = specula::cosn::eval(*p, xs, ys);     // ys[i] = x^64 for every xs[i]
//
// Errors are values (Result, Status: <specula/result.h>); no exception leaves these functions.
// Thread safety: every function is safe to call from any number of threads at once; a
// PreparedMethod is immutable and may be shared between threads.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "specula/export.h"
#include "specula/result.h"

namespace specula::cosn {

// How a method's bound is known.
enum class BoundKind {
  // Proved: derived from component bounds (a rounding-error analysis of the float evaluation,
  // exhaustive checks of the polynomials over their reduced ranges, an exact chord error).
  certified,
  // Estimated: the approximation's model error is found by dense sampling over x and local
  // refinement around the largest samples (rounding terms on top are proved). Very likely an
  // upper bound, but not a proof: the true maximum may lie slightly above it.
  estimated,
};

// "certified" or "estimated".
SPECULA_API std::string_view to_string(BoundKind kind);

// One method of the library. The strings are static: they outlive every call.
struct MethodInfo {
  std::string_view name;     // the name prepare() takes, e.g. "exp2-poly-mid", "schlick"
  std::string_view formula;  // one line, e.g. "x / (n - n*x + x)"
  std::string_view source;   // author and year of the method (or "this project")
  BoundKind bound_kind;      // the kind of every bound this method's prepare() gives
  // Relative cost: ns per eight values measured on one reference machine (x86-64, AVX2+FMA, one
  // thread). Only the order between methods is meaningful.
  double nominal_ns;
};

// Every method, in a stable order (references first, then roughly from most to least accurate).
// Empty when no lane set can run here (lane_path() says why; prepare() returns that error).
SPECULA_API std::vector<MethodInfo> list_methods();

class PreparedMethod;
SPECULA_API Result<PreparedMethod> prepare(std::string_view method_name, double n);
SPECULA_API Status eval(const PreparedMethod& prepared, std::span<const float> x,
                        std::span<float> y);

// A method prepared for one exponent: its per-exponent constants and its error bound. Cheap to
// copy (copies share the same immutable state); obtained from prepare() only.
class SPECULA_API PreparedMethod {
 public:
  const MethodInfo& method() const;
  // n as the method evaluates it: the n given to prepare(), rounded to float.
  double exponent() const;
  // Upper bound of max |eval(x) - x^n| over x in [0, 1] for this n (of the kind bound_kind()).
  double bound() const;
  BoundKind bound_kind() const;

 private:
  struct State;  // the implementation's
  explicit PreparedMethod(std::shared_ptr<const State> state) : state_(std::move(state)) {}
  std::shared_ptr<const State> state_;
  friend Result<PreparedMethod> prepare(std::string_view method_name, double n);
  friend Status eval(const PreparedMethod& prepared, std::span<const float> x,
                        std::span<float> y);
};

// The method named `method_name`, prepared for exponent n in [0, 10000].
// Errors: an unknown name (the message names it and lists the known methods); n NaN or outside
// [0, 10000] (the message gives n and the range).
SPECULA_API Result<PreparedMethod> prepare(std::string_view method_name, double n);

// y[i] = the prepared method's cosn(x[i], n) for every i. x and y may be the same span (in
// place); no other overlap. Any size, no alignment needed; nothing outside y is written.
// Error: x.size() != y.size() (the message gives both sizes; nothing is written).
SPECULA_API Status eval(const PreparedMethod& prepared, std::span<const float> x,
                        std::span<float> y);

// The double-precision reference: 0 for x <= 0 or NaN, 1 for x >= 1, else std::pow(x, n) with n
// clamped to [0, 10000] (NaN counts as 0). No flush below 2^-24 (that is the methods' rule).
SPECULA_API double reference(double x, double n);

}  // namespace specula::cosn
