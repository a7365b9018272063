// The table-size rule of "tables": "auto" (precompute/table_sizing.h): what it picks for the
// thesis's scenes, how each need moves it, and that it never exceeds the thesis's tables. Whether
// the picks meet the stated bound is measured by `folar reproduce` (section "Tables sized to the
// scene"), which builds and compares the tables.
#include "table_sizing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "frames.h"

namespace folar {
namespace {

// Group 1's camera (1.73 from one particle of size 2, 60 degrees) at size x size.
Scene groupOne(int size) {
  Scene s;
  s.camera = makeCameraBasis({0, 1.472, 0.910}, {0, -0.851, -0.526}, {0, -0.526, -0.851});
  s.width = s.height = size;
  s.particles = {Particle{{0, 0, 0}, 2.0f}};
  s.tables.automatic = true;
  return s;
}

TEST(TableSizing, FootprintIsTheSilhouetteDiameterInPixels) {
  const TableNeeds n = tableNeeds(groupOne(128));
  // 2 * (128/2) * (1/tan 30) * R / sqrt(d^2 - R^2), d = |(0, 1.472, 0.910)|.
  const double d = std::sqrt(1.472 * 1.472 + 0.910 * 0.910);
  EXPECT_NEAR(n.footprintPx, 128 / std::tan(M_PI / 6) / std::sqrt(d * d - 1),
              1e-4);  // the camera is stored in float
  EXPECT_NEAR(n.footprintPx, 157.0, 0.5);
  EXPECT_NEAR(tableNeeds(groupOne(512)).footprintPx, 4 * n.footprintPx, 1e-6);
}

TEST(TableSizing, AnEyeInsideAParticleHasNoFiniteFootprintAndTheNoiseDecides) {
  Scene s = groupOne(64);
  s.particles.push_back(Particle{{0, 1.4f, 0.9f}, 1.0f});  // around the camera
  const TableNeeds n = tableNeeds(s);
  EXPECT_TRUE(std::isinf(n.footprintPx));
  EXPECT_EQ(sizeTables(n).raymap, 128);
}

TEST(TableSizing, StereoScenesTakeTheLargerFootprintOfTheTwoEyes) {
  Scene s = groupOne(128);
  s.stereo = StereoParams{};
  s.stereo->ipd = 1.0;  // eyes 0.5 either side: they see the particle from different distances
  s.particles = {Particle{{0.5f, 0, 0}, 2.0f}};
  Scene head = s;
  head.stereo.reset();
  const double mono = tableNeeds(head).footprintPx;
  const TableNeeds n = tableNeeds(s);
  EXPECT_GT(n.footprintPx, mono);  // one eye is nearer than the head's centre
}

TEST(TableSizing, ThesisScenesGetRaymap128AndLightModels128) {
  for (int size : {32, 128, 512, 3000}) {
    const TableResolutions t = resolvedTables(groupOne(size));
    EXPECT_EQ(t.raymap, 128) << size;
    EXPECT_EQ(t.lsm, 128) << size;
    EXPECT_EQ(t.ilsm, 128) << size;
    EXPECT_TRUE(t.automatic);
  }
}

TEST(TableSizing, RaymapFollowsNoiseAmplitudeTimesFrequency) {
  auto raymap = [](double alpha, double s0) {
    TableNeeds n;
    n.footprintPx = std::numeric_limits<double>::infinity();
    n.alpha = alpha, n.s0 = s0;
    return sizeTables(n).raymap;
  };
  EXPECT_EQ(raymap(0, 1), 64);  // no noise: the smooth profile alone
  EXPECT_EQ(raymap(0.5, 1), 96);
  EXPECT_EQ(raymap(1, 1), 128);
  EXPECT_EQ(raymap(1, 2), 192);
  EXPECT_EQ(raymap(1, 4), 384);  // 320 rounded up on the grid
  EXPECT_EQ(raymap(1, 8), 512);  // 576: capped at the thesis's size
  EXPECT_EQ(raymap(4, 8), 512);
}

TEST(TableSizing, SmallFootprintsCapTheRaymapAtEightTexelsPerPixel) {
  auto raymap = [](double px) {
    TableNeeds n;
    n.footprintPx = px;
    return sizeTables(n).raymap;
  };
  EXPECT_EQ(raymap(8), 64);
  EXPECT_EQ(raymap(4), 32);
  EXPECT_EQ(raymap(1), 16);  // never below 16
  EXPECT_EQ(raymap(12), 96);
  EXPECT_EQ(raymap(16), 128);
  EXPECT_EQ(raymap(1e6), 128);
}

TEST(TableSizing, LightModelsGrowWithTheDensity) {
  auto light = [](double sigma) {
    TableNeeds n;
    n.sigmaMax = sigma;
    const TableResolutions t = sizeTables(n);
    EXPECT_EQ(t.lsm, t.ilsm);
    return t.lsm;
  };
  EXPECT_EQ(light(0.01), 128);
  EXPECT_EQ(light(5), 128);
  EXPECT_EQ(light(5.5), 192);
  EXPECT_EQ(light(20), 192);
  EXPECT_EQ(light(50), 192);
  EXPECT_EQ(light(50.5), 256);
  EXPECT_EQ(light(100), 256);
}

// Monotone in every need and never above the thesis's 512 / 256 / 256.
TEST(TableSizing, NeverExceedsTheThesisTablesAndNeverShrinksAsANeedGrows) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i) {
    TableNeeds a;
    a.footprintPx = std::pow(10, 4 * u(rng));
    a.alpha = 2 * u(rng), a.s0 = 8 * u(rng), a.sigmaMax = std::pow(10, 4 * u(rng) - 2);
    const TableResolutions ta = sizeTables(a);
    EXPECT_LE(ta.raymap, 512);
    EXPECT_GE(ta.raymap, 16);
    EXPECT_LE(ta.lsm, 256);
    TableNeeds b = a;
    b.footprintPx *= 1 + u(rng), b.alpha *= 1 + u(rng), b.s0 *= 1 + u(rng), b.sigmaMax *= 1 + u(rng);
    const TableResolutions tb = sizeTables(b);
    EXPECT_GE(tb.raymap, ta.raymap);
    EXPECT_GE(tb.lsm, ta.lsm);
  }
}

TEST(TableSizing, ExplicitTablesAreKeptAndSaidToComeFromTheFile) {
  Scene s = groupOne(128);
  s.tables = TableResolutions{};  // the thesis's, not automatic
  s.tables.raymap = 200;
  EXPECT_EQ(resolvedTables(s).raymap, 200);
  EXPECT_EQ(describeTables(s), "raymap 200^2, LSM 256^2, ILSM 256^3 (from the scene file)");
  EXPECT_EQ(describeTables(groupOne(128)),
            "raymap 128^2, LSM 128^2, ILSM 128^3 (auto: largest particle 157 px on screen, noise alpha 1 s0 "
            "1, sigma 1)");
}

}  // namespace
}  // namespace folar
