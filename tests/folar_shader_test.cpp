// The FOLAR fragment stage, step by step (docs/method.md section 4), and docs/method.md section 6's exact
// tests of the lookup chain.
#include "folar_shader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>

#include "coloring.h"
#include "ilsm.h"
#include "lsm.h"
#include "raymap.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

glm::dvec3 g(const Vec3f& v) { return {v.x, v.y, v.z}; }
Vec3f f3(const glm::dvec3& v) { return {float(v.x), float(v.y), float(v.z)}; }

// Tables at small resolutions, shared by the tests.
struct Tables {
  test::TestTables noisyTables = test::buildTestTables(64, 32);
  RaymapTable& noisy = noisyTables.raymap;
  RaymapTable smooth = buildRaymap(
      [] {
        RaymapParams p;
        p.resolution = 64;
        p.fog.alpha = 0;
        return p;
      }(),
      {2, nullptr});
  LsmTable& lsm = noisyTables.lsm;
  IlsmTable& ilsm = noisyTables.ilsm;
};
const Tables& tables() {
  static const Tables t;
  return t;
}

TEST(RayOffset, PointsFromTheCentreToTheRaysNearestPoint) {
  test::Random rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3f eye = rng.vec3(-3, 3), fragment = rng.vec3(-1, 1), centre = rng.vec3(-0.5f, 0.5f);
    const RayOffset<float> r = rayOffset(eye, fragment, centre);
    // Brute force in double: the ray's point nearest the centre.
    const glm::dvec3 e = g(eye), w = glm::normalize(g(fragment) - e), c = g(centre);
    const glm::dvec3 nearest = e + w * glm::dot(c - e, w);
    EXPECT_NEAR(glm::distance(g(centre + r.v), nearest), 0.0, 2e-5);
    EXPECT_NEAR(glm::dot(g(r.v), g(r.d)), 0.0, 2e-5);
    // The thesis's o = -v would put the point on the other side of the centre.
    if (glm::length(nearest - c) > 0.05) {
      EXPECT_GT(glm::distance(g(centre - r.v), nearest), 0.09);
    }
  }
}

TEST(GroupCoords, AlongAGroupDirectionAreTheGroupsRightAndUpComponents) {
  for (int k = 0; k < kGroupCount; ++k) {
    const GroupFrame& fr = groupFrames()[k];
    const Vec3f v = fr.right * 0.3f + fr.up * -0.45f;
    const GroupCoords<float> c = groupCoords(fr.n, v, 1.0f, k);
    EXPECT_NEAR(c.a, 0.3f, 1e-6f) << k;
    EXPECT_NEAR(c.b, -0.45f, 1e-6f) << k;
  }
}

// docs/method.md section 6 (a): with alpha = 0 every fragment's tau_n is (4/3) h^3 of its own ray, h = sqrt(1
// - |v/R|^2), within the bilinear error: bilinear values lie between the texel corners', each (4/3)
// h_corner^3 within the midpoint bound h step^2 / 6 (tested in raymap_test).
TEST(LookupChain, AlphaZeroTauIsTheChordIntegralOfTheFragmentsOwnRay) {
  const RaymapSampler sampler(tables().smooth);
  const int n = sampler.resolution();
  test::Random rng(2);
  int checked = 0;
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3f eyeDir = rng.direction();  // one draw per declarator: operand order is unspecified
    const Vec3f eye = eyeDir * rng.uniform(1.5f, 4.0f), fragment = rng.vec3(-0.9f, 0.9f);
    const float radius = 1.0f;
    const RayOffset<float> ray = rayOffset(eye, fragment, Vec3f{0, 0, 0});
    const double rho2 = dot(ray.v, ray.v);
    if (rho2 >= 0.95) continue;
    const auto s = sampleFacets(sampler, ray, radius);
    const double h = std::sqrt(1 - rho2), exact = 4.0 / 3.0 * h * h * h;
    // Corners of the texel square around |v|: the extremes of (4/3) h^3 over radius +-1.5 texels.
    const double texel = 2.5 / n * std::sqrt(2.0) * 1.01;
    const double rhoLo = std::max(0.0, std::sqrt(rho2) - texel),
                 rhoHi = std::min(1.0, std::sqrt(rho2) + texel);
    const double hiValue = 4.0 / 3.0 * std::pow(1 - rhoLo * rhoLo, 1.5),
                 loValue = 4.0 / 3.0 * std::pow(1 - rhoHi * rhoHi, 1.5);
    const double slack = 0.02 * 0.02 / 6 + 1e-6;
    ASSERT_GE(s.tau, loValue - slack) << "rho " << std::sqrt(rho2);
    ASSERT_LE(s.tau, hiValue + slack) << "rho " << std::sqrt(rho2);
    worst = std::max(worst, std::fabs(s.tau - exact));
    ++checked;
  }
  std::printf("[ chain    ] alpha 0: %d fragments, max |tau_n - (4/3)h^3| = %.3g\n", checked, worst);
  EXPECT_GT(checked, 10000);
}

