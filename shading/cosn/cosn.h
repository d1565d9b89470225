// The cos^n method library: fast approximations of x^n for the specular term, each measured
// against exact pow (docs/design.md "cos^n methods"). The internal interface, in lanes; embedders use
// include/specula/cosn.h, which states the contract every method keeps
// (tests/test_cosn_contract.cpp) and defines MethodInfo, BoundKind and reference().
//
// Use: prepare(method, n) once per material (per exponent), then eval(prepared, x) per eight
// pixels, or eval(prepared, xs, ys) for a whole span of values collected first (faster: the
// method's kernel runs inlined in one loop with its constants in registers, no call per eight).
// `Prepared::bound` is an upper bound of max |eval(x) - x^n| over x in [0, 1] for that exact n,
// certified or estimated as the method's bound_kind says, so the renderer can pick the cheapest
// method a scene cannot tell apart.
//
// n per lane (a material whose n varies per pixel): where method.supports_varying_n(),
// prepare_range(method, n_lo, n_hi) once, then eval(range, x, n) with each lane's own n.
// `PreparedRange::bound` holds over x in [0, 1] and every n in [n_lo, n_hi] (docs/cosn.md says,
// method by method, how it is derived and which methods cannot take n per lane).
#pragma once

#include <cassert>
#include <cstddef>
#include <memory>
#include <new>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "shading/lanes.h"
#include "specula/cosn.h"

namespace specula::cosn {

struct Method;

namespace detail {
template <class T>
void check_constants_type(const Method* method);
}  // namespace detail

// The families of methods; each has one constants type (a struct in its .cpp whose
// `static constexpr Family kFamily` names it) and one kernel.
enum class Family { exact, pow_float, square_multiply, exp2_poly, limit, sg, table, schlick };

// Per-exponent state of one method: the fields every method fills, and the family's typed
// constants in fixed inline storage (no heap). Cheap to copy; lives as long as the material uses
// it.
struct Prepared {
  const Method* method = nullptr;
  float n = 0.0f;      // the exponent after clamping to [0, 10000]
  double bound = 1.0;  // max |eval(x) - x^n| over x in [0, 1] for this n, of kind bound_kind()
  // eval(x) == 0 for every x <= zero_below (always >= 0; 0 where the method states no more than
  // the contract's x <= 0). Methods whose eval is non-decreasing in x (exact, pow-float, the
  // limit family) state the largest such float: where x^n flushes below 2^-24, or limit's clamp
  // to 0. A caller may skip eval for eight lanes at or below it (the shader does) and get the
  // same bits.
  float zero_below = 0.0f;
  // Heap data the family's constants point into (the table family's entries), shared by copies;
  // null for the other families.
  std::shared_ptr<const void> storage;

  inline BoundKind bound_kind() const;

  // The family's constants. T is that family's constants type (checked in debug builds).
  template <class T>
  const T& constants() const {
    check_constants_type<T>();
    return *std::launder(reinterpret_cast<const T*>(constants_));
  }
  template <class T>
  void set_constants(const T& value) {
    check_constants_type<T>();
    ::new (static_cast<void*>(constants_)) T(value);
  }

  static constexpr std::size_t kConstantsSize = 32, kConstantsAlign = 16;

 private:
  template <class T>
  void check_constants_type() const {
    detail::check_constants_type<T>(method);
  }
  alignas(kConstantsAlign) std::byte constants_[kConstantsSize] = {};
};

// State of one method for every exponent in [n_lo, n_hi], for eval with n per lane: the fields
// every method fills and the family's typed constants (as Prepared). Cheap to copy.
struct PreparedRange {
  const Method* method = nullptr;
  // The range after clamping to [0, 10000] (NaN as 0), as float; n_lo <= n_hi. eval clamps each
  // lane's n to it (NaN as n_lo), so the bound below holds for every input.
  float n_lo = 0.0f, n_hi = 0.0f;
  // max |eval(x, n) - x^n| over x in [0, 1] and n in [n_lo, n_hi], of kind bound_kind(): derived
  // for every n at once where the method's bound is certified, the largest per-n bound over
  // sampled n where it is estimated (docs/cosn.md).
  double bound = 1.0;
  // eval(x, n) == 0 for every x <= zero_below and every n in the range (as Prepared::zero_below;
  // 0 where the method states no more than the contract's x <= 0).
  float zero_below = 0.0f;

