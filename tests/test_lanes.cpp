// The lane types against plain scalar C++ computing the documented rule lane by lane. Both lane
// implementations (avx2, scalar) run this same file, each in its own build, so passing here in
// both builds means they agree with each other bit for bit (rcp_nr/rsqrt_nr: within 4 ulp).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "shading/lanes.h"

namespace specula {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();

// Inputs: specials first, then random floats of every magnitude.
std::vector<float> test_floats() {
  std::vector<float> v = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 1.5f, 2.5f, -2.5f,
                          1e-40f, -1e-40f, 1e-30f, 3e38f, -3e38f, kInf, -kInf, kNaN,
                          2147483648.0f, -2147483648.0f, 2147483520.0f, 8388608.5f, 0.49999997f};
  std::mt19937 rng(12345);
  std::uniform_int_distribution<uint32_t> bits;
  std::uniform_real_distribution<float> small(-100.0f, 100.0f);
  for (int i = 0; i < 4000; ++i) v.push_back(small(rng));
  for (int i = 0; i < 4000; ++i) {
    const float f = std::bit_cast<float>(bits(rng));
    v.push_back(f);
  }
  while (v.size() % 8) v.push_back(1.0f);
  return v;
}

bool same_bits(float a, float b) {
  if (std::isnan(a) && std::isnan(b)) return true;  // NaN payloads are not part of the contract
  return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b);
}

template <class LaneOp, class ScalarOp>
void expect_binary_matches(LaneOp lane_op, ScalarOp scalar_op, const char* what) {
  const std::vector<float> a = test_floats();
  std::vector<float> b = a;
  std::mt19937 rng(7);
  std::shuffle(b.begin(), b.end(), rng);
  for (size_t i = 0; i < a.size(); i += 8) {
    const F8 r = lane_op(F8::loadu(&a[i]), F8::loadu(&b[i]));
    for (int l = 0; l < 8; ++l) {
      const float want = scalar_op(a[i + l], b[i + l]);
      ASSERT_TRUE(same_bits(r[l], want))
          << what << "(" << a[i + l] << ", " << b[i + l] << ") = " << r[l] << ", want " << want;
    }
  }
}

template <class LaneOp, class ScalarOp>
void expect_unary_matches(LaneOp lane_op, ScalarOp scalar_op, const char* what) {
  const std::vector<float> a = test_floats();
  for (size_t i = 0; i < a.size(); i += 8) {
    const auto r = lane_op(F8::loadu(&a[i]));
    for (int l = 0; l < 8; ++l) {
      const auto want = scalar_op(a[i + l]);
      if constexpr (std::is_same_v<decltype(want), const float>) {
        ASSERT_TRUE(same_bits(r[l], want)) << what << "(" << a[i + l] << ") = " << r[l] << ", want " << want;
      } else {
        ASSERT_EQ(r[l], want) << what << "(" << a[i + l] << ")";
      }
    }
  }
}

TEST(Lanes, ArithmeticIsIeeeLaneByLane) {
  expect_binary_matches([](F8 x, F8 y) { return x + y; }, [](float x, float y) { return x + y; }, "add");
  expect_binary_matches([](F8 x, F8 y) { return x - y; }, [](float x, float y) { return x - y; }, "sub");
  expect_binary_matches([](F8 x, F8 y) { return x * y; }, [](float x, float y) { return x * y; }, "mul");
  expect_binary_matches([](F8 x, F8 y) { return x / y; }, [](float x, float y) { return x / y; }, "div");
  expect_binary_matches([](F8 x, F8 y) { return fma(x, y, x); },
                        [](float x, float y) { return std::fma(x, y, x); }, "fma");
  expect_binary_matches([](F8 x, F8 y) { return fms(x, y, y); },
                        [](float x, float y) { return std::fma(x, y, -y); }, "fms");
  expect_binary_matches([](F8 x, F8 y) { return fnma(x, y, y); },
                        [](float x, float y) { return std::fma(-x, y, y); }, "fnma");
}