// Step 4's world optical thickness is sigma R tau_n: the normalised chord integral scaled by the
// particle's radius (and the density). With alpha = 0 and R = 1.5 the fragment's tau is
// sigma R (4/3) h^3; dropping R (or using R^2) is off by 1.5x (2.25x), far outside the bound.
TEST(LookupChain, TauScalesWithTheParticlesRadius) {
  const RaymapSampler raymap(tables().smooth);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  FolarScene scene;
  scene.sigma = 0.7f;
  scene.fog.alpha = 0;
  scene.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  scene.raymap = &raymap, scene.lsm = &lsm, scene.ilsm = &ilsm;
  test::Random rng(3);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const float radius = 1.5f;
    const Vec3f eye = rng.direction() * 5.0f, fragment = rng.vec3(-1.2f, 1.2f);
    const RayOffset<float> ray = rayOffset(eye, fragment, Vec3f{0, 0, 0});
    const double b2 = dot(ray.v, ray.v) / (radius * radius);
    if (b2 >= 0.9) continue;
    const double h = std::sqrt(1 - b2), exact = 0.7 * radius * 4.0 / 3.0 * h * h * h;
    const RawFragment<float> f = folarFragment(scene, eye, fragment, Vec3f{0, 0, 0}, radius, INFINITY);
    ASSERT_NEAR(f.tau, exact, 0.02 * exact + 1e-3) << "b^2 " << b2;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

// docs/method.md section 6 (b): with noise, w exactly a group direction and v at a texel centre: steps 2-4
// return that texel (the other vertices are 1.05 > 0.99 away, so their weights are 0). A mirrored ju (iu x w)
// reads the mirrored texel and fails by 0.1 or more somewhere in every group.
TEST(LookupChain, AlongAGroupDirectionATexelCentreReturnsThatTexel) {
  const RaymapTable& t = tables().noisy;
  const RaymapSampler sampler(t);
  const int n = t.resolution();
  for (int k = 0; k < kGroupCount; ++k) {
    const GroupFrame& fr = groupFrames()[k];
    double mirroredWorst = 0;
    for (int r = 4; r < n - 4; r += 3)
      for (int c = 4; c < n - 4; c += 3) {
        const float a = raymapTexelCoord(c, n), b = raymapTexelCoord(n - 1 - r, n);
        const Vec3f v = fr.right * a + fr.up * b;
        RayOffset<float> ray{-fr.n, fr.n, v};
        const auto s = sampleFacets(sampler, ray, 1.0f);
        ASSERT_NEAR(s.tau, t.tau(k, c, r), 2e-5f) << "group " << k << " texel " << c << "," << r;
        ASSERT_NEAR(s.r, t.halfLength(k, c, r), 2e-5f);
        mirroredWorst = std::max(mirroredWorst, double(std::fabs(t.tau(k, n - 1 - c, r) - t.tau(k, c, r))));
      }
    EXPECT_GT(mirroredWorst, 0.1) << "group " << k;
  }
}

// docs/method.md section 6 (c): with noise and a view within 1 degree of a group direction, tau_n matches a
// fine integral of the fragment's own ray (Density<double>, 4000 steps) within "about 0.02" (an independent
// implementation): the ray leaves the texel's line by up to h sin(1 degree) = 0.017 R; measured worst 0.0199
// and 0.0266 on two different draws of 600 fragments, so the test allows 0.03 plus the chord's own midpoint
// error.
TEST(LookupChain, NearAGroupDirectionTauMatchesAFineIntegralOfTheOwnRay) {
  const RaymapSampler sampler(tables().noisy);
  FogParams fog;
  test::Random rng(3);
  double worst = 0;
  int checked = 0;
  for (int i = 0; i < 600; ++i) {
    const int k = i % kGroupCount;
    const GroupFrame& fr = groupFrames()[k];
    // A direction within 1 degree of n_k.
    const double angle = 0.0174533 * rng.unit();
    const glm::dvec3 axis = glm::normalize(glm::cross(g(fr.n), g(rng.direction())));
    const glm::dvec3 w =
        glm::normalize(g(fr.n) * std::cos(angle) + glm::cross(axis, g(fr.n)) * std::sin(angle));
    const double oa = rng.uniform(-0.8f, 0.8f), ob = rng.uniform(-0.8f, 0.8f);  // drawn in a fixed order
    const glm::dvec3 offset = g(fr.right) * oa + g(fr.up) * ob;
    const glm::dvec3 v = offset - w * glm::dot(offset, w);
    if (glm::dot(v, v) > 0.8) continue;
    RayOffset<float> ray{f3(-w), f3(w), f3(v)};
    const auto s = sampleFacets(sampler, ray, 1.0f);
    const double h = std::sqrt(1 - glm::dot(v, v));
    const int steps = 4000;
    double sum = 0;
    for (int m = 0; m < steps; ++m) {
      const double t = -h + (m + 0.5) * 2 * h / steps;
      const glm::dvec3 p = v + w * t;
      sum += density(fog, Vec3d{p.x, p.y, p.z});
    }
    const double fine = sum * 2 * h / steps;
    worst = std::max(worst, std::fabs(s.tau - fine));
    ASSERT_NEAR(s.tau, fine, 0.03 + h * 0.02 * 0.02) << "group " << k;
    ++checked;
  }
  std::printf("[ chain    ] within 1 degree of a group: %d fragments, max |tau_n - fine| = %.4f\n", checked,
              worst);
  EXPECT_GT(checked, 300);
}

TEST(ChordRange, SwappedBoundsClampBetweenBackgroundAndEye) {
  const RayRange<float> free = chordRange(0.5f, 3.0f, INFINITY);
  EXPECT_EQ(free.tMin, -0.5f);
  EXPECT_EQ(free.tMax, 0.5f);
  const RayRange<float> eyeInside = chordRange(0.5f, 0.2f, INFINITY);
  EXPECT_EQ(eyeInside.tMax, 0.2f);
  const RayRange<float> wall = chordRange(0.5f, 3.0f, 0.1f);
  EXPECT_EQ(wall.tMin, -0.1f);
  // The literal reading clamp(x, r_cam, -r_bg) with Cg's clamp returns r_cam for both ends:
  // an empty range whatever the chord, which is why the bounds are swapped (docs/method.md section 4 step 6).
  EXPECT_EQ(cg::clamp(-0.5f, 3.0f, -INFINITY), cg::clamp(0.5f, 3.0f, -INFINITY));
}

TEST(HalfLine, ClipsTheRangeToLaserSpaceZAtLeastZero) {
  LaserRay<float> ray{};
  ray.p = {0.1f, 0.0f, 0.2f};
  ray.d = {0.0f, 0.6f, 0.8f};
  RayRange<float> r = clipToHalfLine(RayRange<float>{-1.0f, 1.0f}, ray);
  EXPECT_FLOAT_EQ(r.tMin, -0.25f);  // z = 0.2 + 0.8 t >= 0
  EXPECT_EQ(r.tMax, 1.0f);
  ray.d = {0.0f, 0.6f, -0.8f};
  r = clipToHalfLine(RayRange<float>{-1.0f, 1.0f}, ray);
  EXPECT_FLOAT_EQ(r.tMax, 0.25f);
  ray.d = {0.0f, 1.0f, 0.0f};
  ray.p.z = -0.1f;
  r = clipToHalfLine(RayRange<float>{-1.0f, 1.0f}, ray);
  EXPECT_GT(r.tMin, r.tMax);  // entirely behind the laser's origin: empty
}

// Step 7 before steps 8-10: the half-line clips the lit range first, and the nearest lit point,
// Q and A use the clipped range. Here the ray passes the laser's line behind its origin (z < 0)
// while its chord reaches into z > 0: with the clip first the nearest lit point is the clipped
// end (z = 0), L is positive, and it differs from the range used unclipped in steps 8-10.
TEST(HalfLine, TheClippedRangeFeedsTheNearestPointAndTheIntegral) {
  const RaymapSampler raymap(tables().noisy);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  FolarScene scene;
  scene.sigma = 1.0f;
  scene.laser = makeLaserFrame({0, 0, 0.3}, {0, 0, 1});  // origin inside the particle
  scene.raymap = &raymap, scene.lsm = &lsm, scene.ilsm = &ilsm;
  // The eye looks along +z tilted, so the chord runs from z < 0.3 (behind the origin) to beyond.
  const Vec3f eye{0.05f, 0.02f, -3.0f}, fragment{0.0f, 0.0f, 0.0f}, centre{0, 0, 0};
  const RawFragment<float> f = folarFragment(scene, eye, fragment, centre, 1.0f, INFINITY);
  // The same steps with the range left unclipped for steps 8-10.
  const RayOffset<float> ray = rayOffset(eye, fragment, centre);
  const auto facets = sampleFacets(raymap, ray, 1.0f);
  const float tau = scene.sigma * facets.tau, r = facets.r;
  const LaserRay<float> lr = laserRay(scene.laser, fragment, ray.d);
  const RayRange<float> full = chordRange(r, length(eye - fragment), INFINITY);
  const RayRange<float> clipped = clipToHalfLine(full, lr);
  ASSERT_TRUE(clipped.tMin > full.tMin || clipped.tMax < full.tMax);  // the clip removes part of the chord
  ASSERT_LT(clipped.tMin, clipped.tMax);
  const float x = laserDistance(lr);
  auto lightWith = [&](const RayRange<float>& range) {
    const Vec3f nIn = fragment + ray.d * nearestLitOffset(range, lr);
    return integratedRadiance(scene, range, lr, x) * laserAttenuation(scene, range, lr) * tau *
           density(scene.fog, nIn - centre);
  };
  EXPECT_GT(f.L, 0.0f);
  EXPECT_EQ(test::bitsOf(f.L), test::bitsOf(lightWith(clipped)));
  EXPECT_GT(std::fabs(lightWith(full) - f.L), 0.05f * f.L)
      << "the two readings must differ here for the test to tell them apart";
}

TEST(LaserDistance, EqualsTheSkewLineDistance) {
  test::Random rng(4);
  const LaserFrame laser = makeLaserFrame({-0.31, -0.252, 0}, {0, 0, 1});
  for (int i = 0; i < 1000; ++i) {
    const Vec3f m = rng.vec3(-1, 1), d = rng.direction();
    const LaserRay<float> ray = laserRay(laser, m, d);
    const glm::dvec3 o(-0.31, -0.252, 0), a(0, 0, 1), pm = g(m), dd = g(d);
    const glm::dvec3 nrm = glm::cross(a, dd);
    const double exact = std::fabs(glm::dot(pm - o, nrm)) / glm::length(nrm);
    EXPECT_NEAR(laserDistance(ray), exact, 2e-5);
  }
  // Exactly parallel: the distance of M from the laser axis.
  const LaserRay<float> parallel = laserRay(laser, Vec3f{0.1f, 0.2f, 0.3f}, Vec3f{0, 0, -1});
  EXPECT_NEAR(laserDistance(parallel), std::hypot(0.41, 0.452), 1e-6);
  EXPECT_EQ(parallel.q, 0.0f);
}

// docs/method.md section 4 step 9's reading of eq. 35: the point is p + (lin - c) d, the lit point nearest
// the laser.
TEST(NearestLitPoint, IsTheLitPointClosestToTheLaserLine) {
  test::Random rng(5);
  const LaserFrame laser = makeLaserFrame({0, 0, 0}, {0, 0, 1});
  int mixedOriginsWrong = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3f m = rng.vec3(-1, 1), d = rng.direction();
    const LaserRay<float> ray = laserRay(laser, m, d);
    const RayRange<float> range{rng.uniform(-1, 0), rng.uniform(0, 1)};
    const float tIn = nearestLitOffset(range, ray);
    auto xyDistance = [&](double t) { return std::hypot(m.x + t * d.x, m.y + t * d.y); };
    double best = 1e9, bestT = 0;
    for (int k = 0; k <= 20000; ++k) {
      const double t = range.tMin + (range.tMax - range.tMin) * k / 20000.0;
      if (xyDistance(t) < best) best = xyDistance(t), bestT = t;
    }
    EXPECT_NEAR(tIn, bestT, 2e-4 + 1e-3 * std::fabs(range.tMax - range.tMin));
    // Eq. 35 as printed: M + lin d, lin = clamp(0, c + tMin, c + tMax) taken as an offset from M.
    const float c = -ray.negC;
    const float literal = cg::clamp(0.0f, c + range.tMin, c + range.tMax);
    mixedOriginsWrong += std::fabs(literal - bestT) > 0.01;
  }
  EXPECT_GT(mixedOriginsWrong, 200);
}

