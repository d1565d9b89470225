// Eight-wide lane types, portable scalar implementation: the same API and, lane for lane, the
// same results as lanes_avx2.h (see the rules at the top of that file), written as loops over
// arrays so that it builds on any C++20 compiler. rcp_nr and rsqrt_nr here are exact divisions,
// so they differ from the AVX2 estimate by up to a few ulp (tested bound: 4 ulp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#if defined(__SSE__) || defined(_M_X64)
#include <xmmintrin.h>  // MXCSR only, for ScopedFlushDenormals
#define SPECULA_LANES_HAVE_MXCSR 1
#endif

namespace specula {

struct F8 {
  float v[8];
  F8() = default;
  F8(float x) {
    for (float& e : v) e = x;
  }
  static F8 zero() { return F8(0.0f); }
  static F8 step() {
    F8 r;
    for (int i = 0; i < 8; ++i) r.v[i] = static_cast<float>(i);
    return r;
  }
  static F8 load(const float* p) { return loadu(p); }
  static F8 loadu(const float* p) {
    F8 r;
    std::memcpy(r.v, p, sizeof r.v);
    return r;
  }
  void store(float* p) const { storeu(p); }
  void storeu(float* p) const { std::memcpy(p, v, sizeof v); }
  float operator[](int i) const { return v[i]; }
};

struct I8 {
  int32_t v[8];
  I8() = default;
  I8(int32_t x) {
    for (int32_t& e : v) e = x;
  }
  static I8 zero() { return I8(0); }
  static I8 step() {
    I8 r;
    for (int i = 0; i < 8; ++i) r.v[i] = i;
    return r;
  }
  static I8 load(const int32_t* p) { return loadu(p); }
  static I8 loadu(const int32_t* p) {
    I8 r;
    std::memcpy(r.v, p, sizeof r.v);
    return r;
  }
  void store(int32_t* p) const { storeu(p); }
  void storeu(int32_t* p) const { std::memcpy(p, v, sizeof v); }
  int32_t operator[](int i) const { return v[i]; }
};

struct M8 {
  bool v[8];
  M8() = default;
  explicit M8(bool b) {
    for (bool& e : v) e = b;
  }
  static M8 from_bits(unsigned bits) {
    M8 r;
    for (int i = 0; i < 8; ++i) r.v[i] = (bits >> i) & 1u;
    return r;
  }
  static M8 first(int count) {
    M8 r;
    for (int i = 0; i < 8; ++i) r.v[i] = i < count;
    return r;
  }
  unsigned bits() const {
    unsigned b = 0;
    for (int i = 0; i < 8; ++i) b |= static_cast<unsigned>(v[i]) << i;
    return b;
  }
  bool operator[](int i) const { return v[i]; }
};

namespace lanes_detail {
template <class R, class A, class Op>
inline R map1(const A& a, Op op) {
  R r;
  for (int i = 0; i < 8; ++i) r.v[i] = op(a.v[i]);
  return r;
}
template <class R, class A, class B, class Op>
inline R map2(const A& a, const B& b, Op op) {
  R r;
  for (int i = 0; i < 8; ++i) r.v[i] = op(a.v[i], b.v[i]);
  return r;
}
// x86 cvt semantics: NaN or out of int32 range gives INT32_MIN.
inline int32_t to_int32_or_min(double t) {
  if (!(t >= -2147483648.0 && t < 2147483648.0)) return std::numeric_limits<int32_t>::min();
  return static_cast<int32_t>(t);
}
inline float bits_to_float(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
inline uint32_t float_to_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
}  // namespace lanes_detail

// ---- M8 ----
inline M8 operator&(M8 a, M8 b) { return lanes_detail::map2<M8>(a, b, [](bool x, bool y) { return x && y; }); }
inline M8 operator|(M8 a, M8 b) { return lanes_detail::map2<M8>(a, b, [](bool x, bool y) { return x || y; }); }
inline M8 operator^(M8 a, M8 b) { return lanes_detail::map2<M8>(a, b, [](bool x, bool y) { return x != y; }); }
inline M8 operator!(M8 a) { return lanes_detail::map1<M8>(a, [](bool x) { return !x; }); }
inline M8 andnot(M8 a, M8 b) { return a & !b; }
inline M8& operator&=(M8& a, M8 b) { return a = a & b; }
inline M8& operator|=(M8& a, M8 b) { return a = a | b; }
inline bool any(M8 m) { return m.bits() != 0; }
inline bool all(M8 m) { return m.bits() == 0xff; }
inline bool none(M8 m) { return m.bits() == 0; }
inline int count(M8 m) { return __builtin_popcount(m.bits()); }

// ---- F8 arithmetic ----
inline F8 operator+(F8 a, F8 b) { return lanes_detail::map2<F8>(a, b, [](float x, float y) { return x + y; }); }
inline F8 operator-(F8 a, F8 b) { return lanes_detail::map2<F8>(a, b, [](float x, float y) { return x - y; }); }
inline F8 operator*(F8 a, F8 b) { return lanes_detail::map2<F8>(a, b, [](float x, float y) { return x * y; }); }
inline F8 operator/(F8 a, F8 b) { return lanes_detail::map2<F8>(a, b, [](float x, float y) { return x / y; }); }
inline F8 operator-(F8 a) {
  return lanes_detail::map1<F8>(a, [](float x) {
    return lanes_detail::bits_to_float(lanes_detail::float_to_bits(x) ^ 0x80000000u);
  });
}
inline F8& operator+=(F8& a, F8 b) { return a = a + b; }
inline F8& operator-=(F8& a, F8 b) { return a = a - b; }
inline F8& operator*=(F8& a, F8 b) { return a = a * b; }
inline F8& operator/=(F8& a, F8 b) { return a = a / b; }
inline F8 fma(F8 a, F8 b, F8 c) {
  F8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = std::fma(a.v[i], b.v[i], c.v[i]);
  return r;
}
inline F8 fms(F8 a, F8 b, F8 c) { return fma(a, b, -c); }
inline F8 fnma(F8 a, F8 b, F8 c) { return fma(-a, b, c); }
inline F8 min(F8 a, F8 b) { return lanes_detail::map2<F8>(a, b, [](float x, float y) { return x < y ? x : y; }); }
inline F8 max(F8 a, F8 b) { return lanes_detail::map2<F8>(a, b, [](float x, float y) { return x > y ? x : y; }); }
inline F8 abs(F8 a) {
  return lanes_detail::map1<F8>(a, [](float x) {
    return lanes_detail::bits_to_float(lanes_detail::float_to_bits(x) & 0x7fffffffu);
  });
}
inline F8 sqrt(F8 a) { return lanes_detail::map1<F8>(a, [](float x) { return std::sqrt(x); }); }
inline F8 floor(F8 a) { return lanes_detail::map1<F8>(a, [](float x) { return std::floor(x); }); }
inline F8 ceil(F8 a) { return lanes_detail::map1<F8>(a, [](float x) { return std::ceil(x); }); }
inline F8 trunc(F8 a) { return lanes_detail::map1<F8>(a, [](float x) { return std::trunc(x); }); }
inline F8 round(F8 a) { return lanes_detail::map1<F8>(a, [](float x) { return std::nearbyint(x); }); }
inline F8 rcp_nr(F8 a) { return lanes_detail::map1<F8>(a, [](float x) { return 1.0f / x; }); }
inline F8 rsqrt_nr(F8 a) { return lanes_detail::map1<F8>(a, [](float x) { return 1.0f / std::sqrt(x); }); }

// ---- F8 comparisons ----
inline M8 operator<(F8 a, F8 b) { return lanes_detail::map2<M8>(a, b, [](float x, float y) { return x < y; }); }
inline M8 operator<=(F8 a, F8 b) { return lanes_detail::map2<M8>(a, b, [](float x, float y) { return x <= y; }); }
inline M8 operator>(F8 a, F8 b) { return lanes_detail::map2<M8>(a, b, [](float x, float y) { return x > y; }); }
inline M8 operator>=(F8 a, F8 b) { return lanes_detail::map2<M8>(a, b, [](float x, float y) { return x >= y; }); }
inline M8 operator==(F8 a, F8 b) { return lanes_detail::map2<M8>(a, b, [](float x, float y) { return x == y; }); }
inline M8 operator!=(F8 a, F8 b) { return lanes_detail::map2<M8>(a, b, [](float x, float y) { return x != y; }); }
inline M8 is_nan(F8 a) { return lanes_detail::map1<M8>(a, [](float x) { return x != x; }); }
inline M8 is_finite(F8 a) { return lanes_detail::map1<M8>(a, [](float x) { return std::isfinite(x); }); }

inline F8 select(M8 m, F8 a, F8 b) {
  F8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] ? a.v[i] : b.v[i];
  return r;
}
inline F8 mask_to_zero(M8 m, F8 a) { return select(m, a, F8(0.0f)); }
// a where lane m is negative, else b.
inline F8 select_negative(I8 m, F8 a, F8 b) {
  F8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] < 0 ? a.v[i] : b.v[i];
  return r;
}

