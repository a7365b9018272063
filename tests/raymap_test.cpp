#include "raymap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "density.h"
#include "icosahedron.h"
#include "isa.h"
#include "test_util.h"

namespace folar {
namespace {

RaymapParams smallParams(float alpha, int resolution = 48) {
  RaymapParams p;
  p.fog.alpha = alpha;
  p.resolution = resolution;
  return p;
}

TEST(Raymap, TexelCoordinatesFollowTheMethodAndAreExactlyOdd) {
  for (int n : {1, 2, 7, 48, 512})
    for (int c = 0; c < n; ++c) {
      EXPECT_NEAR(raymapTexelCoord(c, n), ((c + 0.5) / n - 0.5) * 2.5, 1e-6);
      EXPECT_EQ(raymapTexelCoord(c, n), -raymapTexelCoord(n - 1 - c, n));
    }
}

// alpha = 0: Density = intensity (1 - |v|^2 - t^2) along the chord, whose integral is
// intensity (4/3) h^3; the midpoint rule with step D errs by intensity * 2h D^2 * 2 / 24 = h D^2/6
// (times intensity), D <= step.
TEST(Raymap, AlphaZeroTexelsEqualTheChordIntegralWithinTheMidpointBound) {
  RaymapParams p = smallParams(0.0f, 64);
  p.fog.intensity = 1.7f;
  const RaymapTable t = buildRaymap(p, {2, nullptr});
  const int n = p.resolution;
  int inside = 0, outside = 0;
  for (int g = 0; g < kGroupCount; ++g)
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const double a = ((c + 0.5) / n - 0.5) * 2.5, b = (0.5 - (r + 0.5) / n) * 2.5;
        const double rr = a * a + b * b;
        if (rr > 1.0 + 1e-5) {
          ASSERT_EQ(t.tau(g, c, r), 0.0f);
          ASSERT_EQ(t.halfLength(g, c, r), 0.0f);
          ++outside;
          continue;
        }
        if (rr > 1.0 - 1e-5) continue;  // within float rounding of the rim
        const double h = std::sqrt(1.0 - rr);
        const double exact = p.fog.intensity * (4.0 / 3.0) * h * h * h;
        const double bound = p.fog.intensity * h * p.step * p.step / 6.0 + 1e-6;
        ASSERT_NEAR(t.tau(g, c, r), exact, bound) << "group " << g << " texel " << c << "," << r;
        ASSERT_NEAR(t.halfLength(g, c, r), h, 1e-6);
        ++inside;
      }
  EXPECT_GT(inside, 12 * 1500);
  EXPECT_GT(outside, 12 * 1000);
}

// With noise: an independent fine quadrature in double (Density<double>, midpoint rule with
// 1/16 of the texel's step). The texel's midpoint rule errs by at most 2h D^2 max|f''| / 24;
// max|f''| is estimated from second differences of the fine samples (times 1.5, since sampled
// differences can miss the true maximum), plus 2h * 1e-5 for float against double density
// (Density.DoubleEvaluationAgreesWithFloat).
TEST(Raymap, NoisyTexelsMatchAFineDoubleQuadratureWithinTheStepError) {
  const RaymapParams p = smallParams(1.0f, 40);
  const RaymapTable t = buildRaymap(p, {2, nullptr});
  const int n = p.resolution;
  test::Random rng(31);
  int checked = 0;
  double worstRatio = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int g = rng.bits() % kGroupCount, c = rng.bits() % n, r = rng.bits() % n;
    const GroupFrame& f = groupFrames()[g];
    const double a = raymapTexelCoord(c, n), b = raymapTexelCoord(n - 1 - r, n);
    const Vec3d v{f.right.x * a + f.up.x * b, f.right.y * a + f.up.y * b, f.right.z * a + f.up.z * b};
    const double rr = dot(v, v);
    if (rr >= 0.999) continue;
    const double h = std::sqrt(1.0 - rr);
    const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * h / p.step)));
    const double D = 2.0 * h / steps, fine = D / 16;
    const int fineSteps = steps * 16;
    std::vector<double> fs(fineSteps);
    double sum = 0;
    for (int m = 0; m < fineSteps; ++m) {
      const double s = -h + (m + 0.5) * fine;
      fs[m] = density(p.fog, Vec3d{v.x + f.n.x * s, v.y + f.n.y * s, v.z + f.n.z * s});
      sum += fs[m];
    }
    const double reference = sum * fine;
    double maxSecond = 0;
    for (int m = 1; m + 1 < fineSteps; ++m)
      maxSecond = std::max(maxSecond, std::fabs(fs[m + 1] - 2 * fs[m] + fs[m - 1]) / (fine * fine));
    const double tolerance = 1.5 * 2 * h * D * D * maxSecond / 24 + 2 * h * 1e-5;
    const double err = std::fabs(t.tau(g, c, r) - reference);
    ASSERT_LE(err, tolerance) << "group " << g << " texel " << c << "," << r << " h " << h;
    worstRatio = std::max(worstRatio, err / tolerance);
    ++checked;
  }
  std::printf("[ raymap   ] %d noisy texels within tolerance; worst error/tolerance %.3f\n", checked,
              worstRatio);
  EXPECT_GT(checked, 100);
}

