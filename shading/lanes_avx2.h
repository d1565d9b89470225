// Eight-wide lane types over AVX2 + FMA: F8 (float), I8 (int32), M8 (lane mask), D8 (double).
//
// This header and lanes_scalar.h are the only places in specula with intrinsics. Both define the
// same API with the same results bit for bit, except rcp_nr/rsqrt_nr (see there). Style after
// Embree's vfloat8/vint8/vboolf8: thin value types, free functions, named constants.
//
// Rules every implementation follows (tested on both, tests/test_lanes.cpp):
//  - min(a, b) = a < b ? a : b and max(a, b) = a > b ? a : b, lane by lane. So when either input
//    is NaN, the result is b (x86 MINPS semantics). Pass the value you want on NaN as b.
//  - Comparisons are IEEE ordered (false on NaN), except != which is true on NaN.
//  - to_int truncates toward zero, to_int_nearest rounds half to even; out-of-range or NaN
//    gives INT32_MIN (0x80000000) in both implementations.
//  - rcp_nr / rsqrt_nr: hardware estimate + one Newton step, about 23 bits; NOT bit-identical
//    across CPU vendors, so never on a path that reaches pixels (docs/design.md determinism rule).
#pragma once

#if !defined(__AVX2__) || !defined(__FMA__)
#error "lanes_avx2.h needs -mavx2 -mfma; configure with SPECULA_SIMD=scalar for other CPUs"
#endif

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

namespace specula {

struct M8;
struct I8;

// Eight float lanes.
struct F8 {
  __m256 v;
  F8() = default;
  F8(__m256 x) : v(x) {}
  F8(float x) : v(_mm256_set1_ps(x)) {}
  static F8 zero() { return _mm256_setzero_ps(); }
  // 0, 1, ..., 7
  static F8 step() { return _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7); }
  static F8 load(const float* p) { return _mm256_load_ps(p); }  // p 32-byte aligned
  static F8 loadu(const float* p) { return _mm256_loadu_ps(p); }
  void store(float* p) const { _mm256_store_ps(p, v); }
  void storeu(float* p) const { _mm256_storeu_ps(p, v); }
  float operator[](int i) const {
    alignas(32) float t[8];
    store(t);
    return t[i];
  }
};

// Eight int32 lanes.
struct I8 {
  __m256i v;
  I8() = default;
  I8(__m256i x) : v(x) {}
  I8(int32_t x) : v(_mm256_set1_epi32(x)) {}
  static I8 zero() { return _mm256_setzero_si256(); }
  static I8 step() { return _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7); }
  static I8 load(const int32_t* p) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(p)); }
  static I8 loadu(const int32_t* p) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
  }
  void store(int32_t* p) const { _mm256_store_si256(reinterpret_cast<__m256i*>(p), v); }
  void storeu(int32_t* p) const { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v); }
  int32_t operator[](int i) const {
    alignas(32) int32_t t[8];
    store(t);
    return t[i];
  }
};

// Eight lane masks: each lane all ones (true) or all zeros (false), held in a float register.
struct M8 {
  __m256 v;
  M8() = default;
  M8(__m256 x) : v(x) {}
  explicit M8(bool b) : v(_mm256_castsi256_ps(_mm256_set1_epi32(b ? -1 : 0))) {}
  // Lane i is true when bit i of `bits` is set.
  static M8 from_bits(unsigned bits) {
    const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    const __m256i b = _mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits)), lane_bit);
    return _mm256_castsi256_ps(_mm256_cmpeq_epi32(b, lane_bit));
  }
  // Lanes [0, count) true, the rest false; count is clamped to [0, 8].
  static M8 first(int count) {
    return _mm256_castsi256_ps(
        _mm256_cmpgt_epi32(_mm256_set1_epi32(count), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)));
  }
  // Bit i set when lane i is true.
  unsigned bits() const { return static_cast<unsigned>(_mm256_movemask_ps(v)); }
  bool operator[](int i) const { return (bits() >> i) & 1u; }
};

