// The scalar reference and the 8-lane path give identical bits, function by function.
#include "lanes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "density.h"
#include "elementary.h"
#include "icosahedron.h"
#include "noise.h"
#include "test_util.h"

namespace folar {
namespace {

constexpr int W = 8;
using FL = FloatLanes<W>;

std::vector<float> edgeInputs() {
  return {0.0f,       -0.0f,           1.0f,        -1.0f,    0.5f,     -0.5f,     1e-45f, -1e-45f, 1e-40f,
          -1e-40f,    1.17549435e-38f, 3.4e38f,     -3.4e38f, INFINITY, -INFINITY, NAN,    88.7f,   -103.9f,
          8388608.0f, -8388607.5f,     16777216.0f, 2.5f,     -2.5f,    1e-7f};
}

std::vector<float> mixedInputs(uint32_t seed, int count) {
  std::vector<float> v = edgeInputs();
  test::Random rng(seed);
  while (static_cast<int>(v.size()) < count) {
    v.push_back(rng.uniform(-120.0f, 120.0f));
    v.push_back(std::bit_cast<float>(rng.bits()));  // any bit pattern
  }
  while (v.size() % W) v.pop_back();
  return v;
}

template <class Fn>
void expectLanesMatchScalar(const char* name, Fn fn) {
  const std::vector<float> in = mixedInputs(11, 20000);
  for (size_t i = 0; i < in.size(); i += W) {
    const FL r = fn(FL::load(&in[i]));
    for (int k = 0; k < W; ++k) {
      const float s = fn(in[i + k]);
      ASSERT_EQ(test::bitsOf(r[k]), test::bitsOf(s)) << name << "(" << in[i + k] << ")";
    }
  }
}

TEST(Lanes, AbsCopySignMinMaxFollowIeee) {
  EXPECT_EQ(test::bitsOf(absLane(-0.0f)), 0u);
  EXPECT_EQ(absLane(-INFINITY), INFINITY);
  EXPECT_EQ(test::bitsOf(copySign(2.0f, -0.0f)), test::bitsOf(-2.0f));
  EXPECT_EQ(minLane(1.0f, 2.0f), 1.0f);
  EXPECT_EQ(maxLane(1.0f, 2.0f), 2.0f);
  EXPECT_EQ(floorLane(0.0), 0.0);
  EXPECT_EQ(floorLane(-2.5), -3.0);
}

TEST(Lanes, ElementaryFunctionsMatchScalarBitForBit) {
  expectLanesMatchScalar("floor", [](auto x) { return floorLane(x); });
  expectLanesMatchScalar("exp", [](auto x) { return expLane(x); });
  expectLanesMatchScalar("log", [](auto x) { return logLane(x); });
  expectLanesMatchScalar("expm1", [](auto x) { return expm1Lane(x); });
  expectLanesMatchScalar("atan", [](auto x) { return atanLane(x); });
  expectLanesMatchScalar("atan2",
                         [](auto x) { return atan2Lane(x, x * decltype(x)(0.37f) - decltype(x)(1)); });
  expectLanesMatchScalar("sqrt", [](auto x) { return sqrtLane(x); });
}

TEST(Lanes, SnoiseAndDensityMatchScalarBitForBit) {
  test::Random rng(5);
  FogParams fog;
  fog.v0 = {0.3f, -1.2f, 4.0f};
  fog.s0 = 1.7f;
  for (int batch = 0; batch < 20000; ++batch) {
    float x[W], y[W], z[W];
    for (int k = 0; k < W; ++k) {
      const Vec3f p = batch % 2 ? rng.vec3(-50, 50) : rng.vec3(-1.1f, 1.1f);
      x[k] = p.x, y[k] = p.y, z[k] = p.z;
    }
    const Vec3T<FL> v{FL::load(x), FL::load(y), FL::load(z)};
    const FL n = snoise(v), d = density(fog, v);
    for (int k = 0; k < W; ++k) {
      const Vec3f p{x[k], y[k], z[k]};
      ASSERT_EQ(test::bitsOf(n[k]), test::bitsOf(snoise(p))) << p.x << " " << p.y << " " << p.z;
      ASSERT_EQ(test::bitsOf(d[k]), test::bitsOf(density(fog, p)));
    }
  }
}

TEST(Lanes, FacetTracingAndWeightsMatchScalar) {
  test::Random rng(9);
  for (int batch = 0; batch < 20000; ++batch) {
    float x[W], y[W], z[W];
    for (int k = 0; k < W; ++k) {
      const Vec3f d = rng.direction();
      x[k] = d.x, y[k] = d.y, z[k] = d.z;
    }
    const Vec3T<FL> d{FL::load(x), FL::load(y), FL::load(z)};
    const IntLanes<W> facet = traceFacet(d);
    const auto weights = facetWeights(-d, facetSlots<FL>(facet));
    for (int k = 0; k < W; ++k) {
      const Vec3f dk{x[k], y[k], z[k]};
      const int32_t f = traceFacet(dk);
      ASSERT_EQ(facet[k], f);
      const auto ws = facetWeights(-dk, facetSlots<float>(f));
      for (int s = 0; s < kSlotCount; ++s) ASSERT_EQ(test::bitsOf(weights[s][k]), test::bitsOf(ws[s]));
    }
  }
}

}  // namespace
}  // namespace folar