TEST(Lanes, MinMaxReturnSecondOperandOnNaN) {
  expect_binary_matches([](F8 x, F8 y) { return min(x, y); },
                        [](float x, float y) { return x < y ? x : y; }, "min");
  expect_binary_matches([](F8 x, F8 y) { return max(x, y); },
                        [](float x, float y) { return x > y ? x : y; }, "max");
  EXPECT_EQ(min(F8(kNaN), F8(2.0f))[0], 2.0f);
  EXPECT_TRUE(std::isnan(min(F8(2.0f), F8(kNaN))[0]));
  EXPECT_EQ(max(F8(kNaN), F8(0.0f))[3], 0.0f);
}

TEST(Lanes, RoundingFunctionsMatchLibm) {
  expect_unary_matches([](F8 x) { return floor(x); }, [](float x) { return std::floor(x); }, "floor");
  expect_unary_matches([](F8 x) { return ceil(x); }, [](float x) { return std::ceil(x); }, "ceil");
  expect_unary_matches([](F8 x) { return trunc(x); }, [](float x) { return std::trunc(x); }, "trunc");
  expect_unary_matches([](F8 x) { return round(x); }, [](float x) { return std::nearbyint(x); }, "round");
  expect_unary_matches([](F8 x) { return sqrt(x); }, [](float x) { return std::sqrt(x); }, "sqrt");
  expect_unary_matches([](F8 x) { return abs(x); }, [](float x) { return std::fabs(x); }, "abs");
  expect_unary_matches([](F8 x) { return -x; }, [](float x) { return -x; }, "neg");
  EXPECT_EQ(round(F8(2.5f))[0], 2.0f);  // half to even
  EXPECT_EQ(round(F8(-3.5f))[0], -4.0f);
}

TEST(Lanes, ConversionsFollowX86RulesOutOfRange) {
  auto cvt = [](double t) -> int32_t {
    if (!(t >= -2147483648.0 && t < 2147483648.0)) return std::numeric_limits<int32_t>::min();
    return static_cast<int32_t>(t);
  };
  expect_unary_matches([](F8 x) { return to_int(x); }, [&](float x) { return cvt(std::trunc(x)); }, "to_int");
  expect_unary_matches([](F8 x) { return to_int_nearest(x); },
                       [&](float x) { return cvt(std::nearbyint(x)); }, "to_int_nearest");
  // From memory: GCC constant-folds the conversion of a literal NaN to 0, unlike the CPU.
  volatile float nan_in_memory = kNaN;
  EXPECT_EQ(to_int(F8(nan_in_memory))[0], std::numeric_limits<int32_t>::min());
  EXPECT_EQ(to_int(F8(-7.9f))[0], -7);
  const I8 i = I8::step() * I8(-3);
  const F8 f = to_float(i);
  for (int l = 0; l < 8; ++l) EXPECT_EQ(f[l], -3.0f * l);
  EXPECT_EQ(as_int(F8(1.0f))[2], 0x3f800000);
  EXPECT_EQ(as_float(I8(0x40000000))[5], 2.0f);
}

TEST(Lanes, ComparisonsAreOrderedExceptNotEqual) {
  const F8 a = F8::step();
  const F8 n(kNaN);
  EXPECT_EQ((a < F8(3.0f)).bits(), 0x07u);
  EXPECT_EQ((a <= F8(3.0f)).bits(), 0x0fu);
  EXPECT_EQ((a > F8(3.0f)).bits(), 0xf0u);
  EXPECT_EQ((a >= F8(3.0f)).bits(), 0xf8u);
  EXPECT_EQ((a == F8(3.0f)).bits(), 0x08u);
  EXPECT_EQ((a != F8(3.0f)).bits(), 0xf7u);
  EXPECT_EQ((n < a).bits(), 0u);
  EXPECT_EQ((n == n).bits(), 0u);
  EXPECT_EQ((n != n).bits(), 0xffu);
  EXPECT_EQ(is_nan(select(M8::from_bits(0x21), n, a)).bits(), 0x21u);
  const float inf_lanes[8] = {1, kInf, -kInf, kNaN, 0, -0.0f, 3e38f, 1e-40f};
  EXPECT_EQ(is_finite(F8::loadu(inf_lanes)).bits(), 0xf1u);
}