FolarScene makeScene(const RaymapSampler& raymap, const LsmSampler& lsm, const IlsmSampler& ilsm) {
  FolarScene s;
  s.sigma = 1.0f;
  s.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  s.raymap = &raymap;
  s.lsm = &lsm;
  s.ilsm = &ilsm;
  return s;
}

// A ray turning parallel to the laser: Q reaches its s -> 0 limit continuously, and everything
// stays finite. Default-resolution light scattering tables (only sigma = 1's samples): at the
// tests' 32-sample resolution the two models agree only within 43%.
TEST(IntegratedRadiance, ApproachesTheParallelLimitContinuously) {
  LsmParams lp;
  IlsmParams ip;
  ip.lsm = lp;
  const LsmTable lsmTable = buildLsm(lp, sigmaSamplesFor({1.0}, lp.resolution), {2, nullptr});
  const IlsmTable ilsmTable = buildIlsm(ip, sigmaSamplesFor({1.0}, ip.resolution), {2, nullptr});
  const RaymapSampler raymap(tables().noisy);
  const LsmSampler lsm(lsmTable, 1.0);
  const IlsmSampler ilsm(ilsmTable, 1.0);
  const FolarScene scene = makeScene(raymap, lsm, ilsm);
  const Vec3f m{0.05f, 0.1f, 0.3f};
  const RayRange<float> range{-0.4f, 0.3f};
  for (double angle :
       {1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1.0001e-4, 0.9999e-4, 3e-5, 1e-5, 1e-6, 1e-7, 0.0}) {
    const Vec3f d = f3(glm::dvec3(std::sin(angle), 0, -std::cos(angle)));
    const LaserRay<float> ray = laserRay(scene.laser, m, d);
    const float x = laserDistance(ray);
    const float value = integratedRadiance(scene, range, ray, x);
    ASSERT_TRUE(std::isfinite(value)) << angle;
    // The limit for this ray's own q (q is p's component along dXY: it depends on the direction
    // in which dXY vanishes, and is 0 by convention when dXY is exactly 0).
    const float limit = (range.tMax - range.tMin) * lsm.radiance(std::sqrt(x * x + ray.q * ray.q)) *
                        std::exp(-scene.sigma * std::fabs(ray.q));
    if (angle <= 1e-2) {
      EXPECT_NEAR(value / limit, 1.0, 0.01) << "angle " << angle;
    }
  }
  // Across the switch the two forms differ by the tables' own consistency (0.34% measured).
  auto at = [&](double angle) {
    const LaserRay<float> ray =
        laserRay(scene.laser, m, f3(glm::dvec3(std::sin(angle), 0, -std::cos(angle))));
    return integratedRadiance(scene, range, ray, laserDistance(ray));
  };
  EXPECT_NEAR(at(1.0001e-4) / at(0.9999e-4), 1.0, 0.006);
}

