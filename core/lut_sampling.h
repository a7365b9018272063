// Per-fragment sampling of the lookup tables, for every lane type (float reference and lanes).
//
// The samplers are set up once per frame from the loaded tables (and, for the light scattering
// models, the scene's constant density sigma: its two density samples and their weight are fixed
// then); per fragment they use only the operations of lanes.h and the project's own exp and log.
// No mipmaps: every fetch is a plain bilinear (or trilinear) read at level 0.
#pragma once

#include <vector>

#include "cg.h"
#include "elementary.h"
#include "lut.h"

namespace folar {

// The table coordinate of a distance (or ray offset) x: u = (ln x - ln X(0)) / 20, the inverse of
// lut::axisX in float (ln 0 = -inf gives u = -inf, which every lookup clamps to sample 0).
template <class F>
inline F coordOfX(F x) {
  return (logLane(x) - F(static_cast<float>(lut::kXLogMin))) / F(static_cast<float>(lut::kXLogSpan));
}

namespace detail {
// The two samples around a continuous index c in [0, n - 1] of an n-sample axis and the weight of
// the upper one: i0 = floor(c), i1 = min(i0 + 1, n - 1), f = c - i0 (every table lookup's).
template <class F>
struct TexelIndex {
  IntOf<F> i0, i1;
  F f;
};
template <class F>
TexelIndex<F> texelIndex(F c, int n) {
  using I = IntOf<F>;
  const F i0f = floorLane(c);
  const I i0 = truncToInt(i0f);
  return {i0, minInt(i0 + I(1), I(n - 1)), c - i0f};
}
// Continuous sample index of coordinate t on an n-sample axis, clamped: texelIndex of t (n - 1).
template <class F>
TexelIndex<F> axisIndex(F t, int n) {
  return texelIndex(cg::clamp(t, F(0), F(1)) * F(static_cast<float>(n - 1)), n);  // NaN-free: clamp(NaN) = 1
}
}  // namespace detail

// Ray-mapped textures, bilinear with clamp to edge at continuous (a, b) of docs/method.md section 3.1.
class RaymapSampler {
 public:
  explicit RaymapSampler(const RaymapTable& table);
  int resolution() const { return n_; }

  template <class F>
  struct Sample {
    F tau, r;  // normalised optical thickness and chord half-length (units of R)
  };

  // Texel (c, r) sits at a = ((c+0.5)/N - 0.5)*2.5, b = (0.5 - (r+0.5)/N)*2.5, so the continuous
  // texel coordinates are c = (a/2.5 + 0.5) N - 0.5 and r = (0.5 - b/2.5) N - 0.5.
  template <class F>
  Sample<F> sample(IntOf<F> group, F a, F b) const {
    using I = IntOf<F>;
    const F n(static_cast<float>(n_));
    const F cx = (a / F(2.5f) + F(0.5f)) * n - F(0.5f);
    const F cy = (F(0.5f) - b / F(2.5f)) * n - F(0.5f);
    // Clamp the coordinates first so the integer conversion is always in range.
    const F maxCoord(static_cast<float>(n_ - 1));
    const detail::TexelIndex<F> x = detail::texelIndex(cg::clamp(cx, F(0), maxCoord), n_);
    const detail::TexelIndex<F> y = detail::texelIndex(cg::clamp(cy, F(0), maxCoord), n_);
    const I base = group * I(n_ * n_);
    const I i00 = base + y.i0 * I(n_) + x.i0, i10 = base + y.i0 * I(n_) + x.i1;
    const I i01 = base + y.i1 * I(n_) + x.i0, i11 = base + y.i1 * I(n_) + x.i1;
    auto bilinear = [&](const float* t) {
      const F top = cg::lerp(gatherTable(t, i00), gatherTable(t, i10), x.f);
      const F bottom = cg::lerp(gatherTable(t, i01), gatherTable(t, i11), x.f);
      return cg::lerp(top, bottom, y.f);
    };
    return {bilinear(tau_.data()), bilinear(r_.data())};
  }