// ---- M8 ----
inline M8 operator&(M8 a, M8 b) { return _mm256_and_ps(a.v, b.v); }
inline M8 operator|(M8 a, M8 b) { return _mm256_or_ps(a.v, b.v); }
inline M8 operator^(M8 a, M8 b) { return _mm256_xor_ps(a.v, b.v); }
inline M8 operator!(M8 a) { return _mm256_xor_ps(a.v, _mm256_castsi256_ps(_mm256_set1_epi32(-1))); }
// a & !b
inline M8 andnot(M8 a, M8 b) { return _mm256_andnot_ps(b.v, a.v); }
inline M8& operator&=(M8& a, M8 b) { return a = a & b; }
inline M8& operator|=(M8& a, M8 b) { return a = a | b; }
inline bool any(M8 m) { return _mm256_movemask_ps(m.v) != 0; }
inline bool all(M8 m) { return _mm256_movemask_ps(m.v) == 0xff; }
inline bool none(M8 m) { return _mm256_movemask_ps(m.v) == 0; }
inline int count(M8 m) { return __builtin_popcount(static_cast<unsigned>(_mm256_movemask_ps(m.v))); }

// ---- F8 arithmetic ----
inline F8 operator+(F8 a, F8 b) { return _mm256_add_ps(a.v, b.v); }
inline F8 operator-(F8 a, F8 b) { return _mm256_sub_ps(a.v, b.v); }
inline F8 operator*(F8 a, F8 b) { return _mm256_mul_ps(a.v, b.v); }
inline F8 operator/(F8 a, F8 b) { return _mm256_div_ps(a.v, b.v); }
inline F8 operator-(F8 a) { return _mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f)); }
inline F8& operator+=(F8& a, F8 b) { return a = a + b; }
inline F8& operator-=(F8& a, F8 b) { return a = a - b; }
inline F8& operator*=(F8& a, F8 b) { return a = a * b; }
inline F8& operator/=(F8& a, F8 b) { return a = a / b; }
// a*b + c, a*b - c, -(a*b) + c, each rounded once.
inline F8 fma(F8 a, F8 b, F8 c) { return _mm256_fmadd_ps(a.v, b.v, c.v); }
inline F8 fms(F8 a, F8 b, F8 c) { return _mm256_fmsub_ps(a.v, b.v, c.v); }
inline F8 fnma(F8 a, F8 b, F8 c) { return _mm256_fnmadd_ps(a.v, b.v, c.v); }
inline F8 min(F8 a, F8 b) { return _mm256_min_ps(a.v, b.v); }
inline F8 max(F8 a, F8 b) { return _mm256_max_ps(a.v, b.v); }
inline F8 abs(F8 a) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v); }
inline F8 sqrt(F8 a) { return _mm256_sqrt_ps(a.v); }
inline F8 floor(F8 a) { return _mm256_round_ps(a.v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }
inline F8 ceil(F8 a) { return _mm256_round_ps(a.v, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC); }
inline F8 trunc(F8 a) { return _mm256_round_ps(a.v, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC); }
// Round half to even.
inline F8 round(F8 a) { return _mm256_round_ps(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
// 1/a and 1/sqrt(a): estimate refined by one Newton-Raphson step (~23 bits). Vendor-dependent:
// not for pixel paths.
inline F8 rcp_nr(F8 a) {
  const __m256 r = _mm256_rcp_ps(a.v);
  // r' = r * (2 - a*r)
  return _mm256_mul_ps(r, _mm256_fnmadd_ps(a.v, r, _mm256_set1_ps(2.0f)));
}
inline F8 rsqrt_nr(F8 a) {
  const __m256 r = _mm256_rsqrt_ps(a.v);
  // r' = r * (1.5 - 0.5*a*r*r)
  const __m256 h = _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(0.5f), a.v), _mm256_mul_ps(r, r));
  return _mm256_mul_ps(r, _mm256_sub_ps(_mm256_set1_ps(1.5f), h));
}

// ---- F8 comparisons ----
inline M8 operator<(F8 a, F8 b) { return _mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ); }
inline M8 operator<=(F8 a, F8 b) { return _mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ); }
inline M8 operator>(F8 a, F8 b) { return _mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ); }
inline M8 operator>=(F8 a, F8 b) { return _mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ); }
inline M8 operator==(F8 a, F8 b) { return _mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ); }
inline M8 operator!=(F8 a, F8 b) { return _mm256_cmp_ps(a.v, b.v, _CMP_NEQ_UQ); }
inline M8 is_nan(F8 a) { return _mm256_cmp_ps(a.v, a.v, _CMP_UNORD_Q); }
// Finite: not NaN and not +-inf.
inline M8 is_finite(F8 a) {
  return _mm256_cmp_ps(abs(a).v, _mm256_set1_ps(3.40282347e38f), _CMP_LE_OQ);
}