// Issue 14's root cause, at the fragment stage: Q = (Lx(lmax s) - Lx(lmin s)) / s taken as the
// difference of two lookups went negative (and so L, and ln L NaN) where both ends lie on one side
// of the laser's nearest point past the beam core, L saturated. Random rays and ranges through a
// fog of sigma 5 (the shipped scenes' failing density): Q is never negative. (Its accuracy against
// the double lookups: IlsmSampler.IncreaseIsNeverNegativeAndMatchesTheDoubleLookups...)
TEST(IntegratedRadiance, NeverNegativeWhereTheDifferenceOfTwoLookupsIs) {
  const double sigma = 5.0;
  IlsmParams ip;
  ip.resolution = 32;
  ip.lsm.resolution = 32;
  const IlsmTable ilsmTable = buildIlsm(ip, sigmaSamplesFor({sigma}, ip.resolution), {2, nullptr});
  const RaymapSampler raymap(tables().noisy);
  const LsmSampler lsm(tables().lsm, 1.0);  // only the s -> 0 limit reads it
  const IlsmSampler ilsm(ilsmTable, sigma);
  FolarScene scene = makeScene(raymap, lsm, ilsm);
  scene.sigma = float(sigma);
  test::Random rng(9);
  int differenceNegative = 0, oneSide = 0;
  for (int i = 0; i < 40000; ++i) {
    const Vec3f m = rng.vec3(-1, 1), d = rng.direction();
    const float t0 = rng.uniform(-1, 1), t1 = rng.uniform(-1, 1);
    const RayRange<float> range{std::min(t0, t1), std::max(t0, t1)};
    const LaserRay<float> ray = laserRay(scene.laser, m, d);
    if (ray.s < kParallelSine) continue;
    const float x = laserDistance(ray);
    const float value = integratedRadiance(scene, range, ray, x);
    ASSERT_GE(value, 0.0f) << i;
    const float muLo = ray.q + range.tMin * ray.s, muHi = ray.q + range.tMax * ray.s;
    const float ux = coordOfX(x);
    differenceNegative += (ilsm.integratedAt(ux, muHi) - ilsm.integratedAt(ux, muLo)) < 0;
    oneSide += (muLo > 0) == (muHi > 0);
  }
  std::printf(
      "[ radiance ] one side of the laser: %d ranges; the difference of two lookups is negative at %d\n",
      oneSide, differenceNegative);
  EXPECT_GT(differenceNegative, 0);  // the form this replaces fails here
}

