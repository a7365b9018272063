#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "density.h"
#include "elementary.h"
#include "isa.h"
#include "raymarch.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

const LsmTable& lsmTable() {
  static const LsmTable t = [] {
    LsmParams p;
    p.resolution = 64;
    return buildLsm(p, sigmaSamplesFor({1.0, 2.0}, 64), {2, nullptr});
  }();
  return t;
}

Scene homogeneousScene(double sigma) {
  Scene s = test::group1Scene(24);
  s.sigma = sigma;
  s.fog.alpha = 0.0f;
  return s;
}

// alpha = 0: tau = sigma R (4/3) h^3 for a ray at impact parameter b (h = sqrt(1 - b^2)). The
// trapezoid on a grid not aligned with the chord errs by at most sigma D^2 (2h/12 * 2 + 2 * 2h/8)
// = (5/6) sigma h D^2 (smooth part, f'' = -2 sigma, plus the kinks at both chord ends, where f'
// jumps by 2 sigma h), plus float accumulation.
TEST(Raymarch, HomogeneousTauEqualsTheChordIntegralWithinTheTrapezoidBound) {
  const Scene s = homogeneousScene(2.0);
  const LsmSampler lsm(lsmTable(), 2.0);
  test::Random rng(1);
  RaymarchSettings settings;
  for (int i = 0; i < 300; ++i) {
    const Vec3f eyeDir = rng.direction();  // one draw per statement: operand order is unspecified
    const Vec3f eyeF = eyeDir * rng.uniform(1.5f, 3.0f);
    const Vec3d eye{eyeF.x, eyeF.y, eyeF.z};
    const Vec3f target = rng.vec3(-0.6f, 0.6f);
    const Vec3d dir = normalize(Vec3d{target.x, target.y, target.z} - eye);
    const double b2 = dot(eye, eye) - dot(eye, dir) * dot(eye, dir);
    if (b2 >= 0.98) continue;
    const double h = std::sqrt(1 - b2);
    const MarchResult m = marchRay(s, lsm, eye, dir, 5.0, settings);
    const double exact = s.sigma * 4.0 / 3.0 * h * h * h;
    const double bound = 5.0 / 6.0 * s.sigma * h * settings.step * settings.step + 1e-4 * exact + 1e-6;
    ASSERT_NEAR(m.tau, exact, bound) << "impact parameter " << std::sqrt(b2);
  }
}

// Three samples inside a small particle, the in-scatter sum written out by hand.
TEST(Raymarch, InScatterSumOnAHandComputedThreeStepCase) {
  Scene s = homogeneousScene(1.0);
  s.particles = {Particle{{0, 0, -1.0f}, 0.03f}};      // radius 0.015: samples at t = 0.99, 1.00, 1.01
  s.laser = makeLaserFrame({0.05, 0, -2}, {0, 0, 1});  // 0.05 beside the ray, all samples at z >= 0
  const LsmSampler lsm(lsmTable(), 1.0);
  const Vec3d eye{0, 0, 0}, dir{0, 0, -1};
  RaymarchSettings settings;
  const MarchResult m = marchRay(s, lsm, eye, dir, 5.0, settings);
  // By hand: v = (t - 1) / 0.015 along the axis; Distrib = 1 - v^2; sigma_i = Distrib.
  const float step = 0.01f;
  const float d[3] = {1 - (0.01f / 0.015f) * (0.01f / 0.015f), 1.0f, 1 - (0.01f / 0.015f) * (0.01f / 0.015f)};
  float tau = 0, L = 0, prev = 0;
  for (int k = 0; k < 3; ++k) {
    tau += 0.5f * (prev + d[k]) * step;
    L += d[k] * lsm.radiance(0.05f) * std::exp(-tau) * step;
    prev = d[k];
  }
  tau += 0.5f * prev * step;  // the sample after the particle closes the trapezoid
  EXPECT_NEAR(m.tau, tau, 1e-6f);
  EXPECT_NEAR(m.L, L, 1e-5f * L);
  EXPECT_EQ(m.evaluated, 7);  // the three inside, and one step of margin on each side
  // Move the laser's origin past the particle: the half-line no longer reaches the samples.
  s.laser = makeLaserFrame({0.05, 0, -0.5}, {0, 0, 1});
  EXPECT_EQ(marchRay(s, lsm, eye, dir, 5.0, settings).L, 0.0f);
}

TEST(Raymarch, EmptySpaceSkippingIsBitIdenticalToTheNaiveMarch) {
  Scene s = homogeneousScene(1.0);
  s.fog.alpha = 1.0f;
  s.particles = {Particle{{0, 0, 0}, 2.0f}, Particle{{0.8f, 0.2f, -1.5f}, 1.0f},
                 Particle{{-1.2f, 0.4f, 0.3f}, 0.6f}};
  const LsmSampler lsm(lsmTable(), 1.0);
  test::Random rng(2);
  RaymarchSettings skip, naive;
  naive.skipEmptySpace = false;
  int64_t skipped = 0, all = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3f eyeF = rng.direction() * 2.5f, target = rng.vec3(-1.5f, 1.5f);
    const Vec3d eye{eyeF.x, eyeF.y, eyeF.z};
    const Vec3d dir = normalize(Vec3d{target.x, target.y, target.z} - eye);
    const MarchResult a = marchRay(s, lsm, eye, dir, 5.0, skip), b = marchRay(s, lsm, eye, dir, 5.0, naive);
    ASSERT_EQ(test::bitsOf(a.tau), test::bitsOf(b.tau)) << i;
    ASSERT_EQ(test::bitsOf(a.L), test::bitsOf(b.L)) << i;
    skipped += a.evaluated, all += b.evaluated;
  }
  std::printf("[ raymarch ] skipping evaluates %.1f%% of the naive march's samples\n", 100.0 * skipped / all);
  EXPECT_LT(skipped, all / 2);
}