 private:
  int n_;
  std::vector<float> tau_, r_;  // [group][row][col], contiguous for per-lane fetches
};

// The 2D Light Scattering Model at the scene's density: L_sigma(x), linear in L, bilinear in (u, v).
class LsmSampler {
 public:
  LsmSampler(const LsmTable& table, double sigma);
  template <class F>
  F radiance(F x) const {
    const F u = coordOfX(x);  // log(0) = -inf gives u = -inf: sample 0
    return cg::lerp(row(lo_.data(), u), row(hi_.data(), u), F(fv_));
  }

 private:
  template <class F>
  F row(const float* samples, F u) const;
  int n_;
  std::vector<float> lo_, hi_;
  float fv_;
};

// The Integrated Light Scattering Model at the scene's density: L_{sigma,x}(mu), trilinear in
// ln L then exp; linear below X(0) and odd for mu < 0 (docs/method.md section 3.3).
class IlsmSampler {
 public:
  // Throws InputError if a column of the two density slices decreases along lambda
  // (every table buildIlsm makes is cumulative, so never: integratedIncrease relies on it).
  IlsmSampler(const IlsmTable& table, double sigma);
  template <class F>
  F integrated(F x, F mu) const {
    return integratedAt(coordOfX(x), mu);
  }
  // The same at x's coordinate ux = coordOfX(x), for callers that read several mu at one x.
  template <class F>
  F integratedAt(F ux, F mu) const;
  // L(muHi) - L(muLo) for muLo <= muHi, of the same interpolated table, never negative: across 0
  // the two magnitudes add (the odd extension); on one side of 0 the increase is
  // L(b) (1 - e^-(ln L(b) - ln L(a))) (plus the linear part below X(0)) with the increase of
  // ln L summed from non-negative pieces of the table's own differences (see the definition).
  // integratedAt(muHi) - integratedAt(muLo) is not: it subtracts two separately rounded
  // lookups, whose rounding (about an ulp of ln L each) exceeds the true increase where L has
  // saturated, and cg::lerp is not monotone in its weight in float.
  template <class F>
  F integratedIncrease(F ux, F muLo, F muHi) const;