// m ? a : b, lane by lane.
inline F8 select(M8 m, F8 a, F8 b) { return _mm256_blendv_ps(b.v, a.v, m.v); }
// a where m, else 0.
inline F8 mask_to_zero(M8 m, F8 a) { return _mm256_and_ps(m.v, a.v); }
// a where lane m is negative, else b: the blend reads m's sign bits as they are (no compare
// first, for an I8 whose sign is the condition).
inline F8 select_negative(I8 m, F8 a, F8 b) { return _mm256_blendv_ps(b.v, a.v, _mm256_castsi256_ps(m.v)); }

// ---- masked memory and gathers ----
// Lanes outside m read as 0 and touch no memory.
inline F8 load_masked(const float* p, M8 m) {
  return _mm256_maskload_ps(p, _mm256_castps_si256(m.v));
}
// Only lanes in m are written.
inline void store_masked(float* p, M8 m, F8 a) {
  _mm256_maskstore_ps(p, _mm256_castps_si256(m.v), a.v);
}
// base[idx[i]] for each lane.
inline F8 gather(const float* base, I8 idx) { return _mm256_i32gather_ps(base, idx.v, 4); }
// base[idx[i]] where m, else `otherwise`; lanes outside m touch no memory.
inline F8 gather_masked(const float* base, I8 idx, M8 m, F8 otherwise) {
  return _mm256_mask_i32gather_ps(otherwise.v, base, idx.v, m.v, 4);
}

// Lane i of the result is lane idx[i] of a (idx in 0..7, as _mm256_permutevar8x32: bits above the
// low three are ignored). With a table of indices it packs or unpacks the lanes of a mask.
inline F8 permute(F8 a, I8 idx) { return _mm256_permutevar8x32_ps(a.v, idx.v); }
inline I8 permute(I8 a, I8 idx) { return _mm256_permutevar8x32_epi32(a.v, idx.v); }

// Transposes eight rows of eight lanes in place: afterwards m[i][j] is what m[j][i] was. Turns
// eight per-lane records (one load each) into eight lanes per field, where gathers would
// otherwise fetch one field at a time.
inline void transpose8(F8 m[8]) {
  __m256 t[8], u[8];
  for (int i = 0; i < 8; i += 2) {
    t[i] = _mm256_unpacklo_ps(m[i].v, m[i + 1].v);      // a0 b0 a1 b1 | a4 b4 a5 b5
    t[i + 1] = _mm256_unpackhi_ps(m[i].v, m[i + 1].v);  // a2 b2 a3 b3 | a6 b6 a7 b7
  }
  for (int i = 0; i < 8; i += 4) {
    for (int j = 0; j < 2; ++j) {
      u[i + j] = _mm256_shuffle_ps(t[i + j], t[i + j + 2], _MM_SHUFFLE(1, 0, 1, 0));
      u[i + j + 2] = _mm256_shuffle_ps(t[i + j], t[i + j + 2], _MM_SHUFFLE(3, 2, 3, 2));
    }
  }
  // u[0]: col 0|4 of rows 0-3, u[2]: col 1|5, u[1]: col 2|6, u[3]: col 3|7; u[4..7] rows 4-7.
  const int col_of[4] = {0, 2, 1, 3};
  for (int c = 0; c < 4; ++c) {
    m[c].v = _mm256_permute2f128_ps(u[col_of[c]], u[col_of[c] + 4], 0x20);
    m[c + 4].v = _mm256_permute2f128_ps(u[col_of[c]], u[col_of[c] + 4], 0x31);
  }
}