  inline BoundKind bound_kind() const;

  template <class T>
  const T& constants() const {
    detail::check_constants_type<T>(method);
    return *std::launder(reinterpret_cast<const T*>(constants_));
  }
  template <class T>
  void set_constants(const T& value) {
    detail::check_constants_type<T>(method);
    ::new (static_cast<void*>(constants_)) T(value);
  }

  static constexpr std::size_t kConstantsSize = 32, kConstantsAlign = 16;

 private:
  alignas(kConstantsAlign) std::byte constants_[kConstantsSize] = {};
};

// One method of the library: its public description (name, formula, source, bound kind, cost:
// include/specula/cosn.h) and its entries.
struct Method : MethodInfo {
  Family family;
  // The constants and bound for exponent n (any double: clamped to [0, 10000], NaN as 0).
  Prepared (*prepare_for)(const Method& self, double n);
  // Eight lanes, one call each (p.method must be this method).
  F8 (*eval)(const Prepared& p, F8 x);
  // y[i] = eval(p, x[i]) lane for lane, bit for bit, for i in [0, count); any count (the tail
  // below a multiple of 8 uses masked loads/stores: nothing outside x[0, count) is read, nothing
  // outside y[0, count) is written). x == y (in place) is allowed, other overlap is not. No
  // alignment needed. Thread-safe (reads p only).
  void (*eval_span)(const Prepared& p, const float* x, float* y, std::size_t count);

  // n per lane; all three null where the method cannot take it (docs/cosn.md says why).
  // The state for every n in [n_lo, n_hi] (doubles, clamped to [0, 10000], NaN as 0, n_lo <= n_hi).
  PreparedRange (*prepare_range_for)(const Method& self, double n_lo, double n_hi) = nullptr;
  // Eight lanes, lane i with exponent n[i] (clamped to the range, NaN as n_lo). Where the range
  // holds a float exponent m, a lane with n[i] = m gives Prepared(m)'s eval bits (exp2-poly: for
  // x at or above the per-n short path's threshold; below it both are within the bound).
  F8 (*eval_varying)(const PreparedRange& p, F8 x, F8 n) = nullptr;
  // y[i] = eval_varying(p, x[i], n[i]) for i in [0, count), as eval_span (y may be x or n).
  void (*eval_varying_span)(const PreparedRange& p, const float* x, const float* n, float* y,
                            std::size_t count) = nullptr;

  Prepared prepare(double n) const { return prepare_for(*this, n); }
  bool supports_varying_n() const { return prepare_range_for != nullptr; }
};

inline BoundKind Prepared::bound_kind() const { return method->bound_kind; }
inline BoundKind PreparedRange::bound_kind() const { return method->bound_kind; }

template <class T>
void detail::check_constants_type([[maybe_unused]] const Method* method) {
  static_assert(std::is_trivially_copyable_v<T>, "constants are copied as bytes");
  static_assert(sizeof(T) <= Prepared::kConstantsSize, "raise Prepared::kConstantsSize");
  static_assert(alignof(T) <= Prepared::kConstantsAlign, "raise Prepared::kConstantsAlign");
  static_assert(Prepared::kConstantsSize == PreparedRange::kConstantsSize &&
                Prepared::kConstantsAlign == PreparedRange::kConstantsAlign);
  assert(method && method->family == T::kFamily && "constants of another family");
}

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

// The state of method m for every n in [n_lo, n_hi] (clamped to [0, 10000], NaN as 0; given in
// either order). Throws std::invalid_argument when !m.supports_varying_n().
PreparedRange prepare_range(const Method& m, double n_lo, double n_hi);
// Lane i: cosn(x[i], n[i]) by the range's method (n clamped to the range).
inline F8 eval(const PreparedRange& p, F8 x, F8 n) { return p.method->eval_varying(p, x, n); }
// y[i] = cosn(x[i], n[i]) for every i; x, n, y of one size (else std::invalid_argument, nothing
// written); y may be x or n.
void eval(const PreparedRange& p, std::span<const float> x, std::span<const float> n,
          std::span<float> y);

}  // namespace specula::cosn
