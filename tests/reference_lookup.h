// Reference lookups of the light scattering tables in double precision, straight from docs/method.md's
// formulas (sections 3.2 and 3.3): the samplers of core/lut_sampling.h (float, per fragment) are
// tested against these.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lut.h"

namespace folar::test {

inline void checkSigma(double sigma, const std::string& what) {
  if (!std::isfinite(sigma) || sigma < lut::kSigmaMin || sigma > lut::kSigmaMax)
    throw std::runtime_error(what + ": lookup at sigma " + formatDouble(sigma) + " outside [0.01, 100]");
}

// L_sigma(x), bilinear in (u, v) (docs/method.md section 3.2). Throws outside the densities built.
inline double lookup(const LsmTable& t, double s, double x) {
  checkSigma(s, t.source.empty() ? "lsm" : t.source);
  const int n = t.resolution();
  const double tv = std::clamp(lut::coordOfSigma(s), 0.0, 1.0);
  const lut::Bracket b = lut::bracket(n, tv);
  const double tu = lut::coordOfX(x);
  const double lo = lut::interpolate(&t.total[static_cast<size_t>(t.slotOf(b.lo)) * n], n, tu);
  const double hi = lut::interpolate(&t.total[static_cast<size_t>(t.slotOf(b.hi)) * n], n, tu);
  const double f = tv * (n - 1) - b.lo;
  return (1.0 - f) * lo + f * hi;
}

// L_{sigma,x}(lambda): trilinear in ln L, then exp; linear below X(0) and odd for lambda < 0
// (docs/method.md section 3.3). Throws outside the densities built.
inline double lookup(const IlsmTable& t, double s, double x, double lambda) {
  const std::string what = t.source.empty() ? "ilsm" : t.source;
  checkSigma(s, what);
  if (lambda < 0) return -lookup(t, s, x, -lambda);
  const int n = t.resolution();
  const double x0 = lut::axisX(0.0);
  // Below the first sample: linear in lambda through 0, matching the first sample at X(0).
  const double tw = lambda < x0 ? 0.0 : lut::coordOfX(lambda);
  const double tv = std::clamp(lut::coordOfSigma(s), 0.0, 1.0), tu = lut::coordOfX(x);
  const lut::Bracket bv = lut::bracket(n, tv), bw = lut::bracket(n, tw);
  const double fv = tv * (n - 1) - bv.lo, fw = (tw >= 1.0 ? 1.0 : tw) * (n - 1) - bw.lo;
  auto column = [&](int sigmaIndex, int w) {
    const size_t base = (static_cast<size_t>(t.slotOf(sigmaIndex)) * n + w) * n;
    return lut::interpolate(&t.lnL[base], n, tu);
  };
  auto atW = [&](int sigmaIndex) {
    return (1.0 - fw) * column(sigmaIndex, bw.lo) + fw * column(sigmaIndex, bw.hi);
  };
  const double lnValue = (1.0 - fv) * atW(bv.lo) + fv * atW(bv.hi);
  const double value = std::exp(lnValue);
  return lambda < x0 ? value * (lambda / x0) : value;
}

}  // namespace folar::test