// ---- horizontal ----
// Records of four 32-bit fields (vec4-like structs), eight at a time: out[f] lane k = field f of
// record k. load_records4 reads records p[0..7] in a row, gather_records4 record idx[k] of base
// (idx >= 0); store_records4 is the inverse of load_records4 (record k = in[0..3] lane k).
namespace lanes_detail {
// r_i = record i | record i + 4 (i = 0..3) to fields.
inline void records4_to_fields(__m256 r0, __m256 r1, __m256 r2, __m256 r3, F8 out[4]) {
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);  // x0 x1 y0 y1, z0 z1 w0 w1
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  out[0].v = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  out[1].v = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  out[2].v = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
  out[3].v = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
}
inline __m256 two_records(const float* a, const float* b) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(a)), _mm_loadu_ps(b), 1);
}
}  // namespace lanes_detail
inline void load_records4(const float* p, F8 out[4]) {
  using lanes_detail::two_records;
  lanes_detail::records4_to_fields(two_records(p, p + 16), two_records(p + 4, p + 20),
                                   two_records(p + 8, p + 24), two_records(p + 12, p + 28), out);
}
// stride: floats from one record to the next (4: packed; 3: the first four floats of 3-float
// records, reading one float past each).
inline void gather_records4(const float* base, I8 idx, F8 out[4], std::ptrdiff_t stride = 4) {
  using lanes_detail::two_records;
  alignas(32) int32_t i[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(i), idx.v);
  auto at = [&](int k) { return base + stride * static_cast<std::ptrdiff_t>(i[k]); };
  lanes_detail::records4_to_fields(two_records(at(0), at(4)), two_records(at(1), at(5)),
                                   two_records(at(2), at(6)), two_records(at(3), at(7)), out);
}
inline void store_records4(float* p, const F8 in[4]) {
  const __m256 t0 = _mm256_unpacklo_ps(in[0].v, in[1].v), t1 = _mm256_unpackhi_ps(in[0].v, in[1].v);
  const __m256 t2 = _mm256_unpacklo_ps(in[2].v, in[3].v), t3 = _mm256_unpackhi_ps(in[2].v, in[3].v);
  const __m256 r0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));  // record 0 | 4
  const __m256 r1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));  // record 1 | 5
  const __m256 r2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));  // record 2 | 6
  const __m256 r3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));  // record 3 | 7
  _mm256_storeu_ps(p, _mm256_permute2f128_ps(r0, r1, 0x20));
  _mm256_storeu_ps(p + 8, _mm256_permute2f128_ps(r2, r3, 0x20));
  _mm256_storeu_ps(p + 16, _mm256_permute2f128_ps(r0, r1, 0x31));
  _mm256_storeu_ps(p + 24, _mm256_permute2f128_ps(r2, r3, 0x31));
}

// Lane k: element 2k + element 2k + 1 of the sixteen floats a, b (a first).
inline F8 add_adjacent_pairs(F8 a, F8 b) {
  const __m256 h = _mm256_hadd_ps(a.v, b.v);  // a01 a23 b01 b23 | a45 a67 b45 b67
  return _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(h), _MM_SHUFFLE(3, 1, 2, 0)));
}

inline float reduce_add(F8 a) {  // fixed order: ((0+4)+(2+6)) + ((1+5)+(3+7))
  __m128 s = _mm_add_ps(_mm256_castps256_ps128(a.v), _mm256_extractf128_ps(a.v, 1));
  s = _mm_add_ps(s, _mm_movehl_ps(s, s));
  s = _mm_add_ss(s, _mm_shuffle_ps(s, s, 1));
  return _mm_cvtss_f32(s);
}
inline float reduce_max(F8 a) {
  __m128 s = _mm_max_ps(_mm256_castps256_ps128(a.v), _mm256_extractf128_ps(a.v, 1));
  s = _mm_max_ps(s, _mm_movehl_ps(s, s));
  s = _mm_max_ss(s, _mm_shuffle_ps(s, s, 1));
  return _mm_cvtss_f32(s);
}