// ---- masked memory and gathers ----
inline F8 load_masked(const float* p, M8 m) {
  F8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] ? p[i] : 0.0f;
  return r;
}
inline void store_masked(float* p, M8 m, F8 a) {
  for (int i = 0; i < 8; ++i)
    if (m.v[i]) p[i] = a.v[i];
}
inline F8 gather(const float* base, I8 idx) {
  F8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = base[idx.v[i]];
  return r;
}
inline F8 gather_masked(const float* base, I8 idx, M8 m, F8 otherwise) {
  F8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] ? base[idx.v[i]] : otherwise.v[i];
  return r;
}

// Lane i of the result is lane idx[i] & 7 of a (as the AVX2 permutevar8x32).
inline F8 permute(F8 a, I8 idx) {
  F8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = a.v[idx.v[i] & 7];
  return r;
}
inline I8 permute(I8 a, I8 idx) {
  I8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = a.v[idx.v[i] & 7];
  return r;
}

// Transposes eight rows of eight lanes in place: afterwards m[i][j] is what m[j][i] was.
inline void transpose8(F8 m[8]) {
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j) std::swap(m[i].v[j], m[j].v[i]);
}

// Records of four 32-bit fields (vec4-like structs), eight at a time: out[f] lane k = field f of
// record k. load_records4 reads records p[0..7] in a row, gather_records4 record idx[k] of base
// (idx >= 0); store_records4 is the inverse of load_records4 (record k = in[0..3] lane k).
// stride: floats from one record to the next (4: packed; 3: the first four floats of 3-float
// records, reading one float past each).
inline void gather_records4(const float* base, I8 idx, F8 out[4], std::ptrdiff_t stride = 4) {
  for (int k = 0; k < 8; ++k)
    for (int f = 0; f < 4; ++f) out[f].v[k] = base[stride * static_cast<std::ptrdiff_t>(idx.v[k]) + f];
}
inline void load_records4(const float* p, F8 out[4]) {
  for (int k = 0; k < 8; ++k)
    for (int f = 0; f < 4; ++f) out[f].v[k] = p[4 * k + f];
}
inline void store_records4(float* p, const F8 in[4]) {
  for (int k = 0; k < 8; ++k)
    for (int f = 0; f < 4; ++f) p[4 * k + f] = in[f].v[k];
}