TEST(Lanes, SelectNegativeTakesTheFirstWhereTheSignBitIsSet) {
  const int32_t m[8] = {-1, 0, std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max(),
                        -(1 << 30), 1, 123456, -7};
  const F8 r = select_negative(I8::loadu(m), F8::step(), F8(kNaN));
  for (int l = 0; l < 8; ++l) {
    if (m[l] < 0)
      EXPECT_EQ(r[l], static_cast<float>(l)) << "lane " << l;
    else
      EXPECT_TRUE(std::isnan(r[l])) << "lane " << l;
  }
}

TEST(Lanes, MasksCombineAndCount) {
  const M8 a = M8::from_bits(0b10110010), b = M8::from_bits(0b01100110);
  EXPECT_EQ((a & b).bits(), 0b00100010u);
  EXPECT_EQ((a | b).bits(), 0b11110110u);
  EXPECT_EQ((a ^ b).bits(), 0b11010100u);
  EXPECT_EQ((!a).bits(), 0b01001101u);
  EXPECT_EQ(andnot(a, b).bits(), 0b10010000u);
  EXPECT_EQ(count(a), 4);
  EXPECT_TRUE(any(a));
  EXPECT_FALSE(all(a));
  EXPECT_TRUE(none(M8(false)));
  EXPECT_TRUE(all(M8(true)));
  for (int c = -1; c <= 9; ++c) EXPECT_EQ(M8::first(c).bits(), c <= 0 ? 0u : c >= 8 ? 0xffu : (1u << c) - 1);
  EXPECT_EQ(to_i8(a)[1], -1);
  EXPECT_EQ(to_i8(a)[0], 0);
  EXPECT_EQ(to_m8(I8::step() & I8(1)).bits(), 0xaau);
}

TEST(Lanes, IntegerOpsWrapAndShift) {
  const I8 big(std::numeric_limits<int32_t>::max());
  EXPECT_EQ((big + I8(1))[0], std::numeric_limits<int32_t>::min());
  EXPECT_EQ((I8(-8) >> 1)[0], -4);
  EXPECT_EQ(srl(I8(-8), 28)[0], 15);
  EXPECT_EQ((I8(3) << 4)[7], 48);
  const I8 s = I8::step() * I8(5);  // 0,5,...,35: lanes 7 shift past 31
  const I8 l = sll(I8(1), s), r = srl(I8(-1), s), a = sra(I8(-64), s);
  for (int i = 0; i < 8; ++i) {
    const int c = 5 * i;
    EXPECT_EQ(l[i], c > 31 ? 0 : static_cast<int32_t>(1u << c));
    EXPECT_EQ(r[i], c > 31 ? 0 : static_cast<int32_t>(0xffffffffu >> c));
    EXPECT_EQ(a[i], c > 31 ? -1 : (-64 >> c));
  }
  EXPECT_EQ(min(I8::step(), I8(3))[6], 3);
  EXPECT_EQ(max(I8::step(), I8(3))[1], 3);
  EXPECT_EQ(abs(I8(-9))[0], 9);
  EXPECT_EQ(((I8::step() > I8(2)) & (I8::step() <= I8(5))).bits(), 0x38u);
  EXPECT_EQ((I8(7) * I8(-6))[4], -42);
  EXPECT_EQ((~I8(0))[0], -1);
}