// ---- I8 ----
inline I8 operator+(I8 a, I8 b) { return _mm256_add_epi32(a.v, b.v); }
inline I8 operator-(I8 a, I8 b) { return _mm256_sub_epi32(a.v, b.v); }
inline I8 operator*(I8 a, I8 b) { return _mm256_mullo_epi32(a.v, b.v); }  // low 32 bits
inline I8 operator-(I8 a) { return _mm256_sub_epi32(_mm256_setzero_si256(), a.v); }
inline I8 operator&(I8 a, I8 b) { return _mm256_and_si256(a.v, b.v); }
inline I8 operator|(I8 a, I8 b) { return _mm256_or_si256(a.v, b.v); }
inline I8 operator^(I8 a, I8 b) { return _mm256_xor_si256(a.v, b.v); }
inline I8 operator~(I8 a) { return _mm256_xor_si256(a.v, _mm256_set1_epi32(-1)); }
inline I8& operator+=(I8& a, I8 b) { return a = a + b; }
inline I8& operator-=(I8& a, I8 b) { return a = a - b; }
// Shift by the same count in every lane; count in [0, 31]. >> is arithmetic, srl is logical.
inline I8 operator<<(I8 a, int n) { return _mm256_slli_epi32(a.v, n); }
inline I8 operator>>(I8 a, int n) { return _mm256_srai_epi32(a.v, n); }
inline I8 srl(I8 a, int n) { return _mm256_srli_epi32(a.v, n); }
// Per-lane shifts; counts outside [0, 31] give 0 (sll, srl) or the sign fill (sra).
inline I8 sll(I8 a, I8 n) { return _mm256_sllv_epi32(a.v, n.v); }
inline I8 srl(I8 a, I8 n) { return _mm256_srlv_epi32(a.v, n.v); }
inline I8 sra(I8 a, I8 n) { return _mm256_srav_epi32(a.v, n.v); }
inline M8 operator==(I8 a, I8 b) { return _mm256_castsi256_ps(_mm256_cmpeq_epi32(a.v, b.v)); }
inline M8 operator!=(I8 a, I8 b) { return !(a == b); }
inline M8 operator>(I8 a, I8 b) { return _mm256_castsi256_ps(_mm256_cmpgt_epi32(a.v, b.v)); }
inline M8 operator<(I8 a, I8 b) { return b > a; }
inline M8 operator>=(I8 a, I8 b) { return !(b > a); }
inline M8 operator<=(I8 a, I8 b) { return !(a > b); }
inline I8 min(I8 a, I8 b) { return _mm256_min_epi32(a.v, b.v); }
inline I8 max(I8 a, I8 b) { return _mm256_max_epi32(a.v, b.v); }
inline I8 abs(I8 a) { return _mm256_abs_epi32(a.v); }
// A byte blend (equal to a lane blend for whole-lane masks): GCC 12 folds two blendv_ps on one
// compare mask, one of them on integer data, into a re-derivation of the mask from its sign bits
// (vpxor + vpcmpgtd per use), which pblendvb avoids.
inline I8 select(M8 m, I8 a, I8 b) { return _mm256_blendv_epi8(b.v, a.v, _mm256_castps_si256(m.v)); }
inline I8 gather(const int32_t* base, I8 idx) {
  return _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), idx.v, 4);
}
inline I8 gather_masked(const int32_t* base, I8 idx, M8 m, I8 otherwise) {
  return _mm256_mask_i32gather_epi32(otherwise.v, reinterpret_cast<const int*>(base), idx.v,
                                     _mm256_castps_si256(m.v), 4);
}
// Records of three int32 fields (e.g. a triangle's vertex indices), eight at a time:
// out[j] lane k = p[3k + j].
inline void load_records3(const int32_t* p, I8 out[3]) {
  const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
  const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 8));
  const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 16));
  // Field j of record k is element 3k + j: lane (3k + j) % 8 of a, b or c. Blend each lane from the
  // vector that holds it, then move lane (3k + j) % 8 to lane k.
  const __m256i f0 = _mm256_blend_epi32(_mm256_blend_epi32(a, b, 0x92), c, 0x24);
  const __m256i f1 = _mm256_blend_epi32(_mm256_blend_epi32(a, b, 0x24), c, 0x49);
  const __m256i f2 = _mm256_blend_epi32(_mm256_blend_epi32(a, b, 0x49), c, 0x92);
  out[0].v = _mm256_permutevar8x32_epi32(f0, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
  out[1].v = _mm256_permutevar8x32_epi32(f1, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6));
  out[2].v = _mm256_permutevar8x32_epi32(f2, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));
}
inline I8 load_masked(const int32_t* p, M8 m) {
  return _mm256_maskload_epi32(reinterpret_cast<const int*>(p), _mm256_castps_si256(m.v));
}
inline void store_masked(int32_t* p, M8 m, I8 a) {
  _mm256_maskstore_epi32(reinterpret_cast<int*>(p), _mm256_castps_si256(m.v), a.v);
}
// A mask as integers: -1 where true, 0 where false.
inline I8 to_i8(M8 m) { return _mm256_castps_si256(m.v); }
inline M8 to_m8(I8 nonzero) { return !(nonzero == I8::zero()); }