// ---- horizontal (same association order as the AVX2 version) ----
inline F8 add_adjacent_pairs(F8 a, F8 b) {
  F8 r;
  for (int i = 0; i < 4; ++i) r.v[i] = a.v[2 * i] + a.v[2 * i + 1], r.v[i + 4] = b.v[2 * i] + b.v[2 * i + 1];
  return r;
}
inline float reduce_add(F8 a) {
  const float* v = a.v;
  return ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
}
inline float reduce_max(F8 a) {
  auto mx = [](float x, float y) { return x > y ? x : y; };
  const float* v = a.v;
  return mx(mx(mx(v[0], v[4]), mx(v[2], v[6])), mx(mx(v[1], v[5]), mx(v[3], v[7])));
}

// ---- I8 (wrapping arithmetic, computed in uint32 to avoid signed overflow UB) ----
namespace lanes_detail {
inline int32_t wrap(uint32_t u) { return static_cast<int32_t>(u); }
}  // namespace lanes_detail
inline I8 operator+(I8 a, I8 b) {
  return lanes_detail::map2<I8>(a, b, [](int32_t x, int32_t y) {
    return lanes_detail::wrap(static_cast<uint32_t>(x) + static_cast<uint32_t>(y));
  });
}
inline I8 operator-(I8 a, I8 b) {
  return lanes_detail::map2<I8>(a, b, [](int32_t x, int32_t y) {
    return lanes_detail::wrap(static_cast<uint32_t>(x) - static_cast<uint32_t>(y));
  });
}
inline I8 operator*(I8 a, I8 b) {
  return lanes_detail::map2<I8>(a, b, [](int32_t x, int32_t y) {
    return lanes_detail::wrap(static_cast<uint32_t>(x) * static_cast<uint32_t>(y));
  });
}
inline I8 operator-(I8 a) { return I8::zero() - a; }
inline I8 operator&(I8 a, I8 b) { return lanes_detail::map2<I8>(a, b, [](int32_t x, int32_t y) { return x & y; }); }
inline I8 operator|(I8 a, I8 b) { return lanes_detail::map2<I8>(a, b, [](int32_t x, int32_t y) { return x | y; }); }
inline I8 operator^(I8 a, I8 b) { return lanes_detail::map2<I8>(a, b, [](int32_t x, int32_t y) { return x ^ y; }); }
inline I8 operator~(I8 a) { return lanes_detail::map1<I8>(a, [](int32_t x) { return ~x; }); }
inline I8& operator+=(I8& a, I8 b) { return a = a + b; }
inline I8& operator-=(I8& a, I8 b) { return a = a - b; }
inline I8 operator<<(I8 a, int n) {
  return lanes_detail::map1<I8>(a, [n](int32_t x) { return lanes_detail::wrap(static_cast<uint32_t>(x) << n); });
}
inline I8 operator>>(I8 a, int n) { return lanes_detail::map1<I8>(a, [n](int32_t x) { return x >> n; }); }
inline I8 srl(I8 a, int n) {
  return lanes_detail::map1<I8>(a, [n](int32_t x) { return lanes_detail::wrap(static_cast<uint32_t>(x) >> n); });
}
inline I8 sll(I8 a, I8 n) {
  return lanes_detail::map2<I8>(a, n, [](int32_t x, int32_t s) {
    return (s < 0 || s > 31) ? 0 : lanes_detail::wrap(static_cast<uint32_t>(x) << s);
  });
}
inline I8 srl(I8 a, I8 n) {
  return lanes_detail::map2<I8>(a, n, [](int32_t x, int32_t s) {
    return (s < 0 || s > 31) ? 0 : lanes_detail::wrap(static_cast<uint32_t>(x) >> s);
  });
}
inline I8 sra(I8 a, I8 n) {
  return lanes_detail::map2<I8>(a, n, [](int32_t x, int32_t s) {
    return (s < 0 || s > 31) ? (x < 0 ? -1 : 0) : (x >> s);
  });
}
inline M8 operator==(I8 a, I8 b) { return lanes_detail::map2<M8>(a, b, [](int32_t x, int32_t y) { return x == y; }); }
inline M8 operator!=(I8 a, I8 b) { return !(a == b); }
inline M8 operator>(I8 a, I8 b) { return lanes_detail::map2<M8>(a, b, [](int32_t x, int32_t y) { return x > y; }); }
inline M8 operator<(I8 a, I8 b) { return b > a; }
inline M8 operator>=(I8 a, I8 b) { return !(b > a); }
inline M8 operator<=(I8 a, I8 b) { return !(a > b); }
inline I8 min(I8 a, I8 b) { return lanes_detail::map2<I8>(a, b, [](int32_t x, int32_t y) { return x < y ? x : y; }); }
inline I8 max(I8 a, I8 b) { return lanes_detail::map2<I8>(a, b, [](int32_t x, int32_t y) { return x > y ? x : y; }); }
inline I8 abs(I8 a) {
  return lanes_detail::map1<I8>(a, [](int32_t x) {
    return x < 0 ? lanes_detail::wrap(0u - static_cast<uint32_t>(x)) : x;
  });
}
inline I8 select(M8 m, I8 a, I8 b) {
  I8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] ? a.v[i] : b.v[i];
  return r;
}
inline I8 gather(const int32_t* base, I8 idx) {
  I8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = base[idx.v[i]];
  return r;
}
inline I8 gather_masked(const int32_t* base, I8 idx, M8 m, I8 otherwise) {
  I8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] ? base[idx.v[i]] : otherwise.v[i];
  return r;
}
// Records of three int32 fields (e.g. a triangle's vertex indices), eight at a time:
// out[j] lane k = p[3k + j].
inline void load_records3(const int32_t* p, I8 out[3]) {
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 3; ++j) out[j].v[k] = p[3 * k + j];
}
inline I8 load_masked(const int32_t* p, M8 m) {
  I8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] ? p[i] : 0;
  return r;
}
inline void store_masked(int32_t* p, M8 m, I8 a) {
  for (int i = 0; i < 8; ++i)
    if (m.v[i]) p[i] = a.v[i];
}
inline I8 to_i8(M8 m) { return lanes_detail::map1<I8>(m, [](bool x) { return x ? -1 : 0; }); }
inline M8 to_m8(I8 nonzero) { return !(nonzero == I8::zero()); }

