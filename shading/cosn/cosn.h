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
  void check_constants_type() const;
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

  Prepared prepare(double n) const { return prepare_for(*this, n); }
};

inline BoundKind Prepared::bound_kind() const { return method->bound_kind; }

template <class T>
void Prepared::check_constants_type() const {
  static_assert(std::is_trivially_copyable_v<T>, "constants are copied as bytes");
  static_assert(sizeof(T) <= kConstantsSize, "raise Prepared::kConstantsSize");
  static_assert(alignof(T) <= kConstantsAlign, "raise Prepared::kConstantsAlign");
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

}  // namespace specula::cosn