// ---- conversions and bit casts ----
inline I8 as_int(F8 a) { return _mm256_castps_si256(a.v); }
inline F8 as_float(I8 a) { return _mm256_castsi256_ps(a.v); }
inline F8 to_float(I8 a) { return _mm256_cvtepi32_ps(a.v); }
inline I8 to_int(F8 a) { return _mm256_cvttps_epi32(a.v); }           // truncate
inline I8 to_int_nearest(F8 a) { return _mm256_cvtps_epi32(a.v); }    // half to even (MXCSR default)

// Eight double lanes (two registers): for triangle setup, where products of 24.8 fixed-point
// coordinates need up to 50 bits and double is exact below 2^53.
struct D8 {
  __m256d lo, hi;  // lanes 0-3, 4-7
  D8() = default;
  D8(__m256d l, __m256d h) : lo(l), hi(h) {}
  D8(double x) : lo(_mm256_set1_pd(x)), hi(_mm256_set1_pd(x)) {}
  explicit D8(I8 a)
      : lo(_mm256_cvtepi32_pd(_mm256_castsi256_si128(a.v))),
        hi(_mm256_cvtepi32_pd(_mm256_extracti128_si256(a.v, 1))) {}
  explicit D8(F8 a)
      : lo(_mm256_cvtps_pd(_mm256_castps256_ps128(a.v))),
        hi(_mm256_cvtps_pd(_mm256_extractf128_ps(a.v, 1))) {}
  static D8 loadu(const double* p) { return {_mm256_loadu_pd(p), _mm256_loadu_pd(p + 4)}; }
  void storeu(double* p) const {
    _mm256_storeu_pd(p, lo);
    _mm256_storeu_pd(p + 4, hi);
  }
  double operator[](int i) const {
    double t[8];
    storeu(t);
    return t[i];
  }
};