// ---- conversions and bit casts ----
inline I8 as_int(F8 a) {
  return lanes_detail::map1<I8>(a, [](float x) { return static_cast<int32_t>(lanes_detail::float_to_bits(x)); });
}
inline F8 as_float(I8 a) {
  return lanes_detail::map1<F8>(a, [](int32_t x) { return lanes_detail::bits_to_float(static_cast<uint32_t>(x)); });
}
inline F8 to_float(I8 a) { return lanes_detail::map1<F8>(a, [](int32_t x) { return static_cast<float>(x); }); }
inline I8 to_int(F8 a) {
  return lanes_detail::map1<I8>(a, [](float x) { return lanes_detail::to_int32_or_min(std::trunc(x)); });
}
inline I8 to_int_nearest(F8 a) {
  return lanes_detail::map1<I8>(a, [](float x) { return lanes_detail::to_int32_or_min(std::nearbyint(x)); });
}

// ---- D8 ----
struct D8 {
  double v[8];
  D8() = default;
  D8(double x) {
    for (double& e : v) e = x;
  }
  explicit D8(I8 a) {
    for (int i = 0; i < 8; ++i) v[i] = a.v[i];
  }
  explicit D8(F8 a) {
    for (int i = 0; i < 8; ++i) v[i] = a.v[i];
  }
  static D8 loadu(const double* p) {
    D8 r;
    std::memcpy(r.v, p, sizeof r.v);
    return r;
  }
  void storeu(double* p) const { std::memcpy(p, v, sizeof v); }
  double operator[](int i) const { return v[i]; }
};
inline D8 operator+(D8 a, D8 b) { return lanes_detail::map2<D8>(a, b, [](double x, double y) { return x + y; }); }
inline D8 operator-(D8 a, D8 b) { return lanes_detail::map2<D8>(a, b, [](double x, double y) { return x - y; }); }
inline D8 operator*(D8 a, D8 b) { return lanes_detail::map2<D8>(a, b, [](double x, double y) { return x * y; }); }
inline D8 operator/(D8 a, D8 b) { return lanes_detail::map2<D8>(a, b, [](double x, double y) { return x / y; }); }
inline D8 operator-(D8 a) { return D8(0.0) - a; }
inline D8 fma(D8 a, D8 b, D8 c) {
  D8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = std::fma(a.v[i], b.v[i], c.v[i]);
  return r;
}
inline D8 min(D8 a, D8 b) { return lanes_detail::map2<D8>(a, b, [](double x, double y) { return x < y ? x : y; }); }
inline D8 max(D8 a, D8 b) { return lanes_detail::map2<D8>(a, b, [](double x, double y) { return x > y ? x : y; }); }
inline D8 floor(D8 a) { return lanes_detail::map1<D8>(a, [](double x) { return std::floor(x); }); }
inline D8 ceil(D8 a) { return lanes_detail::map1<D8>(a, [](double x) { return std::ceil(x); }); }
inline M8 operator<(D8 a, D8 b) { return lanes_detail::map2<M8>(a, b, [](double x, double y) { return x < y; }); }
inline M8 operator<=(D8 a, D8 b) { return lanes_detail::map2<M8>(a, b, [](double x, double y) { return x <= y; }); }
inline M8 operator>(D8 a, D8 b) { return b < a; }
inline M8 operator>=(D8 a, D8 b) { return b <= a; }
inline M8 operator==(D8 a, D8 b) { return lanes_detail::map2<M8>(a, b, [](double x, double y) { return x == y; }); }
inline D8 select(M8 m, D8 a, D8 b) {
  D8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] ? a.v[i] : b.v[i];
  return r;
}
inline I8 to_int(D8 a) {
  return lanes_detail::map1<I8>(a, [](double x) { return lanes_detail::to_int32_or_min(std::trunc(x)); });
}
inline F8 to_float(D8 a) { return lanes_detail::map1<F8>(a, [](double x) { return static_cast<float>(x); }); }

// ---- floating-point mode ----
class ScopedFlushDenormals {
 public:
  explicit ScopedFlushDenormals(bool enable = true) {
#if SPECULA_LANES_HAVE_MXCSR
    saved_ = _mm_getcsr();
    _mm_setcsr(enable ? (saved_ | 0x8040u) : (saved_ & ~0x8040u));
#else
    (void)enable;  // no portable FTZ control: IEEE mode
#endif
  }
  ~ScopedFlushDenormals() {
#if SPECULA_LANES_HAVE_MXCSR
    _mm_setcsr(saved_);
#endif
  }
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

 private:
  unsigned saved_ = 0;
};

inline constexpr const char* kLaneIsa = "scalar";

}  // namespace specula