TEST(Raymarch, IdenticalForOneAndSeveralThreadsInBothColorings) {
  Scene s = homogeneousScene(1.0);
  s.fog.alpha = 1.0f;
  s.width = s.height = 20;
  const LsmSampler lsm(lsmTable(), 1.0);
  for (ColoringMode mode : {ColoringMode::Raw, ColoringMode::Realistic}) {
    s.coloring = mode;
    const ImageF one = renderRaymarch(s, lsm, {}, 1);
    const ImageF three = renderRaymarch(s, lsm, {}, 3);
    for (size_t c = 0; c < 4; ++c)
      ASSERT_EQ(0, std::memcmp(one.channels[c].data(), three.channels[c].data(), one.channels[c].size() * 4));
  }
}

TEST(Raymarch, BackgroundEndsTheMarch) {
  Scene s = homogeneousScene(1.0);
  const LsmSampler lsm(lsmTable(), 1.0);
  const Vec3d eye{0, 0, 3}, dir{0, 0, -1};
  const MarchResult open = marchRay(s, lsm, eye, dir, 5.0, {});
  const MarchResult cut = marchRay(s, lsm, eye, dir, 3.0, {});  // a wall through the centre
  EXPECT_NEAR(cut.tau, 0.5 * open.tau, 1e-3);
}

// The march evaluates its samples through the dispatched lanes in chunks and accumulates tau
// and L in sample order afterwards: under every ISA the bits are those of the sample-by-sample
// scalar march written out here (the march as it was before the kernels).
MarchResult sampleBySample(const Scene& scene, const LsmSampler& lsm, const Vec3d& eye, const Vec3d& dir,
                           double maxDistance, double step) {
  const int64_t lastSample = static_cast<int64_t>(std::floor(maxDistance / step));
  const float sigma = static_cast<float>(scene.sigma), stepF = static_cast<float>(step);
  float tau = 0.0f, L = 0.0f, sigmaPrev = 0.0f;
  for (int64_t i = 0; i <= lastSample; ++i) {
    const double t = static_cast<double>(i) * step;
    const Vec3f x{float(eye.x + dir.x * t), float(eye.y + dir.y * t), float(eye.z + dir.z * t)};
    float sigmaI = 0.0f;
    for (const Particle& p : scene.particles)
      sigmaI += sigma * density(scene.fog, (x - p.center) / (0.5f * p.size));
    tau += 0.5f * (sigmaPrev + sigmaI) * stepF;
    const Vec3f inLaser = scene.laser.pointToLaser(x);
    if (sigmaI > 0.0f && inLaser.z >= 0.0f)
      L += sigmaI * lsm.radiance(std::sqrt(inLaser.x * inLaser.x + inLaser.y * inLaser.y)) * expLane(-tau) *
           stepF;
    sigmaPrev = sigmaI;
  }
  return {tau, L, lastSample + 1};
}

TEST(Raymarch, LanesInEveryIsaGiveTheSampleBySampleBits) {
  Scene s = homogeneousScene(1.0);
  s.fog.alpha = 1.0f;
  s.particles = {Particle{{0, 0, 0}, 2.0f}, Particle{{0.3f, 0.1f, -0.2f}, 1.2f},
                 Particle{{-0.4f, 0, 0.3f}, 0.8f}};
  const LsmSampler lsm(lsmTable(), 1.0);
  for (Isa isa : supportedIsas()) {
    setIsa(isa);
    test::Random rng(4);
    for (int i = 0; i < 60; ++i) {
      const Vec3f e = rng.direction() * rng.uniform(1.5f, 3.0f), target = rng.vec3(-0.6f, 0.6f);
      const Vec3d eye{e.x, e.y, e.z};
      const Vec3d dir = normalize(Vec3d{target.x, target.y, target.z} - eye);
      const MarchResult want = sampleBySample(s, lsm, eye, dir, 5.0, 0.01);
      for (bool skip : {true, false}) {
        RaymarchSettings settings;
        settings.skipEmptySpace = skip;
        const MarchResult got = marchRay(s, lsm, eye, dir, 5.0, settings);
        ASSERT_EQ(test::bitsOf(got.tau), test::bitsOf(want.tau)) << isaName(isa) << " ray " << i;
        ASSERT_EQ(test::bitsOf(got.L), test::bitsOf(want.L)) << isaName(isa) << " ray " << i;
      }
    }
  }
  setIsa(Isa::Auto);
}

}  // namespace
}  // namespace folar

namespace folar {
namespace {

// The work estimate the CLI checks before rendering is close to what the march evaluates: within
// 10% for one particle and for ten, and it scales with the particle count.
TEST(Raymarch, WorkEstimateIsWithinTenPercentOfTheDensityEvaluations) {
  const LsmSampler lsm(lsmTable(), 1.0);
  for (int particles : {1, 10}) {
    Scene s = homogeneousScene(1.0);
    s.width = s.height = 40;
    s.particles.assign(particles, Particle{{0, 0, 0}, 2.0f});
    RaymarchSettings settings;
    RaymarchStats stats;
    renderRaymarch(s, lsm, settings, 2, &stats);
    const double actual = double(stats.samples) * particles;
    const double estimate = double(estimateRaymarchWork(s, {monoView(s)}, settings));
    EXPECT_NEAR(estimate / actual, 1.0, 0.1) << particles << " particles";
    settings.workLimit = static_cast<int64_t>(estimate / 2);
    EXPECT_THROW(renderRaymarch(s, lsm, settings, 2), InputError);
  }
}

}  // namespace
}  // namespace folar