inline D8 operator+(D8 a, D8 b) { return {_mm256_add_pd(a.lo, b.lo), _mm256_add_pd(a.hi, b.hi)}; }
inline D8 operator-(D8 a, D8 b) { return {_mm256_sub_pd(a.lo, b.lo), _mm256_sub_pd(a.hi, b.hi)}; }
inline D8 operator*(D8 a, D8 b) { return {_mm256_mul_pd(a.lo, b.lo), _mm256_mul_pd(a.hi, b.hi)}; }
inline D8 operator/(D8 a, D8 b) { return {_mm256_div_pd(a.lo, b.lo), _mm256_div_pd(a.hi, b.hi)}; }
inline D8 operator-(D8 a) { return D8(0.0) - a; }
inline D8 fma(D8 a, D8 b, D8 c) {
  return {_mm256_fmadd_pd(a.lo, b.lo, c.lo), _mm256_fmadd_pd(a.hi, b.hi, c.hi)};
}
inline D8 min(D8 a, D8 b) { return {_mm256_min_pd(a.lo, b.lo), _mm256_min_pd(a.hi, b.hi)}; }
inline D8 max(D8 a, D8 b) { return {_mm256_max_pd(a.lo, b.lo), _mm256_max_pd(a.hi, b.hi)}; }
inline D8 floor(D8 a) {
  return {_mm256_round_pd(a.lo, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC),
          _mm256_round_pd(a.hi, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)};
}
inline D8 ceil(D8 a) {
  return {_mm256_round_pd(a.lo, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC),
          _mm256_round_pd(a.hi, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC)};
}
namespace lanes_detail {
// Packs two 4 x 64-bit compare results into one 8-lane mask.
inline M8 pack_mask(__m256d lo, __m256d hi) {
  const __m256i l = _mm256_castpd_si256(lo), h = _mm256_castpd_si256(hi);
  // Take the low 32 bits of each 64-bit lane, in order.
  const __m256i idx = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
  const __m256i pl = _mm256_permutevar8x32_epi32(l, idx), ph = _mm256_permutevar8x32_epi32(h, idx);
  return _mm256_castsi256_ps(_mm256_blend_epi32(pl, ph, 0xf0));
}
inline void unpack_mask(M8 m, __m256d& lo, __m256d& hi) {
  const __m256i i = _mm256_castps_si256(m.v);
  lo = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(i)));
  hi = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_extracti128_si256(i, 1)));
}
}  // namespace lanes_detail
inline M8 operator<(D8 a, D8 b) {
  return lanes_detail::pack_mask(_mm256_cmp_pd(a.lo, b.lo, _CMP_LT_OQ),
                                 _mm256_cmp_pd(a.hi, b.hi, _CMP_LT_OQ));
}
inline M8 operator<=(D8 a, D8 b) {
  return lanes_detail::pack_mask(_mm256_cmp_pd(a.lo, b.lo, _CMP_LE_OQ),
                                 _mm256_cmp_pd(a.hi, b.hi, _CMP_LE_OQ));
}
inline M8 operator>(D8 a, D8 b) { return b < a; }
inline M8 operator>=(D8 a, D8 b) { return b <= a; }
inline M8 operator==(D8 a, D8 b) {
  return lanes_detail::pack_mask(_mm256_cmp_pd(a.lo, b.lo, _CMP_EQ_OQ),
                                 _mm256_cmp_pd(a.hi, b.hi, _CMP_EQ_OQ));
}
inline D8 select(M8 m, D8 a, D8 b) {
  __m256d ml, mh;
  lanes_detail::unpack_mask(m, ml, mh);
  return {_mm256_blendv_pd(b.lo, a.lo, ml), _mm256_blendv_pd(b.hi, a.hi, mh)};
}
// Truncating conversion; values must fit int32 (else INT32_MIN).
inline I8 to_int(D8 a) {
  const __m128i l = _mm256_cvttpd_epi32(a.lo), h = _mm256_cvttpd_epi32(a.hi);
  return _mm256_inserti128_si256(_mm256_castsi128_si256(l), h, 1);
}
inline F8 to_float(D8 a) {
  const __m128 l = _mm256_cvtpd_ps(a.lo), h = _mm256_cvtpd_ps(a.hi);
  return _mm256_insertf128_ps(_mm256_castps128_ps256(l), h, 1);
}

// ---- floating-point mode ----
// Sets flush-to-zero and denormals-are-zero for the current thread and restores the caller's
// MXCSR on destruction (docs/design.md: render threads run FTZ+DAZ).
class ScopedFlushDenormals {
 public:
  explicit ScopedFlushDenormals(bool enable = true) : saved_(_mm_getcsr()) {
    if (enable)
      _mm_setcsr(saved_ | 0x8040u);  // FTZ (bit 15) | DAZ (bit 6)
    else
      _mm_setcsr(saved_ & ~0x8040u);
  }
  ~ScopedFlushDenormals() { _mm_setcsr(saved_); }
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

 private:
  unsigned saved_;
};

inline constexpr const char* kLaneIsa = "avx2";

}  // namespace specula
