#include "lsm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "reference_lookup.h"
#include "test_util.h"

namespace folar {
namespace {

LsmParams smallParams(int resolution = 32) {
  LsmParams p;
  p.resolution = resolution;
  return p;
}

// The plain triple loop of eqs. 16-18, recomputing every kernel value in every iteration.
std::vector<std::vector<double>> naiveIterates(const LsmParams& p, double v, bool floorX1AtHalfCell = false) {
  const int n = p.resolution, nc = p.cells, m = p.layers;
  const double sigma = lut::axisSigma(v), l = lut::cellWidth(v);
  const double fourPi = 4.0 * 3.14159265358979323846;
  std::vector<std::vector<double>> L(p.iterations + 1, std::vector<double>(n));
  for (int s = 0; s < n; ++s) L[0][s] = lsmDirect(lut::axisX(lut::sampleT(s, n)), sigma, l, m);
  for (int e = 0; e < p.iterations; ++e)
    for (int s = 0; s < n; ++s) {
      const double x = lut::axisX(lut::sampleT(s, n));
      double sum = 0;
      for (int i = -nc; i <= nc; ++i)
        for (int j = -nc; j <= nc; ++j)
          for (int k = -m; k <= m; ++k) {
            double X1 = l * std::sqrt(static_cast<double>(i * i + j * j));
            if (floorX1AtHalfCell) X1 = std::max(X1, 0.5 * l);
            const double a = p.rho * lut::interpolate(L[e].data(), n, lut::coordOfX(X1));
            const double dx = l * i - x, dy = l * j, dz = l * k;
            const double X2 = std::max(std::sqrt(dx * dx + dy * dy + dz * dz), 0.5 * l);
            sum += a * (l * l * l * std::exp(-sigma * X2) / (fourPi * X2 * X2));
          }
      L[e + 1][s] = sum;
    }
  return L;
}

// Resolution 12 on 2 threads: one group of 8 samples summed side by side and 4 summed alone.
TEST(Lsm, CachedSymmetricKernelChangesNoBit) {
  LsmParams p = smallParams(12);
  p.iterations = 3;
  p.cells = 6;
  p.layers = 2;
  for (double v : {0.0, 0.37, 1.0}) {
    const LsmRow row = computeLsmRow(p, v, 2);
    const auto naive = naiveIterates(p, v);
    for (int e = 0; e <= p.iterations; ++e)
      for (int s = 0; s < p.resolution; ++s)
        ASSERT_EQ(std::bit_cast<uint64_t>(row.iterates[e][s]), std::bit_cast<uint64_t>(naive[e][s]))
            << "v " << v << " iterate " << e << " sample " << s;
  }
}

TEST(Lsm, DirectTermEqualsItsClosedFormAtEverySample) {
  const LsmParams p = smallParams();
  const LsmTable t = buildLsm(p, sigmaSamplesFor({}, p.resolution), {2, nullptr});
  for (size_t slot = 0; slot < t.sigma.indices.size(); ++slot) {
    const long double v = lut::sampleT(t.sigma.indices[slot], p.resolution);
    const long double sigma = std::pow(10.0L, 4 * v - 2), l = 0.5L * std::exp(-4 * v * v) / 256;
    for (int s = 0; s < p.resolution; ++s) {
      const long double x = std::exp(20.0L * lut::sampleT(s, p.resolution) - 10);
      long double closed = 0;
      for (int k = -1; k <= 1; ++k) {
        const long double X = std::sqrt(x * x + k * k * l * l);
        closed += std::exp(-sigma * X) / (4 * 3.14159265358979323846264L * X * X);
      }
      const float stored = t.iterates[0][slot * p.resolution + s];
      if (closed < 1e-37L) {
        ASSERT_LE(stored, 1e-37f);
      } else {
        ASSERT_NEAR(stored / static_cast<double>(closed), 1.0, 2e-7) << "slot " << slot << " sample " << s;
      }
    }
  }
}

TEST(Lsm, TotalIsTheSumOfTheIteratesAndEverythingIsFiniteNonNegative) {
  const LsmParams p = smallParams();
  const LsmTable t = buildLsm(p, sigmaSamplesFor({}, p.resolution), {2, nullptr});
  ASSERT_EQ(t.iterates.size(), 11u);
  for (size_t i = 0; i < t.total.size(); ++i) {
    double sum = 0;
    for (const auto& it : t.iterates) {
      ASSERT_TRUE(std::isfinite(it[i]));
      ASSERT_GE(it[i], 0.0f);
      sum += it[i];
    }
    ASSERT_TRUE(std::isfinite(t.total[i]));
    ASSERT_NEAR(t.total[i], sum, 1e-6 * sum + 1e-37);
  }
  // And exactly so for the double row the table is rounded from.
  const LsmRow row = computeLsmRow(p, 0.5, 1);
  for (int s = 0; s < p.resolution; ++s) {
    double sum = 0;
    for (const auto& it : row.iterates) sum += it[s];
    ASSERT_EQ(row.total[s], sum);
  }
}

// docs/method.md section 3.2's test vector at N = 32: L_1 at (sigma = D(0), x = X(0)) is about 3.61e4 when
// L_e(X1) is interpolated in u (X1 = 0 reads the first sample), and about 227 if X1 were floored
// at l/2 instead: the three on-axis cells dominate.
TEST(Lsm, RegularisationTestVectorTellsTheRuleFromTheOtherFloor) {
  LsmParams p = smallParams(32);
  p.iterations = 1;
  const LsmRow row = computeLsmRow(p, 0.0, 2);
  const double ours = row.iterates[1][0];
  const double otherFloor = naiveIterates(p, 0.0, /*floorX1AtHalfCell=*/true)[1][0];
  std::printf(
      "[ lsm      ] L_1(sigma=0.01, x=X(0)) = %.4g (independent ~3.61e4); with X1 floored at l/2: %.4g "
      "(independent ~227)\n",
      ours, otherFloor);
  EXPECT_NEAR(ours, 3.61e4, 0.01 * 3.61e4);
  EXPECT_NEAR(otherFloor, 227, 0.01 * 227);
}

TEST(Lsm, MagnitudesMatchTheIndependentFiguresNearSigmaOne) {
  // docs/method.md section 3.2: near sigma = 1 the series has converged by e = 2 and L is 1.016-1.022 times
  // L_0.
  const LsmParams p = smallParams(32);
  const LsmRow row = computeLsmRow(p, 0.5, 2);  // sigma = 1
  double lo = 1e9, hi = 0;
  for (int s = 0; s < p.resolution; ++s) {
    if (row.iterates[0][s] < 1e-30) continue;
    const double ratio = row.total[s] / row.iterates[0][s];
    lo = std::min(lo, ratio), hi = std::max(hi, ratio);
  }
  std::printf("[ lsm      ] sigma 1: L / L_0 in [%.4f, %.4f]; L_10 at x = X(0): %.3g\n", lo, hi,
              row.iterates[10][0]);
  EXPECT_GE(lo, 1.0);
  EXPECT_LE(hi, 1.03);
  EXPECT_LT(row.iterates[10][0], 1e-12 * row.iterates[0][0]);
}

TEST(Lsm, PartialBuildHoldsTheSameRowsAsTheFullTable) {
  const LsmParams p = smallParams(24);
  const LsmTable full = buildLsm(p, sigmaSamplesFor({}, p.resolution), {2, nullptr});
  const SigmaSamples some = sigmaSamplesFor({1.0, 7.5}, p.resolution);
  const LsmTable part = buildLsm(p, some, {1, nullptr});
  ASSERT_EQ(part.sigma.indices.size(), 4u);
  for (size_t slot = 0; slot < some.indices.size(); ++slot)
    for (int s = 0; s < p.resolution; ++s) {
      const size_t a = slot * p.resolution + s, b = size_t(some.indices[slot]) * p.resolution + s;
      ASSERT_EQ(test::bitsOf(part.total[a]), test::bitsOf(full.total[b]));
      for (size_t e = 0; e < full.iterates.size(); ++e)
        ASSERT_EQ(test::bitsOf(part.iterates[e][a]), test::bitsOf(full.iterates[e][b]));
    }
  // Threads change nothing either (full was built with 2, rows in parallel; this with 1).
  const LsmTable fullOne = buildLsm(p, sigmaSamplesFor({}, p.resolution), {1, nullptr});
  EXPECT_EQ(0, std::memcmp(fullOne.total.data(), full.total.data(), full.total.size() * 4));
}

TEST(Lsm, LookupInterpolatesBuiltRowsAndRefusesOthers) {
  const LsmParams p = smallParams(24);
  const LsmTable t = buildLsm(p, sigmaSamplesFor({1.0}, p.resolution), {1, nullptr});
  // At a sample's exact (x, sigma) the lookup returns that sample.
  const int s = 7;
  const double x = lut::axisX(lut::sampleT(s, p.resolution));
  const int vi = t.sigma.indices[0];
  const double sigma = lut::axisSigma(lut::sampleT(vi, p.resolution));
  EXPECT_NEAR(test::lookup(t, sigma, x), t.total[s], 1e-6 * t.total[s]);
  EXPECT_GT(test::lookup(t, 1.0, 0.01), 0.0);
  try {
    test::lookup(t, 5.0, 0.01);
    FAIL() << "lookup outside the built densities must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("built for sigma 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(test::lookup(t, 1000.0, 0.01), std::runtime_error);
}

}  // namespace
}  // namespace folar