TEST(Lanes, MaskedMemoryTouchesOnlyMaskedLanes) {
  alignas(32) float src[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  alignas(32) float dst[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  const M8 m = M8::from_bits(0b01010101);
  const F8 loaded = load_masked(src, m);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(loaded[i], (i % 2 == 0) ? src[i] : 0.0f);
  store_masked(dst, m, F8(9.0f));
  for (int i = 0; i < 8; ++i) EXPECT_EQ(dst[i], (i % 2 == 0) ? 9.0f : 0.0f);
  // Reading 3 lanes at the very end of an allocation must not fault.
  std::vector<float> tail(3, 4.0f);
  const F8 t = load_masked(tail.data(), M8::first(3));
  EXPECT_EQ(reduce_add(t), 12.0f);
  const F8 aligned = F8::load(src);
  EXPECT_EQ(aligned[7], 8.0f);
  int32_t ints[8] = {10, 11, 12, 13, 14, 15, 16, 17};
  store_masked(ints, M8::first(2), I8(-1));
  EXPECT_EQ(load_masked(ints, M8::first(4))[1], -1);
  EXPECT_EQ(load_masked(ints, M8::first(4))[5], 0);
}

TEST(Lanes, GatherReadsIndexedElements) {
  std::vector<float> table(100);
  std::vector<int32_t> itable(100);
  for (int i = 0; i < 100; ++i) {
    table[i] = i * 0.5f;
    itable[i] = i * 3;
  }
  const I8 idx = I8::step() * I8(11) + I8(2);
  const F8 g = gather(table.data(), idx);
  const I8 gi = gather(itable.data(), idx);
  for (int l = 0; l < 8; ++l) {
    EXPECT_EQ(g[l], (11 * l + 2) * 0.5f);
    EXPECT_EQ(gi[l], (11 * l + 2) * 3);
  }
  // Masked-off lanes keep `otherwise` and may hold wild indices.
  const I8 wild = select(M8::first(4), idx, I8(1 << 28));
  const F8 gm = gather_masked(table.data(), wild, M8::first(4), F8(-1.0f));
  EXPECT_EQ(gm[3], (11 * 3 + 2) * 0.5f);
  EXPECT_EQ(gm[4], -1.0f);
  EXPECT_EQ(gather_masked(itable.data(), wild, M8::first(4), I8(-5))[6], -5);
}

TEST(Lanes, PermuteTakesLaneIdxOfItsInput) {
  const F8 f = F8::step() * F8(10.0f);
  const I8 i = I8::step() * I8(3) + I8(1);
  const int32_t order[8] = {7, 0, 0, 5, 2, 6, 1, 3};
  // Bits above the low three are ignored (8 + 1 reads lane 1).
  const I8 idx = select(M8::first(4), I8::loadu(order), I8::loadu(order) + I8(8));
  const F8 pf = permute(f, idx);
  const I8 pi = permute(i, idx);
  for (int l = 0; l < 8; ++l) {
    EXPECT_EQ(pf[l], 10.0f * order[l]) << "lane " << l;
    EXPECT_EQ(pi[l], 3 * order[l] + 1) << "lane " << l;
  }
}

TEST(Lanes, Transpose8SwapsRowsAndColumns) {
  F8 m[8];
  float rows[8][8];
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) rows[r][c] = static_cast<float>(10 * r + c);
    m[r] = F8::loadu(rows[r]);
  }
  transpose8(m);
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) EXPECT_EQ(m[r][c], rows[c][r]) << "row " << r << " column " << c;
}

TEST(Lanes, RecordsOfFourAndThreeFieldsLoadGatherAndStore) {
  std::vector<float> table(4 * 40);
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = static_cast<float>(i) + 0.25f;
  F8 f[4];
  load_records4(&table[4 * 3], f);  // records 3..10
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(f[j][k], table[4 * (3 + k) + j]) << "lane " << k << " field " << j;
  const int32_t order[8] = {39, 0, 7, 7, 21, 2, 38, 5};
  gather_records4(table.data(), I8::loadu(order), f);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(f[j][k], table[4 * order[k] + j]) << "lane " << k << " field " << j;
  // Records of 3 floats (a vertex's varyings): four floats from each record's start.
  gather_records4(table.data() + 1, I8::loadu(order), f, 3);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(f[j][k], table[1 + 3 * order[k] + j]) << "lane " << k << " field " << j;
  float out[32];
  gather_records4(table.data(), I8::loadu(order), f);
  store_records4(out, f);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(out[4 * k + j], table[4 * order[k] + j]) << "record " << k;
  int32_t triples[24];
  for (int i = 0; i < 24; ++i) triples[i] = 100 + i;
  I8 t[3];
  load_records3(triples, t);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(t[j][k], 100 + 3 * k + j) << "lane " << k << " field " << j;
}

