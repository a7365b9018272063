// The plus variant of the FOLAR fragment stage (docs/method.md section 8), step by step: the
// in-scatter quartiles, the front optical depth, the whole fragment against the ray-march of its
// own ray, and the lanes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "folar_plus_shader.h"
#include "raymarch.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

struct Tables {
  test::TestTables noisy = test::buildTestTables(64, 64);
  test::TestTables smooth = test::buildTestTables(64, 32, 0.0f);
};
const Tables& tables() {
  static const Tables t;
  return t;
}

struct Samplers {
  RaymapSampler raymap;
  LsmSampler lsm;
  IlsmSampler ilsm;
  explicit Samplers(const test::TestTables& t) : raymap(t.raymap), lsm(t.lsm, 1.0), ilsm(t.ilsm, 1.0) {}
  FolarScene scene(float alpha = 1.0f) const {
    FolarScene s;
    s.sigma = 1.0f;
    s.fog.alpha = alpha;
    s.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
    s.settings.variant = FolarVariant::Plus;
    s.raymap = &raymap, s.lsm = &lsm, s.ilsm = &ilsm;
    return s;
  }
};

// The angle the segment from mu = a to mu = b subtends at a point x from its line: the integral
// of x / (x^2 + mu^2), the in-scatter weight 1/r^2 up to the factor x.
double angle(double x, double a, double b) { return std::atan2(b, x) - std::atan2(a, x); }

// The median and quartiles of 1/r^2 along the lit range: equal angles seen from the laser.
// Splitting at the range's midpoint (the weight ignored) misses them by far.
TEST(InScatterQuartiles, SplitTheInverseSquareWeightIntoQuarters) {
  test::Random rng(21);
  double worst = 0, worstMidpoint = 0;
  for (int i = 0; i < 20000; ++i) {
    const float x = std::exp(rng.uniform(-7.0f, 0.5f)), s = rng.uniform(0.05f, 1.0f),
                q = rng.uniform(-1.5f, 1.5f);
    const float tMin = rng.uniform(-1.0f, 0.9f), tMax = tMin + rng.uniform(0.01f, 2.0f);
    LaserRay<float> ray{};
    ray.s = s, ray.q = q;
    const PlusQuartiles<float> p = inScatterQuartiles(RayRange<float>{tMin, tMax}, ray, x);
    const double lo = q + double(tMin) * s, whole = angle(x, lo, q + double(tMax) * s);
    const double share[2] = {angle(x, lo, q + double(p.t[0]) * s) / whole,
                             angle(x, lo, q + double(p.t[1]) * s) / whole};
    worst = std::max({worst, std::fabs(share[0] - 0.25), std::fabs(share[1] - 0.75)});
    const double mid = angle(x, lo, q + (0.75 * tMin + 0.25 * tMax) * s) / whole;
    worstMidpoint = std::max(worstMidpoint, std::fabs(mid - 0.25));
    ASSERT_LE(tMin, p.t[0]);
    ASSERT_LE(p.t[0], p.t[1]);
    ASSERT_LE(p.t[1], tMax);
  }
  std::printf("[ plus     ] quartile shares off by %.2e at most (the range's quarter points: %.2f)\n", worst,
              worstMidpoint);
  EXPECT_LT(worst, 2e-4);  // float rounding where x is tiny and the weight a spike
  EXPECT_GT(worstMidpoint, 0.2);
}

// A ray parallel to the laser sees the same weight everywhere: the quartiles are the range's
// quarter points, also on the laser itself (x = 0, every distance 0), and continuous as s -> 0.
TEST(InScatterQuartiles, AreTheRangesQuarterPointsForARayParallelToTheLaser) {
  for (const float x : {0.0f, 1e-6f, 0.3f}) {
    LaserRay<float> ray{};
    ray.s = 0, ray.q = 0;
    const PlusQuartiles<float> p = inScatterQuartiles(RayRange<float>{-0.4f, 0.6f}, ray, x);
    EXPECT_FLOAT_EQ(p.t[0], -0.15f) << x;
    EXPECT_FLOAT_EQ(p.t[1], 0.35f) << x;
  }
  for (const float s : {1e-3f, 1e-5f, 1e-7f}) {
    LaserRay<float> ray{};
    ray.s = s, ray.q = 0.2f;
    const PlusQuartiles<float> p = inScatterQuartiles(RayRange<float>{-0.4f, 0.6f}, ray, 0.1f);
    EXPECT_NEAR(p.t[0], -0.15f, 2e-2f * s / 1e-3f) << s;
    EXPECT_NEAR(p.t[1], 0.35f, 2e-2f * s / 1e-3f) << s;
  }
}

