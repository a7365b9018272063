#include "ilsm.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <functional>

#include "reference_lookup.h"
#include "test_util.h"

namespace folar {
namespace {

IlsmParams smallParams(int resolution = 24) {
  IlsmParams p;
  p.resolution = resolution;
  p.lsm.resolution = resolution;
  return p;
}

// Adaptive Simpson in double, independent of the table's fixed sub-steps.
double adaptiveSimpson(const std::function<double(double)>& f, double a, double b, double eps, int depth) {
  const double c = 0.5 * (a + b), fa = f(a), fb = f(b), fc = f(c);
  const double whole = (b - a) / 6 * (fa + 4 * fc + fb);
  std::function<double(double, double, double, double, double, double, double, int)> rec =
      [&](double a, double b, double fa, double fb, double fc, double whole, double eps, int depth) {
        const double c = 0.5 * (a + b), d = 0.5 * (a + c), e = 0.5 * (c + b);
        const double fd = f(d), fe = f(e);
        const double left = (c - a) / 6 * (fa + 4 * fd + fc), right = (b - c) / 6 * (fc + 4 * fe + fb);
        if (depth <= 0 || std::fabs(left + right - whole) <= 15 * eps)
          return left + right + (left + right - whole) / 15;
        return rec(a, c, fa, fc, fd, left, eps / 2, depth - 1) +
               rec(c, b, fc, fb, fe, right, eps / 2, depth - 1);
      };
  return rec(a, b, fa, fb, fc, whole, eps, depth);
}

TEST(Ilsm, FirstSampleIsLTimesXZeroAndColumnsNeverDecrease) {
  const IlsmParams p = smallParams();
  const SigmaSamples all = sigmaSamplesFor({}, p.resolution);
  const IlsmTable t = buildIlsm(p, all, {2, nullptr});
  const int n = p.resolution;
  for (size_t slot = 0; slot < all.indices.size(); ++slot) {
    const LsmRow row = computeLsmRow(p.lsm, lut::sampleT(all.indices[slot], n), 1);
    for (int u = 0; u < n; ++u) {
      const double first = row.total[u] * lut::axisX(0.0);
      const float stored = t.lnL[(slot * n + 0) * n + u];
      ASSERT_EQ(stored, static_cast<float>(std::log(std::max(first, double(FLT_MIN)))));
      for (int w = 1; w < n; ++w)
        ASSERT_GE(t.lnL[(slot * n + w) * n + u], t.lnL[(slot * n + w - 1) * n + u])
            << "u " << u << " w " << w;
    }
  }
}

// The table integrates eq. 21 from X(0) on, after eq. 26's first sample L_sigma(x) X(0). Against
// an adaptive quadrature of the same integral the cumulative trapezoid must agree within 1e-3.
// Against eq. 21 integrated from 0, eq. 26's first sample is itself an approximation, large only
// where x is within a few X(0) of the laser; measured and asserted for x >= 100 X(0).
TEST(Ilsm, AgreesWithAnAdaptiveQuadratureOfEquation21) {
  const IlsmParams p = smallParams(32);
  const int n = p.resolution;
  const double x0 = lut::axisX(0.0);
  test::Random rng(5);
  int checked = 0;
  double worst = 0, worstFromZero = 0, worstFromZeroFarX = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int vi = 1 + rng.bits() % (n - 2), ui = 1 + rng.bits() % (n - 2), wi = 1 + rng.bits() % (n - 2);
    const double v = lut::sampleT(vi, n), sigma = lut::axisSigma(v);
    const double x = lut::axisX(lut::sampleT(ui, n)), lambda = lut::axisX(lut::sampleT(wi, n));
    const LsmRow row = computeLsmRow(p.lsm, v, 2);
    const std::vector<double> column = integrateIlsmColumn(p, row.total, sigma, ui);
    auto integrand = [&](double s) {
      return lut::interpolate(row.total.data(), n, lut::coordOfX(std::sqrt(x * x + s * s))) *
             std::exp(-sigma * s);
    };
    const double first = lut::interpolate(row.total.data(), n, lut::coordOfX(x)) * x0;
    const double rest = adaptiveSimpson(integrand, x0, lambda, 1e-10 * column[wi] + 1e-300, 45);
    const double fromZero = adaptiveSimpson(integrand, 0.0, lambda, 1e-10 * column[wi] + 1e-300, 45);
    if (!(first + rest > 1e-300)) continue;
    const double rel = std::fabs(column[wi] - (first + rest)) / (first + rest);
    worst = std::max(worst, rel);
    ASSERT_LE(rel, 1e-3) << "sigma " << sigma << " x " << x << " lambda " << lambda;
    const double relZero = std::fabs(column[wi] - fromZero) / fromZero;
    worstFromZero = std::max(worstFromZero, relZero);
    if (x >= 100 * x0) {
      worstFromZeroFarX = std::max(worstFromZeroFarX, relZero);
      ASSERT_LE(relZero, 1e-3) << "sigma " << sigma << " x " << x << " lambda " << lambda;
    }
    // And the stored float is that value's logarithm.
    const IlsmTable one = buildIlsm(p, sigmaSamplesFor({sigma}, n), {1, nullptr});
    EXPECT_NEAR(one.lnL[(size_t(one.slotOf(vi)) * n + wi) * n + ui],
                std::log(std::max(column[wi], double(FLT_MIN))), 1e-5);
    ++checked;
  }
  std::printf(
      "[ ilsm     ] %d random interior samples: worst relative error %.3g against the same integral from "
      "X(0); against eq. 21 from 0: %.3g overall, %.3g for x >= 100 X(0)\n",
      checked, worst, worstFromZero, worstFromZeroFarX);
  EXPECT_GT(checked, 40);
}

TEST(Ilsm, LookupIsLinearBelowTheFirstSampleOddAndRefusesUnbuiltDensities) {
  const IlsmParams p = smallParams(16);
  const IlsmTable t = buildIlsm(p, sigmaSamplesFor({2.0}, p.resolution), {1, nullptr});
  const double x0 = lut::axisX(0.0), x = 0.05;
  const double atX0 = test::lookup(t, 2.0, x, x0);
  EXPECT_NEAR(test::lookup(t, 2.0, x, 0.5 * x0), 0.5 * atX0, 1e-12 * atX0);
  EXPECT_EQ(test::lookup(t, 2.0, x, 0.0), 0.0);
  EXPECT_NEAR(test::lookup(t, 2.0, x, x0 * (1 + 1e-9)), atX0, 1e-6 * atX0);  // continuous at X(0)
  EXPECT_EQ(test::lookup(t, 2.0, x, -0.3), -test::lookup(t, 2.0, x, 0.3));
  EXPECT_GT(test::lookup(t, 2.0, x, 0.3), test::lookup(t, 2.0, x, 0.1));
  EXPECT_THROW(test::lookup(t, 0.2, x, 0.3), std::runtime_error);
}

TEST(Ilsm, PartialAndThreadedBuildsHoldTheSameSlices) {
  const IlsmParams p = smallParams(16);
  const IlsmTable full = buildIlsm(p, sigmaSamplesFor({}, p.resolution), {2, nullptr});
  const SigmaSamples some = sigmaSamplesFor({0.3}, p.resolution);
  const IlsmTable part = buildIlsm(p, some, {1, nullptr});
  const size_t slice = size_t(p.resolution) * p.resolution;
  for (size_t slot = 0; slot < some.indices.size(); ++slot)
    for (size_t i = 0; i < slice; ++i)
      ASSERT_EQ(test::bitsOf(part.lnL[slot * slice + i]),
                test::bitsOf(full.lnL[some.indices[slot] * slice + i]));
}

}  // namespace
}  // namespace folar