TEST(Attenuation, ThesisFormIsUnboundedNearParallelScaledFormIsNot) {
  const RaymapSampler raymap(tables().noisy);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  FolarScene scene = makeScene(raymap, lsm, ilsm);
  const RayRange<float> range{-0.4f, 0.3f};
  // A ray 1e-3 rad from the laser, on the side where c is large and negative.
  const Vec3f d = f3(glm::dvec3(-1e-3, 0, -1));
  const LaserRay<float> ray = laserRay(scene.laser, Vec3f{0.2f, -0.252f, 0.3f}, normalize(d));
  const float scaled = laserAttenuation(scene, range, ray);
  scene.settings.attenuation = AttenuationMode::Thesis;
  const float thesis = laserAttenuation(scene, range, ray);
  EXPECT_TRUE(std::isfinite(scaled));
  EXPECT_LE(scaled, std::exp(1.0f * (std::fabs(ray.q) + 1.0f)));
  EXPECT_GT(thesis, 1e30f);  // exp(+sigma * 510): overflows
}

// docs/method.md section 4 step 10: the thesis attenuation exp(-sigma lmax) may overflow to +inf (reported,
// never hidden), but a fragment with Q = 0, tau = 0 or Density(N_in) = 0 has no light: L is 0 there, not +inf
// * 0 = NaN. Eyes near the laser axis at sigma 100, where both happen often.
TEST(FolarFragment, ThesisAttenuationOverflowTimesZeroLightIsZeroNotNaN) {
  const double sigma = 100.0;
  LsmParams lp;
  lp.resolution = 32;
  IlsmParams ip;
  ip.resolution = 32;
  ip.lsm = lp;
  const LsmTable lsmTable = buildLsm(lp, sigmaSamplesFor({sigma}, lp.resolution), {2, nullptr});
  const IlsmTable ilsmTable = buildIlsm(ip, sigmaSamplesFor({sigma}, ip.resolution), {2, nullptr});
  const RaymapSampler raymap(tables().noisy);
  const LsmSampler lsm(lsmTable, sigma);
  const IlsmSampler ilsm(ilsmTable, sigma);
  FolarScene scene = makeScene(raymap, lsm, ilsm);
  scene.sigma = float(sigma);
  scene.settings.attenuation = AttenuationMode::Thesis;
  test::Random rng(10);
  int overflowDark = 0, overflowLit = 0;
  for (int i = 0; i < 20000; ++i) {
    const float side = rng.unit() < 0.5f ? -1.0f : 1.0f;  // drawn in a fixed order
    const Vec3f eye = normalize(Vec3f{rng.uniform(-0.05f, 0.05f), rng.uniform(-0.05f, 0.05f), side}) * 1.73f;
    const Vec3f fragment = rng.vec3(-0.9f, 0.9f);
    const RawFragment<float> raw = folarFragment(scene, eye, fragment, Vec3f{0, 0, 0}, 1.0f, INFINITY);
    ASSERT_FALSE(std::isnan(raw.L)) << i;
    ASSERT_GE(raw.L, 0.0f) << i;
    // Which case it was: the attenuation of this fragment's range.
    const RayOffset<float> ray = rayOffset(eye, fragment, Vec3f{0, 0, 0});
    const float r = sampleFacets(raymap, ray, 1.0f).r;
    const LaserRay<float> laser = laserRay(scene.laser, fragment, ray.d);
    const RayRange<float> range = clipToHalfLine(chordRange(r, length(eye - fragment), INFINITY), laser);
    if (range.tMin > range.tMax || laserAttenuation(scene, range, laser) != INFINITY) continue;
    overflowDark += raw.L == 0.0f;
    overflowLit += raw.L == INFINITY;
  }
  std::printf("[ thesis   ] attenuation +inf: L = 0 at %d fragments, L = +inf at %d\n", overflowDark,
              overflowLit);
  EXPECT_GT(overflowDark, 0);  // +inf * 0 would be NaN at each of these
  EXPECT_GT(overflowLit, 0);   // the overflow itself is reported, not hidden
}