TEST(Lanes, AddAdjacentPairsSumsEachPairOfSixteenInOrder) {
  float v[16];
  for (int i = 0; i < 16; ++i) v[i] = static_cast<float>(1 << i);  // every sum is exact and distinct
  const F8 r = add_adjacent_pairs(F8::loadu(v), F8::loadu(v + 8));
  for (int k = 0; k < 8; ++k) EXPECT_EQ(r[k], v[2 * k] + v[2 * k + 1]) << "lane " << k;
}

TEST(Lanes, ReductionsUseFixedOrder) {
  const float v[8] = {1e8f, 1.0f, -1e8f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  const float want = ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
  EXPECT_EQ(reduce_add(F8::loadu(v)), want);
  EXPECT_EQ(reduce_max(F8::step()), 7.0f);
}

TEST(Lanes, ReciprocalEstimatesAreWithinFourUlp) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(1e-3f, 1e3f);
  for (int i = 0; i < 2000; ++i) {
    const float x = u(rng);
    const float r = rcp_nr(F8(x))[0], s = rsqrt_nr(F8(x))[0];
    const float wr = 1.0f / x, ws = 1.0f / std::sqrt(x);
    EXPECT_LE(std::abs(std::bit_cast<int32_t>(r) - std::bit_cast<int32_t>(wr)), 4) << x;
    EXPECT_LE(std::abs(std::bit_cast<int32_t>(s) - std::bit_cast<int32_t>(ws)), 4) << x;
  }
}

TEST(Lanes, DoubleLanesAreExactForFixedPointProducts) {
  // 24.8 coordinates up to +-2^23 times edge coefficients up to 2^25: exact below 2^53.
  const I8 a = I8::step() * I8(1 << 20) - I8(1 << 22);
  const I8 b = I8(33554431) - I8::step();
  const D8 p = D8(a) * D8(b);
  for (int l = 0; l < 8; ++l)
    EXPECT_EQ(p[l], static_cast<double>(static_cast<int64_t>(a[l]) * b[l]));
  const D8 f = floor(D8(-2.5)), c = ceil(D8(-2.5));
  EXPECT_EQ(f[0], -3.0);
  EXPECT_EQ(c[7], -2.0);
  const D8 s = select(M8::from_bits(0x0f), D8(1.0), D8(2.0));
  EXPECT_EQ(s[3], 1.0);
  EXPECT_EQ(s[4], 2.0);
  EXPECT_EQ((D8(F8::step()) < D8(4.0)).bits(), 0x0fu);
  EXPECT_EQ((D8(F8::step()) >= D8(4.0)).bits(), 0xf0u);
  EXPECT_EQ((D8(F8::step()) == D8(6.0)).bits(), 0x40u);
  EXPECT_EQ(to_int(D8(-7.75))[5], -7);
  EXPECT_EQ(to_float(D8(0.1))[2], 0.1f);
  EXPECT_EQ(fma(D8(3.0), D8(4.0), D8(-1.0))[1], 11.0);
  EXPECT_EQ(min(D8(3.0), D8(F8::step()))[6], 3.0);
}

TEST(Lanes, FlushDenormalsIsScopedAndRestored) {
  volatile float tiny = 1e-39f;  // subnormal; times 2 stays subnormal (x*1 would be folded)
  {
    ScopedFlushDenormals ieee(false);
    EXPECT_NE((F8(tiny) * F8(2.0f))[0], 0.0f);
    {
      ScopedFlushDenormals ftz(true);
#if defined(SPECULA_LANES_HAVE_MXCSR) || defined(SPECULA_SIMD_AVX2)
      EXPECT_EQ((F8(tiny) * F8(2.0f))[0], 0.0f);  // DAZ: the input reads as 0
#endif
    }
    EXPECT_NE((F8(tiny) * F8(2.0f))[0], 0.0f);
  }
}

}  // namespace
}  // namespace specula