// integrateChord evaluates its samples through the dispatched lanes: under every ISA, the bits of
// the same midpoint sum over density<float> sample by sample.
TEST(Raymap, ChordIntegralsThroughEveryIsaGiveTheScalarBits) {
  FogParams fog;
  fog.alpha = 1.3f, fog.s0 = 1.7f, fog.v0 = {0.3f, -1.2f, 4.0f};
  test::Random rng(12);
  for (Isa isa : supportedIsas()) {
    setIsa(isa);
    for (int i = 0; i < 300; ++i) {
      const Vec3f n = rng.direction(), v = rng.vec3(-0.7f, 0.7f);
      const float step = i % 3 ? 0.01f : 0.004f;
      const RaymapTexel got = integrateChord(fog, v, n, step);
      const float rr = dot(v, v);
      if (!(rr < 1.0f)) continue;
      const float h = std::sqrt(1.0f - rr);
      const int steps = std::max(1, static_cast<int>(std::ceil(2.0f * h / step)));
      std::vector<float> f(steps);
      for (int m = 0; m < steps; ++m) {
        const float t = static_cast<float>(2 * m + 1 - steps) / static_cast<float>(steps) * h;
        f[m] = density(fog, Vec3f{v.x + n.x * t, v.y + n.y * t, v.z + n.z * t});
      }
      double sum = 0.0;
      for (int m = 0; m < steps / 2; ++m)
        sum += static_cast<double>(f[m]) + static_cast<double>(f[steps - 1 - m]);
      if (steps % 2) sum += f[steps / 2];
      ASSERT_EQ(test::bitsOf(got.tau), test::bitsOf(static_cast<float>(sum * (2.0 * h / steps))))
          << isaName(isa);
    }
  }
  setIsa(Isa::Auto);
}

TEST(Raymap, AntipodalTexturesAreExactMirrorImages) {
  const RaymapParams p = smallParams(1.0f, 33);
  const RaymapTable direct = buildRaymap(p, {2, nullptr}, /*mirror=*/false);
  const RaymapTable mirrored = buildRaymap(p, {2, nullptr}, /*mirror=*/true);
  const int n = p.resolution;
  for (int g = 0; g < kGroupCount; ++g) {
    const int m = antipodalGroup(g);
    ASSERT_EQ(icosahedronVertices()[m].x, -icosahedronVertices()[g].x);
    ASSERT_EQ(groupFrames()[m].up.x, groupFrames()[g].up.x);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        ASSERT_EQ(test::bitsOf(direct.tau(m, c, r)), test::bitsOf(direct.tau(g, n - 1 - c, r)));
        ASSERT_EQ(test::bitsOf(direct.halfLength(m, c, r)), test::bitsOf(direct.halfLength(g, n - 1 - c, r)));
      }
  }
  for (size_t ch = 0; ch < direct.channels.size(); ++ch)
    ASSERT_EQ(0, std::memcmp(direct.channels[ch].data(), mirrored.channels[ch].data(),
                             direct.channels[ch].size() * 4));
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Raymap, OneAndSeveralThreadsWriteIdenticalFiles) {
  const RaymapParams p = smallParams(1.0f, 24);
  const auto dir = test::freshDir("raymap_threads");
  saveRaymap((dir / "one.exr").string(), buildRaymap(p, {1, nullptr}));
  saveRaymap((dir / "three.exr").string(), buildRaymap(p, {3, nullptr}));
  const std::string one = fileBytes((dir / "one.exr").string()),
                    three = fileBytes((dir / "three.exr").string());
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, three);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace folar
