#include "density.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "density_image.h"
#include "isa.h"
#include "test_util.h"

namespace folar {
namespace {

TEST(Density, DistribIsIntensityTimesOneMinusRadiusSquared) {
  FogParams fog;
  fog.intensity = 2.5f;
  EXPECT_EQ(distrib(fog, Vec3f{0, 0, 0}), 2.5f);
  EXPECT_EQ(distrib(fog, Vec3f{0.5f, 0, 0}), 2.5f * 0.75f);
  EXPECT_EQ(distrib(fog, Vec3f{0, 1, 0}), 0.0f);
  EXPECT_EQ(distrib(fog, Vec3f{0, 0, -3}), 0.0f);
}

TEST(Density, AlphaZeroMeansTextureOne) {
  FogParams fog;
  fog.alpha = 0.0f;
  test::Random rng(1);
  for (int i = 0; i < 10000; ++i) {
    const Vec3f v = rng.vec3(-1, 1);
    ASSERT_EQ(texture(fog, v), 1.0f);
    ASSERT_EQ(density(fog, v), distrib(fog, v));
  }
}

TEST(Density, TextureIsClampedToZeroTwoAndAveragesOne) {
  FogParams fog;
  fog.alpha = 4.0f;  // large enough to hit both clamps
  test::Random rng(2);
  bool hitZero = false, hitTwo = false;
  for (int i = 0; i < 100000; ++i) {
    const float t = texture(fog, rng.vec3(-20, 20));
    ASSERT_GE(t, 0.0f);
    ASSERT_LE(t, 2.0f);
    hitZero |= t == 0.0f;
    hitTwo |= t == 2.0f;
  }
  EXPECT_TRUE(hitZero && hitTwo);
  fog.alpha = 1.0f;
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) sum += texture(fog, rng.vec3(-50, 50));
  std::printf("[ stats    ] Texture mean %.5f (alpha 1)\n", sum / n);
  EXPECT_NEAR(sum / n, 1.0, 0.01);
}

// docs/method.md section 1's reading of the fBm: amplitude 0.5^i, frequency 2^i, i = 1..5 (Quilez).
// The other reading of "s^-i v" (frequency 2^-i) gives a different function: tested apart.
TEST(Density, FbmHalvesAmplitudeAndDoublesFrequency) {
  test::Random rng(3);
  int differsFromLowFrequencyReading = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3f p = rng.vec3(-5, 5);
    float expected = 0, lowFrequency = 0;
    for (int o = 1; o <= 5; ++o) {
      expected += std::ldexp(1.0f, -o) * snoise(p * std::ldexp(1.0f, o));
      lowFrequency += std::ldexp(1.0f, -o) * snoise(p * std::ldexp(1.0f, -o));
    }
    ASSERT_EQ(test::bitsOf(fbm(p)), test::bitsOf(expected));
    differsFromLowFrequencyReading += std::fabs(fbm(p) - lowFrequency) > 1e-3f;
  }
  EXPECT_GT(differsFromLowFrequencyReading, 1900);
}

TEST(Density, TextureUsesScaleAndOffset) {
  FogParams fog;
  fog.s0 = 3.0f;
  fog.v0 = {1.5f, -2.0f, 0.25f};
  const Vec3f v{0.2f, 0.1f, -0.4f};
  const float expected = std::clamp(fbm(v * 3.0f + Vec3f{1.5f, -2.0f, 0.25f}) + 1.0f, 0.0f, 2.0f);
  EXPECT_EQ(test::bitsOf(texture(fog, v)), test::bitsOf(expected));
}

TEST(Density, DoubleEvaluationAgreesWithFloat) {
  FogParams fog;
  test::Random rng(4);
  double maxDiff = 0;
  for (int i = 0; i < 100000; ++i) {
    const Vec3f v = rng.vec3(-1, 1);
    maxDiff = std::max(maxDiff, std::fabs(density(fog, Vec3d{v.x, v.y, v.z}) - density(fog, v)));
  }
  EXPECT_LT(maxDiff, 1e-5);
}

TEST(DensitySlice, PixelsAreTheDensityAtTheirPosition) {
  FogParams fog;
  fog.v0 = {0.5f, 0.0f, 0.0f};
  const int n = 37;                // not a multiple of the lane width
  for (Isa isa : supportedIsas())  // the slice goes through the dispatched lanes
    for (SlicePlane plane : {SlicePlane::XY, SlicePlane::XZ, SlicePlane::YZ}) {
      setIsa(isa);
      const ImageF img = densitySlice(fog, plane, n, 1);
      for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
          const float a = ((c + 0.5f) / n - 0.5f) * 2.5f, b = (0.5f - (r + 0.5f) / n) * 2.5f;
          const Vec3f v = plane == SlicePlane::XY   ? Vec3f{a, b, 0}
                          : plane == SlicePlane::XZ ? Vec3f{a, 0, b}
                                                    : Vec3f{0, a, b};
          ASSERT_EQ(test::bitsOf(img.at(0, c, r)), test::bitsOf(density(fog, v)));
          ASSERT_EQ(test::bitsOf(img.at(1, c, r)), test::bitsOf(texture(fog, v)));
          ASSERT_EQ(test::bitsOf(img.at(2, c, r)), test::bitsOf(distrib(fog, v)));
          ASSERT_EQ(img.at(3, c, r), 1.0f);
        }
      setIsa(Isa::Auto);
    }
}

TEST(DensitySlice, IdenticalForAnyThreadCount) {
  FogParams fog;
  const ImageF one = densitySlice(fog, SlicePlane::XZ, 64, 1);
  for (int threads : {2, 3, 8}) {
    const ImageF many = densitySlice(fog, SlicePlane::XZ, 64, threads);
    for (size_t c = 0; c < one.channels.size(); ++c)
      ASSERT_EQ(0, std::memcmp(one.channels[c].data(), many.channels[c].data(), one.channels[c].size() * 4));
  }
}

}  // namespace
}  // namespace folar