TEST(FolarFragment, FiniteForParallelRaysAndAnEyeInsideTheSpheroidAndLanesMatch) {
  const RaymapSampler raymap(tables().noisy);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  const FolarScene scene = makeScene(raymap, lsm, ilsm);
  test::Random rng(6);
  constexpr int W = 8;
  using FL = FloatLanes<W>;
  int lit = 0;
  for (int batch = 0; batch < 400; ++batch) {
    float ex[W], ey[W], ez[W], fx[W], fy[W], fz[W];
    for (int k = 0; k < W; ++k) {
      Vec3f eye, frag;
      switch ((batch * W + k) % 4) {
        case 0:  // ray exactly parallel to the laser (thesis Group 3)
          frag = rng.vec3(-0.9f, 0.9f);
          eye = {frag.x, frag.y, 1.73f};
          break;
        case 1:  // eye inside the spheroid
          eye = rng.vec3(-0.4f, 0.4f);
          frag = rng.vec3(-1, 1);
          break;
        default:
          eye = rng.direction() * 1.73f;
          frag = rng.vec3(-1, 1);
      }
      ex[k] = eye.x, ey[k] = eye.y, ez[k] = eye.z, fx[k] = frag.x, fy[k] = frag.y, fz[k] = frag.z;
    }
    const Vec3T<FL> eyeL{FL::load(ex), FL::load(ey), FL::load(ez)},
        fragL{FL::load(fx), FL::load(fy), FL::load(fz)};
    const RawFragment<FL> lanes =
        folarFragment(scene, eyeL, fragL, Vec3T<FL>(Vec3f{0, 0, 0}), FL(1.0f), FL(INFINITY));
    for (int k = 0; k < W; ++k) {
      const RawFragment<float> one = folarFragment(
          scene, Vec3f{ex[k], ey[k], ez[k]}, Vec3f{fx[k], fy[k], fz[k]}, Vec3f{0, 0, 0}, 1.0f, INFINITY);
      ASSERT_TRUE(std::isfinite(one.tau) && std::isfinite(one.L)) << batch << " " << k;
      ASSERT_GE(one.tau, 0.0f);
      ASSERT_EQ(test::bitsOf(lanes.tau[k]), test::bitsOf(one.tau));
      ASSERT_EQ(test::bitsOf(lanes.L[k]), test::bitsOf(one.L));
      lit += one.L > 0;
    }
  }
  EXPECT_GT(lit, 100);
}

}  // namespace
}  // namespace folar