 private:
  // What one lookup at (ux, |mu|) reads: the lambda sample index and weight, the eight table
  // values t[slice][lambda sample w0, w0 + 1][x sample x0, x0 + 1], and L at max(|mu|, X(0)).
  template <class F>
  struct Reading {
    IntOf<F> w0;
    F fw;
    F t[2][2][2];
    F value;
  };
  template <class F>
  Reading<F> read(F ux, F am) const;
  int n_;
  std::vector<float> lo_, hi_;  // the two density slices, [w][u]
  float fv_;
};

template <class F>
F LsmSampler::row(const float* samples, F u) const {
  const detail::TexelIndex<F> a = detail::axisIndex(select(u != u, F(0), u), n_);
  return cg::lerp(gatherTable(samples, a.i0), gatherTable(samples, a.i1), a.f);
}

template <class F>
IlsmSampler::Reading<F> IlsmSampler::read(F ux, F am) const {
  using I = IntOf<F>;
  const F x0(static_cast<float>(lut::axisX(0.0)));
  const F ux0 = select(ux != ux, F(0), ux);  // x = NaN never reaches here; keep the fetch in range
  // lambda < X(0) reads the X(0) sample, w = 0.
  const F uw = select(am < x0, F(0), coordOfX(am));
  const detail::TexelIndex<F> x = detail::axisIndex(ux0, n_), w = detail::axisIndex(uw, n_);
  const I n(n_);
  Reading<F> r;
  r.w0 = w.i0;
  r.fw = w.f;
  const float* slices[2] = {lo_.data(), hi_.data()};
  F lnL[2];
  for (int s = 0; s < 2; ++s) {
    r.t[s][0][0] = gatherTable(slices[s], w.i0 * n + x.i0);
    r.t[s][0][1] = gatherTable(slices[s], w.i0 * n + x.i1);
    r.t[s][1][0] = gatherTable(slices[s], w.i1 * n + x.i0);
    r.t[s][1][1] = gatherTable(slices[s], w.i1 * n + x.i1);
    const F near = cg::lerp(r.t[s][0][0], r.t[s][0][1], x.f);
    const F far = cg::lerp(r.t[s][1][0], r.t[s][1][1], x.f);
    lnL[s] = cg::lerp(near, far, w.f);
  }
  r.value = expLane(cg::lerp(lnL[0], lnL[1], F(fv_)));
  return r;
}

template <class F>
F IlsmSampler::integratedAt(F ux, F mu) const {
  const F x0(static_cast<float>(lut::axisX(0.0)));
  const F am = absLane(mu);
  const F value = read(ux, am).value;
  // lambda < X(0): L(X(0)) * lambda / X(0).
  const F magnitude = select(am < x0, value * (am / x0), value);
  return copySign(magnitude, mu);
}

// On one side of 0, with a <= b the two magnitudes: the ln L interpolant is piecewise linear in
// the lambda coordinate with non-negative slopes (columns never decrease, and the x and density
// weights are the same for a and b), so its increase from a to b per column is, with w0 and f the
// sample and weight of each, (f_b - f_a)(T[w0 + 1] - T[w0]) in one interval, else
// (1 - f_a)(T_a[w0 + 1] - T_a[w0]) + (T_b[w0] - T_a[w0 + 1]) + f_b (T_b[w0 + 1] - T_b[w0]):
// sums and products of non-negative floats, so never negative in float either. Its error is
// relative to the increase itself, not to ln L, and e^x - 1 keeps it (expm1Lane).
template <class F>
F IlsmSampler::integratedIncrease(F ux, F muLo, F muHi) const {
  const F x0(static_cast<float>(lut::axisX(0.0)));
  const F aLo = absLane(muLo), aHi = absLane(muHi);
  const auto across = muLo < F(0) && muHi > F(0);
  const auto negative = muHi <= F(0);
  const F a = select(negative, aHi, aLo), b = select(negative, aLo, aHi);
  const Reading<F> ra = read(ux, a), rb = read(ux, b);
  // Across 0: L(muHi) + L(-muLo), as integratedAt(muHi) - integratedAt(muLo) gives exactly.
  const F magA = select(a < x0, ra.value * (a / x0), ra.value);
  const F magB = select(b < x0, rb.value * (b / x0), rb.value);
  const F sum = magB + magA;
  // One side: the increase of ln L from a to b (0 where both lie below X(0)).
  const F ux0 = select(ux != ux, F(0), ux);
  const F fx = detail::axisIndex(ux0, n_).f;
  const auto oneInterval = ra.w0 == rb.w0;
  F dLn[2];
  for (int s = 0; s < 2; ++s) {
    F perX[2];
    for (int k = 0; k < 2; ++k) {
      const F slopeA = ra.t[s][1][k] - ra.t[s][0][k], slopeB = rb.t[s][1][k] - rb.t[s][0][k];
      const F within = (rb.fw - ra.fw) * slopeA;
      const F spanning = (F(1) - ra.fw) * slopeA + (rb.t[s][0][k] - ra.t[s][1][k]) + rb.fw * slopeB;
      perX[k] = select(oneInterval, within, spanning);
    }
    dLn[s] = cg::lerp(perX[0], perX[1], fx);
  }
  const F increase = cg::lerp(dLn[0], dLn[1], F(fv_));
  // L(b) - L(a) = L(b) (1 - e^-increase) above X(0); below it L is linear from L(X(0)) = ra.value.
  const F linear = ra.value * ((minLane(b, x0) - minLane(a, x0)) / x0);
  const F oneSide = rb.value * -expm1Lane(-increase) + linear;
  return select(across, sum, oneSide);
}

}  // namespace folar
