#include "lut_sampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "icosahedron.h"
#include "ilsm.h"
#include "lsm.h"
#include "raymap.h"
#include "reference_lookup.h"
#include "test_util.h"

namespace folar {
namespace {

constexpr int W = 8;
using FL = FloatLanes<W>;

const RaymapTable& noisyRaymap() {
  static const RaymapTable t = [] {
    RaymapParams p;
    p.resolution = 24;
    return buildRaymap(p, {2, nullptr});
  }();
  return t;
}

// The continuous texel coordinate of a texel centre is the texel index up to float rounding
// (about 1e-6 texel), so the bilinear read returns the texel within that share of its neighbours.
TEST(RaymapSampler, TexelCentresReturnTheTexel) {
  const RaymapTable& t = noisyRaymap();
  const RaymapSampler s(t);
  const int n = t.resolution();
  for (int g = 0; g < kGroupCount; ++g)
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const auto got = s.sample<float>(g, raymapTexelCoord(c, n), raymapTexelCoord(n - 1 - r, n));
        ASSERT_NEAR(got.tau, t.tau(g, c, r), 1e-6f) << g << " " << c << " " << r;
        ASSERT_NEAR(got.r, t.halfLength(g, c, r), 1e-6f);
      }
}

TEST(RaymapSampler, BilinearBetweenTexelsAndClampToEdge) {
  const RaymapTable& t = noisyRaymap();
  const RaymapSampler s(t);
  const int n = t.resolution();
  const int g = 5, c = 9, r = 13;
  const float a = 0.5f * (raymapTexelCoord(c, n) + raymapTexelCoord(c + 1, n));
  const float b = raymapTexelCoord(n - 1 - r, n);
  EXPECT_NEAR(s.sample<float>(g, a, b).tau, 0.5f * (t.tau(g, c, r) + t.tau(g, c + 1, r)), 1e-6f);
  // Far outside: the edge texels, which lie outside the unit disc and are 0.
  EXPECT_EQ(s.sample<float>(g, 7.0f, -9.0f).tau, t.tau(g, n - 1, n - 1));
  EXPECT_EQ(s.sample<float>(g, -INFINITY, INFINITY).tau, 0.0f);
}

TEST(LsmSampler, MatchesTheDoubleLookupAndTheLanes) {
  LsmParams p;
  p.resolution = 32;
  const double sigma = 1.7;
  const LsmTable t = buildLsm(p, sigmaSamplesFor({sigma}, p.resolution), {2, nullptr});
  const LsmSampler s(t, sigma);
  test::Random rng(3);
  for (int i = 0; i < 2000; i += W) {
    float xs[W];
    for (int k = 0; k < W; ++k) xs[k] = std::exp(rng.uniform(-11.0f, 4.0f));
    const FL lanes = s.radiance(FL::load(xs));
    for (int k = 0; k < W; ++k) {
      const float got = s.radiance(xs[k]);
      ASSERT_EQ(test::bitsOf(lanes[k]), test::bitsOf(got));
      // Against the double lookup at x within the float error of u = (log x + 10)/20: the
      // values between x (1 - 1e-6) and x (1 + 1e-6), widened by float rounding.
      const double a = test::lookup(t, sigma, xs[k] * (1 - 1e-6)),
                   b = test::lookup(t, sigma, xs[k] * (1 + 1e-6));
      ASSERT_GE(got, std::min(a, b) * (1 - 2e-5) - 1e-37) << xs[k];
      ASSERT_LE(got, std::max(a, b) * (1 + 2e-5) + 1e-37) << xs[k];
    }
  }
  EXPECT_EQ(s.radiance(0.0f), s.radiance(1e-30f));  // x = 0 reads the first sample
}

TEST(IlsmSampler, MatchesTheDoubleLookupAndTheLanes) {
  IlsmParams p;
  p.resolution = 24;
  p.lsm.resolution = 24;
  const double sigma = 0.6;
  const IlsmTable t = buildIlsm(p, sigmaSamplesFor({sigma}, p.resolution), {2, nullptr});
  const IlsmSampler s(t, sigma);
  test::Random rng(4);
  for (int i = 0; i < 4000; i += W) {
    float xs[W], mus[W];
    for (int k = 0; k < W; ++k) {
      xs[k] = std::exp(rng.uniform(-10.0f, 2.0f));
      const float sign = rng.unit() < 0.5f ? -1.0f : 1.0f;  // drawn in a fixed order
      mus[k] = sign * std::exp(rng.uniform(-12.0f, 2.0f));
    }
    const FL lanes = s.integrated(FL::load(xs), FL::load(mus));
    for (int k = 0; k < W; ++k) {
      const float got = s.integrated(xs[k], mus[k]);
      ASSERT_EQ(test::bitsOf(lanes[k]), test::bitsOf(got));
      const double ref = test::lookup(t, sigma, xs[k], mus[k]);
      // ln L is interpolated, so float errors in the coordinates are relative errors in L.
      ASSERT_NEAR(got, ref, 2e-4 * std::fabs(ref) + 1e-35) << xs[k] << " " << mus[k];
    }
  }
  EXPECT_EQ(s.integrated(0.1f, 0.0f), 0.0f);
  EXPECT_EQ(s.integrated(0.1f, -0.5f), -s.integrated(0.1f, 0.5f));
}

// The root cause of issue 14's NaN and negative L. L(mu) is cumulative, so the same table's exact
// interpolant never decreases; but integratedAt(muHi) - integratedAt(muLo) subtracts two lookups
// rounded separately (cg::lerp is not monotone in its weight in float, and each ln L carries about
// an ulp), and where L has saturated (both ends on one side, past the beam core) that rounding is
// larger than the increase itself: the difference goes negative. integratedIncrease is never
// negative and lies within the double lookups' increase between endpoints and x moved by the float
// coordinates' own error (u = (ln mu + 10)/20 resolves mu to a relative 4e-6), up to L's own float
// error.
TEST(IlsmSampler, IncreaseIsNeverNegativeAndMatchesTheDoubleLookupsWhereTheDifferenceOfTwoLookupsDoesNot) {
  IlsmParams p;
  p.resolution = 32;
  p.lsm.resolution = 32;
  const std::vector<double> sigmas = {0.01, 1.0, 5.0, 100.0};
  const IlsmTable t = buildIlsm(p, sigmaSamplesFor(sigmas, p.resolution), {2, nullptr});
  int differenceNegative = 0, differenceOutside = 0, checked = 0;
  for (const double sigma : sigmas) {
    const IlsmSampler s(t, sigma);
    test::Random rng(7);
    for (int i = 0; i < 16000; i += W) {
      float xs[W], los[W], his[W];
      for (int k = 0; k < W; ++k) {
        xs[k] = std::exp(rng.uniform(-10.5f, 3.0f));
        // One side of 0 (either), across it, or below X(0); intervals from 1e-6 to e^1.5 relative.
        const int kind = static_cast<int>(rng.bits() % 4);
        const float a = std::exp(rng.uniform(-12.0f, 2.5f)), r = std::exp(rng.uniform(-14.0f, 1.5f));
        const float b = a * (1.0f + r);
        if (kind == 0) los[k] = a, his[k] = b;
        if (kind == 1) los[k] = -b, his[k] = -a;
        if (kind == 2) los[k] = -a, his[k] = b * rng.unit();
        if (kind == 3) los[k] = 0.0f, his[k] = a * 4.5e-5f * rng.unit();  // X(0) = 4.54e-5
      }
      const FL lanes = s.integratedIncrease(coordOfX(FL::load(xs)), FL::load(los), FL::load(his));
      for (int k = 0; k < W; ++k) {
        const float ux = coordOfX(xs[k]);
        const float got = s.integratedIncrease(ux, los[k], his[k]);
        ASSERT_EQ(test::bitsOf(lanes[k]), test::bitsOf(got));
        ASSERT_GE(got, 0.0f) << xs[k] << " " << los[k] << " " << his[k];
        // The double lookups' increase with each end and x moved by up to d (relative), the float
        // coordinates' own error: the extremes over x(1 - d), x, x(1 + d).
        constexpr double d = 4e-6;
        auto at = [&](double x, double mu, double move) {
          return test::lookup(t, sigma, x, mu * (1 + move));
        };
        double lower = INFINITY, upper = -INFINITY, magnitude = 0;
        for (const double x : {xs[k] * (1 - d), double(xs[k]), xs[k] * (1 + d)}) {
          lower = std::min(lower, at(x, his[k], his[k] > 0 ? -d : d) - at(x, los[k], los[k] > 0 ? d : -d));
          upper = std::max(upper, at(x, his[k], his[k] > 0 ? d : -d) - at(x, los[k], los[k] > 0 ? -d : d));
          magnitude = std::max({magnitude, std::fabs(at(x, his[k], 0)), std::fabs(at(x, los[k], 0))});
        }
        // Relative 2e-4: the float ln L carries a few ulp of itself (|ln L| up to 87), a relative error in L,
        // as in MatchesTheDoubleLookupAndTheLanes. Absolute: the double lookups' own rounding, 1e-14 of
        // the larger magnitude (their subtraction cancels too).
        const double slack = 1e-14 * magnitude + 1e-35;
        const double low = std::max(0.0, lower) * (1 - 2e-4) - slack, high = upper * (1 + 2e-4) + slack;
        ASSERT_GE(got, low) << "sigma " << sigma << " x " << xs[k] << " mu " << los[k] << " .. " << his[k];
        ASSERT_LE(got, high) << "sigma " << sigma << " x " << xs[k] << " mu " << los[k] << " .. " << his[k];
        const float difference = s.integratedAt(ux, his[k]) - s.integratedAt(ux, los[k]);
        differenceNegative += difference < 0;
        differenceOutside += difference < low || difference > high;
        ++checked;
      }
    }
  }
  std::printf(
      "[ ilsm     ] %d intervals: the difference of two lookups is negative at %d, outside the bound at %d\n",
      checked, differenceNegative, differenceOutside);
  EXPECT_GT(differenceNegative, 0);
  EXPECT_GT(differenceOutside, differenceNegative);
}

// The sampler refuses a table whose ln L decreases along lambda (integratedIncrease needs that).
TEST(IlsmSampler, RefusesAColumnThatDecreasesAlongLambda) {
  IlsmParams p;
  p.resolution = 8;
  p.lsm.resolution = 8;
  IlsmTable t = buildIlsm(p, sigmaSamplesFor({1.0}, p.resolution), {1, nullptr});
  EXPECT_NO_THROW(IlsmSampler(t, 1.0));
  const int n = p.resolution, u = 3, w = 5;
  t.lnL[size_t(w) * n + u] = t.lnL[size_t(w - 1) * n + u] - 1e-3f;  // slot 0 of the table
  EXPECT_THROW(IlsmSampler(t, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace folar
