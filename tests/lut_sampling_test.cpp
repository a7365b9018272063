#include "lut_sampling.h"

#include <gtest/gtest.h>

#include "reference_lookup.h"

#include <cmath>

#include "icosahedron.h"
#include "ilsm.h"
#include "lsm.h"
#include "raymap.h"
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
      const double a = test::lookup(t, sigma, xs[k] * (1 - 1e-6)), b = test::lookup(t, sigma, xs[k] * (1 + 1e-6));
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

}  // namespace
}  // namespace folar
