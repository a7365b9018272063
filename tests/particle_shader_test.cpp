// The classic particle fog's fragment stage (raster/particle_shader.h): the card's optical depth
// and laser light from its own formulas, written out here in double, and its two defining
// properties: the pattern lives in the quad's (u, v) and nothing else about the view matters.
#include "particle_shader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

const test::TestTables& tables() {
  static const test::TestTables t = test::buildTestTables(16, 32);
  return t;
}

struct Setup {
  LsmSampler lsm{tables().lsm, 1.0};
  ParticleScene scene;
  Setup() {
    scene.sigma = 1.0f;
    scene.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
    scene.lsm = &lsm;
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}

// The card's axes for a particle at c seen along -z with up +y (right = +x, up = +y).
const Vec3f kRight{1, 0, 0}, kUp{0, 1, 0};

TEST(ParticleShader, OpticalDepthIsSigmaTimesTheSliceDensityTimesTheSpheresChord) {
  const ParticleScene& s = setup().scene;
  test::Random rng(3);
  const Vec3f c{0.2f, -0.1f, 0.05f};
  const float radius = 0.8f;
  for (int i = 0; i < 500; ++i) {
    const float u = rng.uniform(-1.2f, 1.2f);
    const float v = rng.uniform(-1.2f, 1.2f);
    const Vec3f frag = c + kRight * (u * radius) + kUp * (v * radius);
    const RawFragment<float> got = particleFragment(s, frag, c, radius, kRight, kUp);
    // Expected, in double from the same (u, v) the shader sees.
    const double su = double(dot(frag - c, kRight) / radius), sv = double(dot(frag - c, kUp) / radius);
    const double r2 = su * su + sv * sv;
    const double d = density(s.fog, Vec3f{float(su), float(sv), 0.0f});
    const double tau = r2 < 1 ? 1.0 * d * 2 * radius * std::sqrt(1 - r2) : 0.0;
    ASSERT_NEAR(got.tau, tau, 1e-5 * (1 + tau)) << u << " " << v;
    if (r2 >= 1) {
      ASSERT_EQ(got.tau, 0.0f);
    }
    // L = L_sigma(x) (1 - exp(-tau)) where laser-space z >= 0.
    const Vec3f q = s.laser.pointToLaser(frag);
    const double lit = q.z >= 0 ? double(s.lsm->radiance(std::sqrt(q.x * q.x + q.y * q.y))) : 0.0;
    const double L = lit * (1 - std::exp(-tau));
    // 1 - exp(-tau) in float loses relative precision for small tau: its absolute error is a few
    // float ulps of 1, so the bound is relative plus lit * 2^-21.
    ASSERT_NEAR(got.L, L, 1e-5 * L + lit * 4.8e-7) << u << " " << v;
  }
  // At the card's centre the chord is the diameter: tau = sigma * Density(0) * 2R.
  const RawFragment<float> centre = particleFragment(s, c, c, radius, kRight, kUp);
  EXPECT_FLOAT_EQ(centre.tau, density(s.fog, Vec3f{0, 0, 0}) * 2 * radius);
}

TEST(ParticleShader, NoLightBehindTheLasersOrigin) {
  const ParticleScene& s = setup().scene;
  const Vec3f c{-0.31f, -0.252f, 0.0f};
  const RawFragment<float> front =
      particleFragment(s, Vec3f{-0.3f, -0.25f, 0.01f}, c, 0.5f, kRight, Vec3f{0, 0, 1});
  const RawFragment<float> behind =
      particleFragment(s, Vec3f{-0.3f, -0.25f, -0.01f}, c, 0.5f, kRight, Vec3f{0, 0, 1});
  EXPECT_GT(front.L, 0);
  EXPECT_GT(behind.tau, 0);
  EXPECT_EQ(behind.L, 0);
}

TEST(ParticleShader, ThePatternDependsOnlyOnTheQuadCoordinates) {
  // The same (u, v) on a card turned by 90 degrees about its normal (axes (up, -right)) and
  // moved elsewhere gives the same optical depth: the pattern is glued to the card.
  const ParticleScene& s = setup().scene;
  test::Random rng(11);
  const Vec3f c0{0, 0, 0}, c1{1.5f, -0.75f, 0.25f};
  const Vec3f right1{0, 1, 0}, up1{-1, 0, 0};
  for (int i = 0; i < 200; ++i) {
    const float u = rng.uniform(-0.9f, 0.9f);
    const float v = rng.uniform(-0.9f, 0.9f);
    const RawFragment<float> a = particleFragment(s, c0 + kRight * u + kUp * v, c0, 1.0f, kRight, kUp);
    const RawFragment<float> b = particleFragment(s, c1 + right1 * u + up1 * v, c1, 1.0f, right1, up1);
    ASSERT_NEAR(a.tau, b.tau, 1e-5f * (1 + a.tau));
  }
}

TEST(ParticleShader, LanesGiveTheScalarBits) {
  const ParticleScene& s = setup().scene;
  using FL = FloatLanes<8>;
  test::Random rng(5);
  const Vec3f c{0.1f, 0.2f, 0.3f};
  float x[8], y[8], z[8];
  for (int k = 0; k < 8; ++k) {
    const Vec3f p = c + rng.vec3(-0.8f, 0.8f);
    x[k] = p.x, y[k] = p.y, z[k] = p.z;
  }
  const Vec3f right = normalize(Vec3f{1, 0.2f, 0}), up = normalize(cross(Vec3f{0, 0, 1}, right));
  const RawFragment<FL> lanes = particleFragment(s, Vec3T<FL>{FL::load(x), FL::load(y), FL::load(z)},
                                                 Vec3T<FL>(c), FL(0.9f), Vec3T<FL>(right), Vec3T<FL>(up));
  for (int k = 0; k < 8; ++k) {
    const RawFragment<float> one = particleFragment(s, Vec3f{x[k], y[k], z[k]}, c, 0.9f, right, up);
    EXPECT_EQ(test::bitsOf(one.tau), test::bitsOf(lanes.tau[k])) << k;
    EXPECT_EQ(test::bitsOf(one.L), test::bitsOf(lanes.L[k])) << k;
  }
}

}  // namespace
}  // namespace folar
