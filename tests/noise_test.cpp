#include "noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/gtc/noise.hpp>
#include <vector>

#include "keijiro_reference.h"
#include "test_util.h"

namespace folar {
namespace {

// The source's literals mean the same float whether read as float or via double.
static_assert(float(1.79284291400159) == 1.79284291400159f);
static_assert(float(0.85373472095314) == 0.85373472095314f);
static_assert(float(0.6) == 0.6f);

constexpr int kPoints = 1000000;

const std::vector<Vec3f>& randomPoints() {
  static const std::vector<Vec3f> points = [] {
    test::Random rng(20200601);
    std::vector<Vec3f> p(kPoints);
    for (Vec3f& v : p) v = rng.vec3(-50.0f, 50.0f);
    return p;
  }();
  return points;
}

float keijiroFloat(const Vec3f& v) { return test::keijiroSnoise<float>({v.x, v.y, v.z}); }
double keijiroDouble(const Vec3f& v) { return test::keijiroSnoise<double>({v.x, v.y, v.z}); }
double exactTieDouble(const Vec3f& v) { return snoise(Vec3d{v.x, v.y, v.z}); }

TEST(Snoise, MatchesKeijiroFloatOrderBitForBit) {
  int64_t ties = 0;
  for (const Vec3f& v : randomPoints()) {
    ASSERT_EQ(test::bitsOf(snoise(v)), test::bitsOf(keijiroFloat(v))) << v.x << " " << v.y << " " << v.z;
    ties += snoiseHasContributingTie(v);
  }
  std::printf("[ ties     ] %lld of %d points have a contributing corner with a gradient tie\n",
              static_cast<long long>(ties), kPoints);
  // docs/method.md section 1: about 42% of random points.
  EXPECT_GT(ties, kPoints * 0.35);
  EXPECT_LT(ties, kPoints * 0.50);
}

bool sameSimplex(const Vec3f& v) {
  const SimplexCell<float> f = simplexCell(v);
  const SimplexCell<double> d = simplexCell(Vec3d{v.x, v.y, v.z});
  for (int c = 0; c < 4; ++c)
    if (f.hash[c] != d.hash[c]) return false;
  return true;
}

// The resolution: decide the fold exactly. In double it then agrees with float; the other reading
// (the fold from the computed h, as the source does) flips the gradient at ties in double.
// Where float rounding puts v + dot(v, 1/3) across an integer, float and double evaluate
// different simplices; the 0.6 kernel radius (the source's, above the 0.5 that would make
// the corners vanish on the faces) makes snoise discontinuous there, by at most
// 2 * 42 * 0.1^4 * sqrt(0.6) * 1.1 = 7.2e-3 (m <= 0.1 for a corner beyond a face).
TEST(Snoise, ExactTieDecisionMakesDoubleAgreeWithFloat) {
  double maxDiff = 0, maxDiffOtherSimplex = 0;
  int over3e5 = 0, otherSimplex = 0, literalDoubleFlips = 0;
  for (const Vec3f& v : randomPoints()) {
    const double f = snoise(v);
    const double diff = std::fabs(exactTieDouble(v) - f);
    over3e5 += diff > 3e-5;
    if (sameSimplex(v)) {
      maxDiff = std::max(maxDiff, diff);
    } else {
      ++otherSimplex;
      maxDiffOtherSimplex = std::max(maxDiffOtherSimplex, diff);
    }
    literalDoubleFlips += std::fabs(keijiroDouble(v) - f) > 1e-3;
  }
  std::printf(
      "[ double   ] max |double - float| %.3g in the same simplex; %d points above 3e-5; %d points "
      "where float and double pick different simplices (max diff there %.3g); literal double "
      "differs (>1e-3) at %d points (%.1f%%)\n",
      maxDiff, over3e5, otherSimplex, maxDiffOtherSimplex, literalDoubleFlips,
      100.0 * literalDoubleFlips / kPoints);
  EXPECT_LE(maxDiff, 2.5e-4);
  EXPECT_LE(over3e5, 10);
  EXPECT_LE(otherSimplex, 10);
  EXPECT_LE(maxDiffOtherSimplex, 7.2e-3);
  // docs/method.md section 1 measured about 15% for the double formula: far from a handful.
  EXPECT_GT(literalDoubleFlips, kPoints / 10);
}

TEST(Snoise, AgreesWithGlmSimplexWhereNoContributingCornerHasATie) {
  int64_t tiePoints = 0, tieDisagreements = 0;
  double maxDiff = 0;
  for (const Vec3f& v : randomPoints()) {
    const float ours = snoise(v);
    const float theirs = glm::simplex(glm::vec3(v.x, v.y, v.z));
    if (snoiseHasContributingTie(v)) {
      ++tiePoints;
      tieDisagreements += std::fabs(ours - theirs) > 1e-5f;
      continue;
    }
    maxDiff = std::max(maxDiff, static_cast<double>(std::fabs(ours - theirs)));
    ASSERT_LE(std::fabs(ours - theirs), 1e-5f) << v.x << " " << v.y << " " << v.z;
  }
  std::printf(
      "[ glm      ] max diff %.3g away from ties; %lld tie points, of which glm differs by >1e-5 "
      "at %lld\n",
      maxDiff, static_cast<long long>(tiePoints), static_cast<long long>(tieDisagreements));
  EXPECT_GT(tieDisagreements, 0);  // glm's truncated 1/7 takes the other branch at some ties
}

TEST(Snoise, GradientTieTestEqualsExactArithmetic) {
  // h = 1 - |x| - |y| with x = (4 x_ - 13) / 14: exactly zero for 7 of the 49 cells.
  int ties = 0;
  for (int gx = 0; gx < 7; ++gx)
    for (int gy = 0; gy < 7; ++gy) {
      const int exact14h = 14 - std::abs(4 * gx - 13) - std::abs(4 * gy - 13);
      const bool tie = gradientTie(GradientIndex<float>{float(gx), float(gy)});
      EXPECT_EQ(tie, exact14h == 0) << gx << "," << gy;
      ties += tie;
    }
  EXPECT_EQ(ties, 7);
}

TEST(Snoise, StaysInRangeWithMeanNearZero) {
  double sum = 0, lo = 1, hi = -1;
  for (const Vec3f& v : randomPoints()) {
    const float n = snoise(v);
    sum += n;
    lo = std::min(lo, static_cast<double>(n));
    hi = std::max(hi, static_cast<double>(n));
  }
  std::printf("[ stats    ] snoise mean %.4g, range [%.4f, %.4f]\n", sum / kPoints, lo, hi);
  EXPECT_NEAR(sum / kPoints, 0.0, 0.01);
  // The source's factor 42 is a normalisation, not a bound: measured peaks reach 1.0163 over
  // these 10^6 points (docs/noise-ties.md). Texture clamps to [0, 2] in any case.
  EXPECT_GE(lo, -1.02);
  EXPECT_LE(hi, 1.02);
  EXPECT_LT(lo, -0.7);  // the range is used, not a constant
  EXPECT_GT(hi, 0.7);
}

// Golden values, pinned bit for bit. Made by core/noise.h's snoise<float> when this test was
// written; each also equals the literal transcription of keijiro's source (checked below), so
// they pin the port, not just our own output.
struct Golden {
  Vec3f v;
  uint32_t bits;
};
const Golden kGolden[] = {
#include "noise_golden.inc"
};

TEST(Snoise, GoldenValuesAtLatticeDiagonalAndLargeCoordinates) {
  ASSERT_GT(std::size(kGolden), 20u);
  for (const Golden& g : kGolden) {
    const float n = snoise(g.v);
    EXPECT_EQ(test::bitsOf(n), g.bits) << "snoise(" << g.v.x << ", " << g.v.y << ", " << g.v.z << ") = " << n;
    EXPECT_EQ(test::bitsOf(keijiroFloat(g.v)), g.bits);
  }
}

// snoise<float> reads the permutation and gradient from tables of the same float results; far
// from the origin mod289 leaves the tables' range and the arithmetic path runs. Both must give
// the source's bits.
TEST(Snoise, TablesAndArithmeticPathGiveTheSourceBits) {
  test::Random rng(77);
  int outside = 0;
  for (int i = 0; i < 20000; ++i) {
    const float scale = std::ldexp(1.0f, static_cast<int>(rng.bits() % 34));  // up to 2^33
    const Vec3f v = rng.vec3(-1, 1) * scale;
    const auto corners = detail::simplexCorners(v);
    const float hi = detail::kPermuteMax - 290;
    outside += !(corners.i.x >= 0 && corners.i.x <= hi && corners.i.y >= 0 && corners.i.y <= hi &&
                 corners.i.z >= 0 && corners.i.z <= hi);
    ASSERT_EQ(test::bitsOf(snoise(v)), test::bitsOf(keijiroFloat(v))) << v.x << " " << v.y << " " << v.z;
    ASSERT_EQ(test::bitsOf(snoise(v)), test::bitsOf(detail::snoiseArithmetic(v)));
  }
  std::printf("[ tables   ] %d of 20000 points outside the tables' range (arithmetic path)\n", outside);
  EXPECT_GT(outside, 100);
}

TEST(Snoise, IsDeterministicAndOddFreeAtTheOrigin) {
  // At v = 0 the corner order is degenerate (x0 = 0 ties every comparison, so i1 = 0 and
  // i2 = 1): corners 0 and 1 coincide in hash but not in offset. The value is the source's.
  EXPECT_EQ(test::bitsOf(snoise(Vec3f{0, 0, 0})), test::bitsOf(keijiroFloat({0, 0, 0})));
}

// The division-free in-range steps of the noise's faster forms equal the source's formulas on
// their whole domains (integer permute arguments in [0, 580], hashes in [0, 289)).
TEST(Noise, DivisionFreeStepsEqualTheSourceFormulasOnTheirWholeDomain) {
  for (int x = 0; x <= detail::kPermuteMax; ++x) {
    const float xf = static_cast<float>(x);
    ASSERT_EQ(test::bitsOf(detail::permuteInRange(xf)), test::bitsOf(detail::permute(xf))) << x;
  }
  for (int h = 0; h < 289; ++h) {
    const float hf = static_cast<float>(h);
    ASSERT_EQ(test::bitsOf(detail::hashMod49(hf)), test::bitsOf(gradientIndexJ(hf))) << h;
    ASSERT_EQ(detail::hashMod49(hf), static_cast<float>(h % 49)) << h;
  }
}

}  // namespace
}  // namespace folar