namespace folar {
namespace {

TEST(Coloring, RealisticFollowsEquations41To46) {
  RealisticParams p;
  // No laser light: fog only, aa = alpha_fog (1 - e^-tau), C = fog.rgb aa, C.a = aa^2.
  const Rgba<float> fogOnly = realisticColor(p, 0.7f, 0.0f);
  const float aa = 1.0f - std::exp(-0.7f);
  EXPECT_NEAR(fogOnly.r, 0.8f * aa, 1e-6f);
  EXPECT_NEAR(fogOnly.a, aa * aa, 1e-6f);
  EXPECT_TRUE(std::isfinite(fogOnly.g));
  // Strong laser light: a L >= 1 gives ar = 1/2 and whitening 1 - 1/(aL).
  const float L = 40.0f;
  const Rgba<float> lit = realisticColor(p, 0.0f, L);
  const float white = 1.0f - 1.0f / (0.1f * L);
  EXPECT_NEAR(lit.r, (1.0f * (1 - white) + white) * 0.5f, 1e-6f);
  EXPECT_NEAR(lit.g, (0.1f * (1 - white) + white) * 0.5f, 1e-6f);
  EXPECT_NEAR(lit.a, 0.25f, 1e-6f);
  // Weak light: a L < 1 means no whitening, the laser's own colour.
  const Rgba<float> weak = realisticColor(p, 0.0f, 2.0f);
  const float ar = 1.0f - 1.0f / 1.2f;
  EXPECT_NEAR(weak.g, 0.1f * ar, 1e-6f);
}

TEST(Coloring, OverBlendingIsPremultiplied) {
  const Rgba<float> dst{0.2f, 0.4f, 0.6f, 1.0f}, src{0.1f, 0.0f, 0.0f, 0.25f};
  const Rgba<float> out = blendOver(src, dst);
  EXPECT_FLOAT_EQ(out.r, 0.1f + 0.75f * 0.2f);
  EXPECT_FLOAT_EQ(out.b, 0.75f * 0.6f);
  EXPECT_FLOAT_EQ(out.a, 1.0f);
}

}  // namespace
}  // namespace folar

namespace folar {
namespace {

// docs/method.md section 4 step 5: with midpoint = exact, M = C + v is the chord's midpoint, so M +- r d are
// on the spheroid's surface (alpha = 0: r_n = h); the fragment (the thesis's M) is not, in general.
TEST(Midpoint, ExactMidpointCentresTheChordTheFragmentDoesNot) {
  const RaymapSampler sampler(tables().smooth);
  test::Random rng(8);
  int fragmentOff = 0, checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3f eye = rng.direction() * 1.73f, fragment = rng.vec3(-0.7f, 0.7f);
    const RayOffset<float> ray = rayOffset(eye, fragment, Vec3f{0, 0, 0});
    if (dot(ray.v, ray.v) > 0.8f) continue;
    const float r = sampleFacets(sampler, ray, 1.0f).r;
    const Vec3f m = ray.v;  // C + v with C = 0
    EXPECT_NEAR(length(m + ray.d * r), 1.0f, 2e-3f);
    EXPECT_NEAR(length(m - ray.d * r), 1.0f, 2e-3f);
    fragmentOff += std::fabs(length(fragment + ray.d * r) - 1.0f) > 0.05f;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(fragmentOff, checked / 2);
}

}  // namespace
}  // namespace folar
