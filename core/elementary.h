// The project's own elementary functions: expLane, logLane, expm1Lane, atanLane, atan2Lane.
//
// Built only from the exactly rounded operations of lanes.h, so their bits do not depend on the
// C library, the compiler or the lane width. Range reduction follows Cody and Waite and the
// polynomials are the single-precision minimax fits of Moshier's Cephes library; accuracy
// (max ulp over the whole domain, plus +-0, denormals, +-inf and NaN) is measured by
// tests/elementary_test.cpp and listed in docs/determinism.md. Float lane types only.
#pragma once

#include <numbers>

#include "lanes.h"

namespace folar {

namespace detail {
// 2^k as a float for k in [-126, 127], built from its exponent bits.
template <class F>
inline F pow2i(IntOf<F> k) {
  using I = IntOf<F>;
  return asFloat((k + I(127)) << 23);
}
// Polynomial evaluation by Horner's rule, highest coefficient first, in the written order.
template <class F, int N>
inline F horner(F x, const double (&c)[N]) {
  F p(c[0]);
  for (int i = 1; i < N; ++i) p = p * x + F(c[i]);
  return p;
}
}  // namespace detail

// e^x. Max error 1 ulp over all finite floats (tests/elementary_test.cpp); exp(+-0) = 1,
// exp(-inf) = +0, exp(+inf) = +inf, results below 2^-149/2 flush to +0, NaN propagates.
template <class F>
inline F expLane(F x) {
  static_assert(LaneTraits<F>::kMantissaBits == 23, "expLane is a float function");
  using I = IntOf<F>;
  // Clamp so that k stays in [-150, 129]; exp overflows at 88.72 and is 0 below -103.98.
  const F xc = minLane(maxLane(x, F(-104.0)), F(89.0));
  const F k = floorLane(xc * F(1.44269504088896341) + F(0.5));
  // x - k ln2 in two parts: 0.693359375 has 9 significant bits, so k * it is exact.
  F r = xc - k * F(0.693359375);
  r = r - k * F(-2.12194440e-4);
  constexpr double kExpPoly[] = {1.9875691500e-4, 1.3981999507e-3, 8.3334519073e-3,
                                 4.1665795894e-2, 1.6666665459e-1, 5.0000001201e-1};
  const F p = detail::horner(r, kExpPoly) * (r * r) + r + F(1);
  // Scale by 2^k in two exact-range steps so that subnormal results round only once.
  const I ki = truncToInt(k);
  const I k1 = ki >> 1;
  const F y = p * detail::pow2i<F>(k1) * detail::pow2i<F>(ki - k1);
  return select(x != x, x, y);
}

// Natural logarithm. Max error 1 ulp over all positive floats; log(+-0) = -inf, log(x < 0) =
// NaN, log(+inf) = +inf, log(1) = +0, denormal inputs are exact-scaled first, NaN propagates.
template <class F>
inline F logLane(F x) {
  static_assert(LaneTraits<F>::kMantissaBits == 23, "logLane is a float function");
  using I = IntOf<F>;
  // Scale subnormals into the normal range (exact).
  const auto subnormal = x < F(1.17549435e-38);
  const F xs = select(subnormal, x * F(8388608.0), x);
  const I bits = asInt(xs);
  I e = (bits >> 23) - I(127) - select(subnormal, I(23), I(0));
  const F m = asFloat((bits & I(0x007fffff)) | I(0x3f800000));  // mantissa in [1, 2)
  // Reduce to f = m' - 1 with m' in [sqrt(1/2), sqrt(2)).
  const auto high = m > F(1.41421353816986083984375);  // 2 * float(sqrt(1/2))
  const F f = select(high, m * F(0.5) - F(1), m - F(1));
  e = e + select(high, I(1), I(0));
  const F ef = toFloat(e);
  const F z = f * f;
  constexpr double kLogPoly[] = {7.0376836292e-2,  -1.1514610310e-1, 1.1676998740e-1,
                                 -1.2420140846e-1, 1.4249322787e-1,  -1.6668057665e-1,
                                 2.0000714765e-1,  -2.4999993993e-1, 3.3333331174e-1};
  F y = detail::horner(f, kLogPoly) * f * z;
  y = y + ef * F(-2.12194440e-4);
  y = y - F(0.5) * z;
  F r = f + y;
  r = r + ef * F(0.693359375);
  // Special values.
  const F inf(INFINITY);
  r = select(x == inf, inf, r);
  r = select(x == F(0), -inf, r);
  r = select(x < F(0), F(NAN), r);
  return select(x != x, x, r);
}

// e^x - 1 without the cancellation of expLane(x) - 1 near 0. For |x| < 1/2, Kahan's identity
// e^x - 1 = (u - 1) x / ln u with u = expLane(x): the rounding errors of u and ln u cancel in the
// ratio (u - 1) / ln u (where u rounds to 1, |x| < 2^-24, the result is x, off by less than x^2/2);
// elsewhere u - 1 loses nothing. A few ulp over the whole domain (tests/elementary_test.cpp).
// expm1(+-0) = +-0, expm1(+inf) = +inf, expm1(-inf) = -1, NaN propagates. The result has the
// sign of x (or is 0): expLane and logLane are monotone (checked on every float) with
// expLane(0) = 1 and logLane(1) = 0, so u - 1 and ln u both have the sign of x.
template <class F>
inline F expm1Lane(F x) {
  const F u = expLane(x);
  // Both branches are evaluated in every lane: the divisor is kept non-zero where u == 1 (the
  // result is x there), so no lane divides by zero (exact elsewhere: the same division).
  const F near = select(u == F(1), x, (u - F(1)) * (x / select(u == F(1), F(1), logLane(u))));
  return select(absLane(x) < F(0.5), near, u - F(1));
}

// Arc tangent, result in [-pi/2, pi/2]. atan(+-0) = +-0, atan(+-inf) = +-pi/2.
template <class F>
inline F atanLane(F x) {
  static_assert(LaneTraits<F>::kMantissaBits == 23, "atanLane is a float function");
  const F ax = absLane(x);
  // Reduce to |t| <= tan(pi/8) with offsets pi/2 (ax > tan 3pi/8) or pi/4 (ax > tan pi/8).
  const auto far = ax > F(2.414213562373095);
  const auto mid = ax > F(0.4142135623730950);
  F t = select(mid, (ax - F(1)) / (ax + F(1)), ax);
  t = select(far, F(-1) / select(far, ax, F(1)), t);  // no lane divides by zero (far implies ax > 2.4)
  F base = select(mid, F(std::numbers::pi / 4), F(0));
  base = select(far, F(std::numbers::pi / 2), base);
  const F z = t * t;
  constexpr double kAtanPoly[] = {8.05374449538e-2, -1.38776856032e-1, 1.99777106478e-1, -3.33329491539e-1};
  const F y = base + (detail::horner(z, kAtanPoly) * z * t + t);
  return select(x != x, x, copySign(y, x));
}

// atan2(y, x) with Cg's argument order (y first): the angle of the point (x, y), in [-pi, pi].
// Signed zeros and infinities follow C99 Annex F; NaN in either argument gives NaN.
template <class F>
inline F atan2Lane(F y, F x) {
  const F pi(std::numbers::pi);
  const F halfPi(std::numbers::pi / 2);
  const F quarterPi(std::numbers::pi / 4);
  const F inf(INFINITY);
  const F ax = absLane(x), ay = absLane(y);
  // Main case: the angle of (|x|, |y|) in [0, pi/2], from the smaller over the larger ratio.
  const auto steep = ay > ax;
  // One division of the smaller by the larger; 0 / 0 (both zero, replaced below) is taken as 0 / 1.
  const F larger = select(steep, ay, ax);
  const F ratio = select(steep, ax, ay) / select(larger == F(0), F(1), larger);
  F a = atanLane(select(ratio != ratio, F(1), ratio));
  a = select(steep, halfPi - a, a);
  // Infinite and zero arguments (C99 Annex F).
  const auto bothInf = ax == inf && ay == inf;
  a = select(bothInf, quarterPi, a);
  a = select(ay == F(0), F(0), a);
  a = select(ax == F(0) && ay != F(0), halfPi, a);
  // Quadrant: mirror for negative x (including -0), then take the sign of y.
  const auto xNegative = asInt(x) < IntOf<F>(0);
  a = select(xNegative, pi - a, a);
  a = copySign(a, y);
  return select(x != x || y != y, F(NAN), a);
}

}  // namespace folar