namespace folar {
namespace {

// docs/lut-format.md, "the first x column": eq. 26's first lambda sample L_sigma(x) X(0) against
// the integral from 0 to X(0) of L_sigma(sqrt(x^2 + s^2)) exp(-sigma s) (adaptive Simpson on the
// same 2D model): the bias the doc states, measured at sigma 1 on a 256-sample x axis.
TEST(Ilsm, FirstSampleBiasNearTheLaserIsAsDocumented) {
  LsmParams lp;
  lp.resolution = 256;
  const SigmaSamples one = sigmaSamplesFor({1.0}, lp.resolution);
  const LsmTable lsm = buildLsm(lp, one, {2, nullptr});
  const double x0 = lut::axisX(0.0);
  auto bias = [&](double x) {
    const double first = test::lookup(lsm, 1.0, x) * x0;
    const double exact = adaptiveSimpson(
        [&](double s) { return test::lookup(lsm, 1.0, std::sqrt(x * x + s * s)) * std::exp(-s); }, 0, x0,
        1e-9 * first, 30);
    return first / exact - 1;
  };
  for (double x : {x0, 1e-4, 2e-4, 5e-4, 1e-3})
    std::printf("[ ilsm     ] x %.3g: first-sample bias %.3f%%\n", x, 100 * bias(x));
  EXPECT_NEAR(bias(x0), 0.268, 0.01);      // 26.8% at the smallest x
  EXPECT_NEAR(bias(2e-4), 0.0151, 0.002);  // 1.5%
  EXPECT_LT(std::fabs(bias(1e-3)), 1e-3);  // below 0.1% from x = 1e-3 on
}

}  // namespace
}  // namespace folar