// Without noise the density along a chord is the radial profile h^2 - u^2, whose integral is the
// front optical depth's closed form: the transmittance folarPlusLaser gives each sample is
// exp(-sigma R (integral of the density from the sample to the eye)) along the fragment's own ray,
// for an eye outside (to the chord's near end) and inside the particle (to the eye). Measuring
// from the fragment instead of the exact midpoint, or keeping the chord's far part, fails it.
TEST(FrontOpticalDepth, IsTheDensitysIntegralFromTheSampleToTheEye) {
  const Samplers smp(tables().smooth);
  const FolarScene scene = smp.scene(0.0f);
  test::Random rng(22);
  int checked = 0;
  double worst = 0;
  for (int i = 0; i < 4000; ++i) {
    const bool inside = i % 2;
    const float radius = rng.uniform(0.5f, 1.5f);
    const Vec3f centre = rng.vec3(-0.3f, 0.3f);
    const Vec3f eye = centre + rng.direction() * (inside ? rng.uniform(0.1f, 0.8f) * radius : 1.73f * radius);
    const Vec3f fragment = centre + rng.vec3(-0.7f, 0.7f) * radius;
    const FolarFacets<float> f = folarFacets(scene, eye, fragment, centre, radius);
    const PlusBeforeDensity<float> b =
        folarPlusLaser(scene, eye, centre, radius, INFINITY, f.ray, f.tau, f.r, inside);
    if (!b.lit) continue;
    for (int k = 0; k < kPlusSamples; ++k) {
      // The sample's world point, and a fine midpoint-rule integral of the density toward the eye.
      const Vec3d p = Vec3d(centre) + Vec3d(b.densityAt[k]) * double(radius);
      const Vec3d toEye = Vec3d(eye) - p;
      const double dist = length(toEye);
      const int n = 4000;
      double depth = 0;
      for (int j = 0; j < n; ++j) {
        const Vec3d at = p + toEye * ((j + 0.5) / n);
        const Vec3d v = (at - Vec3d(centre)) * (1.0 / radius);
        depth += std::max(0.0, 1.0 - dot(v, v)) * dist / n;
      }
      const double want = std::exp(-double(scene.sigma) * depth);
      worst = std::max(worst, std::fabs(b.transmittance[k] - want));
      ++checked;
    }
  }
  std::printf("[ plus     ] %d samples: transmittance within %.2e of the density's integral\n", checked,
              worst);
  EXPECT_GT(checked, 2000);
  EXPECT_LT(worst, 5e-3);  // the ray-mapped tau's bilinear error at 64^2 texels
}

// Per ray, the plus variant's L against the ray-march of the same ray (step 0.0005, the same
// density and 2D model; both are sigma times an integral of density, transmittance and L_sigma,
// so their magnitudes compare directly), on Group 1's particle with noise: the ratio stays within
// a factor 3 between its 5th and 95th percentiles, also on the rays whose nearest point to the
// laser lies outside the lit chord (where the thesis variant samples the density at a chord end,
// about 0). The thesis variant's ratio spreads over more than a factor 100 (its tau factor and
// single sample). Plus falls below the march, never far above it: Q keeps the table's
// homogeneous e^(-sigma |mu|) (docs/method.md section 8).
TEST(FolarPlus, FollowsTheRayMarchOfItsOwnRayAlsoWhereTheThesisSampleIsAChordEnd) {
  const Samplers smp(tables().noisy);
  const FolarScene scene = smp.scene();
  FolarScene thesis = scene;
  thesis.settings.variant = FolarVariant::Thesis;
  thesis.settings.midpoint = MidpointMode::Exact;
  const Scene march = test::group1Scene(8);
  RaymarchSettings rs;
  rs.step = 0.0005;
  test::Random rng(23);
  std::vector<double> plus, plusAtEnd, thesisRatio;
  int endDark = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3f eye = rng.direction() * 1.73f, target = rng.vec3(-0.8f, 0.8f);
    const Vec3f d = normalize(target - eye);
    const Vec3f n = normalize(eye);  // the fragment on the billboard through the centre facing the eye
    const Vec3f fragment = eye + d * (-dot(eye, n) / dot(d, n));
    const MarchResult m = marchRay(march, smp.lsm, Vec3d(eye), Vec3d(d), 5.0, rs);
    if (!(m.L > 1e-3f)) continue;
    const double ratio = folarPlusFragment(scene, eye, fragment, Vec3f{0, 0, 0}, 1.0f, INFINITY).L / m.L;
    plus.push_back(ratio);
    thesisRatio.push_back(folarFragment(thesis, eye, fragment, Vec3f{0, 0, 0}, 1.0f, INFINITY).L / m.L);
    // The thesis variant's density sample N_in on the sphere: the laser's nearest point is outside the chord.
    const FolarBeforeDensity<float> t =
        folarBeforeDensity(thesis, eye, fragment, Vec3f{0, 0, 0}, 1.0f, INFINITY);
    if (length(t.densityAt) > 0.999f)
      plusAtEnd.push_back(ratio), endDark += density(scene.fog, t.densityAt) < 0.01f;
  }
  auto at = [](std::vector<double> r, double p) {
    std::sort(r.begin(), r.end());
    return r[static_cast<size_t>(p * (r.size() - 1))];
  };
  std::printf(
      "[ plus     ] L / march's L, 5th-50th-95th percentile: plus %.3f %.3f %.3f (%zu rays), where the "
      "thesis "
      "sample is a chord end %.3f %.3f %.3f (%zu rays, its density < 0.01 at %d); thesis %.2g %.2g %.2g\n",
      at(plus, 0.05), at(plus, 0.5), at(plus, 0.95), plus.size(), at(plusAtEnd, 0.05), at(plusAtEnd, 0.5),
      at(plusAtEnd, 0.95), plusAtEnd.size(), endDark, at(thesisRatio, 0.05), at(thesisRatio, 0.5),
      at(thesisRatio, 0.95));
  ASSERT_GT(plus.size(), 1000u);
  ASSERT_GT(plusAtEnd.size(), 100u);
  EXPECT_LT(at(plus, 0.95) / at(plus, 0.05), 3.0);
  EXPECT_LT(at(plusAtEnd, 0.95) / at(plusAtEnd, 0.05), 3.0);
  EXPECT_LT(at(plus, 0.95), 1.25);
  EXPECT_GT(at(thesisRatio, 0.95) / at(thesisRatio, 0.05), 100.0);
}

