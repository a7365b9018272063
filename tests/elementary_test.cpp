// Accuracy of the project's own exp, log, expm1, atan and atan2 against double references.
#include "elementary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "test_util.h"

namespace folar {
namespace {

struct Sweep {
  double maxUlp = 0;
  float worstInput = 0;
  int64_t count = 0;
};

// Every stride-th float bit pattern in [lo, hi] (both signs handled by the caller).
template <class Fn, class Ref>
Sweep sweepBits(float lo, float hi, uint32_t stride, Fn fn, Ref ref) {
  Sweep s;
  auto visit = [&](float x) {
    const double e = test::ulpError(fn(x), test::floatRange(ref(static_cast<double>(x))));
    if (e > s.maxUlp) s.maxUlp = e, s.worstInput = x;
    ++s.count;
  };
  // Non-negative and negative ranges as monotonic bit ranges.
  auto range = [&](float a, float b) {  // 0 <= a <= b
    for (uint64_t i = test::bitsOf(a); i <= test::bitsOf(b); i += stride)
      visit(std::bit_cast<float>(uint32_t(i)));
    visit(b);
  };
  if (hi >= 0) range(std::max(lo, 0.0f), hi);
  if (lo < 0) {
    const float a = hi < 0 ? -hi : 0.0f, b = -lo;
    for (uint64_t i = test::bitsOf(a); i <= test::bitsOf(b); i += stride)
      visit(-std::bit_cast<float>(uint32_t(i)));
    visit(lo);
  }
  return s;
}

void report(const char* name, const Sweep& s) {
  std::printf("[ accuracy ] %s: max %.3f ulp at %.9g over %lld inputs\n", name, s.maxUlp, s.worstInput,
              static_cast<long long>(s.count));
}

constexpr uint32_t kStride = 61;  // about 7e7 inputs over all floats; DISABLED_ tests run every float

TEST(Elementary, ExpWithinOneUlpOverItsWholeDomain) {
  const Sweep s = sweepBits(
      -104.0f, 89.0f, kStride, [](float x) { return expLane(x); }, [](double x) { return std::exp(x); });
  report("exp", s);
  EXPECT_LE(s.maxUlp, 1.0);
}

TEST(Elementary, LogWithinOneUlpOverAllPositiveFloats) {
  const Sweep s = sweepBits(
      std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max(), kStride,
      [](float x) { return logLane(x); }, [](double x) { return std::log(x); });
  report("log", s);
  EXPECT_LE(s.maxUlp, 1.0);
}

// expm1Lane over its whole domain (beyond 89 exp overflows; below -104 the result is -1), with the
// sign property integratedIncrease relies on: the result never has the opposite sign of x.
TEST(Elementary, Expm1WithinThreeUlpOverItsWholeDomainAndKeepsTheSignOfX) {
  int64_t wrongSign = 0;
  const Sweep s = sweepBits(
      -110.0f, 89.0f, 10 * kStride + 1,
      [&](float x) {
        const float r = expm1Lane(x);
        wrongSign += (x > 0 && !(r >= 0)) || (x < 0 && !(r <= 0));
        return r;
      },
      [](double x) { return std::expm1(x); });
  report("expm1", s);
  EXPECT_LE(s.maxUlp, 3.0);
  EXPECT_EQ(wrongSign, 0);
  // expLane(x) - 1, the form it replaces, is far off near 0: 1e-5 comes out with about 30 ulp,
  // 1e-7 with over 10^6 (e^x rounds to 1 + 2^-23 or to 1).
  EXPECT_GT(test::ulpError(expLane(1e-5f) - 1.0f, std::expm1(double(1e-5f))), 20.0);
  EXPECT_GT(test::ulpError(expLane(1e-7f) - 1.0f, std::expm1(double(1e-7f))), 1e6);
}

TEST(Elementary, AtanWithinThreeUlpOverAllFloats) {
  const Sweep s = sweepBits(
      -std::numeric_limits<float>::max(), std::numeric_limits<float>::max(), kStride,
      [](float x) { return atanLane(x); }, [](double x) { return std::atan(x); });
  report("atan", s);
  EXPECT_LE(s.maxUlp, 3.0);
}

TEST(Elementary, Atan2WithinFourUlpOnRandomPairs) {
  test::Random rng(21);
  Sweep s;
  for (int i = 0; i < 2000000; ++i) {
    const float scale = std::ldexp(1.0f, static_cast<int>(rng.bits() % 60) - 30);
    const float y = rng.uniform(-1, 1) * scale, xm = rng.uniform(-1, 1);  // one draw per declarator
    const float x = xm * std::ldexp(1.0f, static_cast<int>(rng.bits() % 60) - 30);
    const double e =
        test::ulpError(atan2Lane(y, x), std::atan2(static_cast<double>(y), static_cast<double>(x)));
    if (e > s.maxUlp) s.maxUlp = e, s.worstInput = y / x;
    ++s.count;
  }
  report("atan2 (worst at y/x)", s);
  EXPECT_LE(s.maxUlp, 4.0);
}

// Edge inputs: the result must equal the C99 Annex F value exactly (NaN: be NaN).
struct EdgeCase {
  float x;
  double expected;
};

void expectExact(const char* name, float got, double expected, float x) {
  if (std::isnan(expected)) {
    EXPECT_TRUE(std::isnan(got)) << name << "(" << x << ") = " << got;
  } else {
    EXPECT_EQ(test::bitsOf(got), test::bitsOf(static_cast<float>(expected)))
        << name << "(" << x << ") = " << got;
  }
}

TEST(Elementary, ExpEdgeInputs) {
  const float denorm = std::numeric_limits<float>::denorm_min();
  const EdgeCase cases[] = {{0.0f, 1.0},          {-0.0f, 1.0},         {denorm, 1.0},    {-denorm, 1.0},
                            {1e-40f, 1.0},        {INFINITY, INFINITY}, {-INFINITY, 0.0}, {NAN, NAN},
                            {89.0f, INFINITY},    {1e30f, INFINITY},    {-104.0f, 0.0},   {-1e30f, 0.0},
                            {1.0f, std::exp(1.0)}};
  for (const EdgeCase& c : cases) expectExact("exp", expLane(c.x), c.expected, c.x);
  // Largest finite result and the subnormal range round like the reference.
  for (float x : {88.72283f, 88.7228317f, -87.3f, -100.0f, -103.5f, -103.97f})
    EXPECT_LE(test::ulpError(expLane(x), std::exp(static_cast<double>(x))), 1.0) << x;
  // Just above ln(FLT_MAX) the exact result rounds to infinity, and so does ours.
  EXPECT_EQ(expLane(88.7228394f), INFINITY);
}

TEST(Elementary, LogEdgeInputs) {
  const float denorm = std::numeric_limits<float>::denorm_min();
  const EdgeCase cases[] = {
      {0.0f, -INFINITY},    {-0.0f, -INFINITY}, {1.0f, 0.0},
      {INFINITY, INFINITY}, {-INFINITY, NAN},   {-1.0f, NAN},
      {-denorm, NAN},       {NAN, NAN},         {denorm, std::log(static_cast<double>(denorm))},
      {2.0f, std::log(2.0)}};
  for (const EdgeCase& c : cases) expectExact("log", logLane(c.x), c.expected, c.x);
  EXPECT_LE(test::ulpError(logLane(1e-40f), std::log(static_cast<double>(1e-40f))), 1.0);
}

TEST(Elementary, Expm1EdgeInputs) {
  const float denorm = std::numeric_limits<float>::denorm_min();
  const EdgeCase cases[] = {{0.0f, 0.0},      {-0.0f, -0.0},      {denorm, denorm},     {-denorm, -denorm},
                            {1e-30f, 1e-30f}, {-1e-30f, -1e-30f}, {INFINITY, INFINITY}, {-INFINITY, -1.0},
                            {NAN, NAN},       {89.0f, INFINITY},  {-20.0f, -1.0},       {-1e30f, -1.0}};
  for (const EdgeCase& c : cases) expectExact("expm1", expm1Lane(c.x), c.expected, c.x);
}

TEST(Elementary, AtanAndAtan2EdgeInputs) {
  const double pi = 3.14159265358979323846;
  expectExact("atan", atanLane(0.0f), 0.0, 0.0f);
  expectExact("atan", atanLane(-0.0f), -0.0, -0.0f);
  expectExact("atan", atanLane(INFINITY), pi / 2, INFINITY);
  expectExact("atan", atanLane(-INFINITY), -pi / 2, -INFINITY);
  expectExact("atan", atanLane(NAN), NAN, NAN);
  struct Pair {
    float y, x;
    double expected;
  };
  const Pair pairs[] = {{0.0f, 0.0f, 0.0},
                        {-0.0f, 0.0f, -0.0},
                        {0.0f, -0.0f, pi},
                        {-0.0f, -0.0f, -pi},
                        {0.0f, -1.0f, pi},
                        {-0.0f, -1.0f, -pi},
                        {1.0f, 0.0f, pi / 2},
                        {-1.0f, -0.0f, -pi / 2},
                        {INFINITY, INFINITY, pi / 4},
                        {-INFINITY, -INFINITY, -3 * pi / 4},
                        {1.0f, INFINITY, 0.0},
                        {1.0f, -INFINITY, pi},
                        {INFINITY, 1.0f, pi / 2},
                        {NAN, 1.0f, NAN},
                        {1.0f, NAN, NAN}};
  for (const Pair& p : pairs) {
    const float got = atan2Lane(p.y, p.x);
    if (std::isnan(p.expected)) {
      EXPECT_TRUE(std::isnan(got)) << p.y << "," << p.x;
    } else {
      EXPECT_EQ(test::bitsOf(got), test::bitsOf(static_cast<float>(p.expected)))
          << "atan2(" << p.y << ", " << p.x << ")";
    }
  }
}

// Every float of each domain (about 2^31 inputs each). Run with --gtest_also_run_disabled_tests;
// the figures are recorded in docs/determinism.md.
TEST(Elementary, DISABLED_ExhaustiveExpAndLog) {
  const Sweep e = sweepBits(
      -104.0f, 89.0f, 1, [](float x) { return expLane(x); }, [](double x) { return std::exp(x); });
  report("exp (every float)", e);
  const Sweep l = sweepBits(
      std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max(), 1,
      [](float x) { return logLane(x); }, [](double x) { return std::log(x); });
  report("log (every float)", l);
  EXPECT_LE(e.maxUlp, 1.0);
  EXPECT_LE(l.maxUlp, 1.0);
}

// expm1Lane's sign argument and IlsmSampler::integratedIncrease rest on expLane and logLane never
// decreasing: checked on every float in increasing order, with expm1Lane's accuracy on every float.
// Run by hand like the test above (docs/determinism.md).
TEST(Elementary, DISABLED_ExhaustiveExpAndLogAreMonotoneAndExpm1WithinThreeUlp) {
  auto decreases = [](uint32_t firstBits, uint32_t lastBits, bool negative, auto fn) {
    int64_t count = 0;
    float previous = -INFINITY;
    for (uint64_t i = 0; i <= uint64_t(lastBits - firstBits); ++i) {
      const uint32_t bits = negative ? lastBits - uint32_t(i) : firstBits + uint32_t(i);  // increasing value
      const float y = fn(std::bit_cast<float>(bits));
      count += y < previous;
      previous = y;
    }
    return count;
  };
  auto exp = [](float x) { return expLane(x); };
  const uint32_t negZero = 0x80000000u;
  // exp on [-104, -0] then [+0, 89]; log on (0, +inf].
  EXPECT_EQ(
      decreases(negZero, test::bitsOf(-104.0f), true, exp) + decreases(0u, test::bitsOf(89.0f), false, exp),
      0);
  EXPECT_EQ(decreases(1u, test::bitsOf(INFINITY), false, [](float x) { return logLane(x); }), 0);
  const Sweep m = sweepBits(
      -110.0f, 89.0f, 1, [](float x) { return expm1Lane(x); }, [](double x) { return std::expm1(x); });
  report("expm1 (every float)", m);
  EXPECT_LE(m.maxUlp, 3.0);
}

}  // namespace
}  // namespace folar