// Lanes give the scalar bits, and every output is finite and L >= 0: rays exactly parallel to the
// laser, rays through the laser's line, eyes inside the particle (enclosing form), densities over
// the table's whole axis.
TEST(FolarPlus, LanesGiveTheScalarBitsAndEveryValueIsFiniteForParallelRaysAndEyesInside) {
  const Samplers smp(tables().noisy);
  constexpr int W = 8;
  using FL = FloatLanes<W>;
  test::Random rng(24);
  int lit = 0;
  for (const float sigma : {0.01f, 1.0f, 100.0f}) {
    FolarScene scene = smp.scene();
    scene.sigma = sigma;
    for (int batch = 0; batch < 300; ++batch) {
      const bool enclosing = batch % 3 == 1;
      const Vec3f eye = enclosing ? rng.vec3(-0.4f, 0.4f) : rng.direction() * 1.73f;
      float fx[W], fy[W], fz[W];
      for (int k = 0; k < W; ++k) {
        Vec3f frag = rng.vec3(-1, 1);
        if (batch % 3 == 2 && k % 2) frag = {-0.310f, -0.252f, frag.z};  // on the laser's line
        fx[k] = frag.x, fy[k] = frag.y, fz[k] = frag.z;
      }
      Vec3f e = eye;
      if (batch % 3 == 0 && batch % 2) e = {fx[0], fy[0], 1.73f};  // lane 0 parallel to the laser
      const Vec3T<FL> fragL{FL::load(fx), FL::load(fy), FL::load(fz)};
      const RawFragment<FL> lanes = folarPlusFragment(scene, Vec3T<FL>(e), fragL, Vec3T<FL>(Vec3f{0, 0, 0}),
                                                      FL(1.0f), FL(INFINITY), enclosing);
      for (int k = 0; k < W; ++k) {
        const RawFragment<float> one = folarPlusFragment(scene, e, Vec3f{fx[k], fy[k], fz[k]}, Vec3f{0, 0, 0},
                                                         1.0f, INFINITY, enclosing);
        ASSERT_TRUE(std::isfinite(one.tau) && std::isfinite(one.L)) << sigma << " " << batch << " " << k;
        ASSERT_GE(one.tau, 0.0f);
        ASSERT_GE(one.L, 0.0f);
        ASSERT_EQ(test::bitsOf(lanes.tau[k]), test::bitsOf(one.tau));
        ASSERT_EQ(test::bitsOf(lanes.L[k]), test::bitsOf(one.L));
        lit += one.L > 0;
      }
    }
  }
  EXPECT_GT(lit, 1000);
}

// The thesis variant is the default, and the variant dispatch gives its bits unchanged.
TEST(FolarVariant, TheDefaultIsTheThesisVariantAndTheDispatchKeepsItsBits) {
  EXPECT_EQ(FolarSettings{}.variant, FolarVariant::Thesis);
  const Samplers smp(tables().noisy);
  FolarScene scene = smp.scene();
  scene.settings = FolarSettings{};
  test::Random rng(25);
  int differ = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3f eye = rng.direction() * 1.73f, fragment = rng.vec3(-1, 1);
    const RawFragment<float> a = folarVariantFragment(scene, eye, fragment, Vec3f{0, 0, 0}, 1.0f, INFINITY);
    const RawFragment<float> b = folarFragment(scene, eye, fragment, Vec3f{0, 0, 0}, 1.0f, INFINITY);
    ASSERT_EQ(test::bitsOf(a.L), test::bitsOf(b.L));
    ASSERT_EQ(test::bitsOf(a.tau), test::bitsOf(b.tau));
    FolarScene plus = scene;
    plus.settings.variant = FolarVariant::Plus;
    differ += folarVariantFragment(plus, eye, fragment, Vec3f{0, 0, 0}, 1.0f, INFINITY).L != b.L;
  }
  EXPECT_GT(differ, 1000);
}

}  // namespace
}  // namespace folar
