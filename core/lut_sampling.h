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
template <class F> inline F coordOfX(F x) {
  return (logLane(x) - F(static_cast<float>(lut::kXLogMin))) / F(static_cast<float>(lut::kXLogSpan));
}

// Ray-mapped textures, bilinear with clamp to edge at continuous (a, b) of SPEC 3.1.
class RaymapSampler {
 public:
  explicit RaymapSampler(const RaymapTable& table);
  int resolution() const { return n_; }

  template <class F> struct Sample {
    F tau, r;  // normalised optical thickness and chord half-length (units of R)
  };

  // Texel (c, r) sits at a = ((c+0.5)/N - 0.5)*2.5, b = (0.5 - (r+0.5)/N)*2.5, so the continuous
  // texel coordinates are c = (a/2.5 + 0.5) N - 0.5 and r = (0.5 - b/2.5) N - 0.5.
  template <class F> Sample<F> sample(IntOf<F> group, F a, F b) const {
    using I = IntOf<F>;
    const F n(static_cast<float>(n_));
    const F cx = (a / F(2.5f) + F(0.5f)) * n - F(0.5f);
    const F cy = (F(0.5f) - b / F(2.5f)) * n - F(0.5f);
    // Clamp the coordinates first so the integer conversion is always in range.
    const F maxCoord(static_cast<float>(n_ - 1));
    const F x = cg::clamp(cx, F(0), maxCoord), y = cg::clamp(cy, F(0), maxCoord);
    const F x0f = floorLane(x), y0f = floorLane(y);
    const F fx = x - x0f, fy = y - y0f;
    const I x0 = truncToInt(x0f), y0 = truncToInt(y0f);
    const I last(n_ - 1);
    const I x1 = minInt(x0 + I(1), last), y1 = minInt(y0 + I(1), last);
    const I base = group * I(n_ * n_);
    const I i00 = base + y0 * I(n_) + x0, i10 = base + y0 * I(n_) + x1;
    const I i01 = base + y1 * I(n_) + x0, i11 = base + y1 * I(n_) + x1;
    auto bilinear = [&](const float* t) {
      const F top = cg::lerp(gatherTable(t, i00), gatherTable(t, i10), fx);
      const F bottom = cg::lerp(gatherTable(t, i01), gatherTable(t, i11), fx);
      return cg::lerp(top, bottom, fy);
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
  template <class F> F radiance(F x) const {
    const F u = coordOfX(x);  // log(0) = -inf gives u = -inf: sample 0
    return cg::lerp(row(lo_.data(), u), row(hi_.data(), u), F(fv_));
  }

 private:
  template <class F> F row(const float* samples, F u) const;
  int n_;
  std::vector<float> lo_, hi_;
  float fv_;
};

// The Integrated Light Scattering Model at the scene's density: L_{sigma,x}(mu), trilinear in
// ln L then exp; linear below X(0) and odd for mu < 0 (SPEC 3.3).
class IlsmSampler {
 public:
  IlsmSampler(const IlsmTable& table, double sigma);
  template <class F> F integrated(F x, F mu) const { return integratedAt(coordOfX(x), mu); }
  // The same at x's coordinate ux = coordOfX(x), for callers that read several mu at one x.
  template <class F> F integratedAt(F ux, F mu) const;

 private:
  template <class F> F lnSlice(const float* slice, F ux, F uw) const;
  int n_;
  std::vector<float> lo_, hi_;  // the two density slices, [w][u]
  float fv_;
};

namespace detail {
// Continuous sample index of coordinate t on an n-sample axis, clamped, with its floor and weight.
template <class F> struct AxisIndex {
  IntOf<F> i0, i1;
  F f;
};
template <class F> AxisIndex<F> axisIndex(F t, int n) {
  using I = IntOf<F>;
  const F index = cg::clamp(t, F(0), F(1)) * F(static_cast<float>(n - 1));  // NaN-free: clamp(NaN) = 1
  const F i0f = floorLane(index);
  const I i0 = truncToInt(i0f);
  return {i0, minInt(i0 + I(1), I(n - 1)), index - i0f};
}
}  // namespace detail

template <class F> F LsmSampler::row(const float* samples, F u) const {
  const detail::AxisIndex<F> a = detail::axisIndex(select(u != u, F(0), u), n_);
  return cg::lerp(gatherTable(samples, a.i0), gatherTable(samples, a.i1), a.f);
}

template <class F> F IlsmSampler::lnSlice(const float* slice, F ux, F uw) const {
  using I = IntOf<F>;
  const detail::AxisIndex<F> x = detail::axisIndex(ux, n_), w = detail::axisIndex(uw, n_);
  const I n(n_);
  const F near = cg::lerp(gatherTable(slice, w.i0 * n + x.i0), gatherTable(slice, w.i0 * n + x.i1), x.f);
  const F far = cg::lerp(gatherTable(slice, w.i1 * n + x.i0), gatherTable(slice, w.i1 * n + x.i1), x.f);
  return cg::lerp(near, far, w.f);
}

template <class F> F IlsmSampler::integratedAt(F ux, F mu) const {
  const F x0(static_cast<float>(lut::axisX(0.0)));
  const F am = absLane(mu);
  const F ux0 = select(ux != ux, F(0), ux);  // x = NaN never reaches here; keep the fetch in range
  // lambda < X(0): L(X(0)) * lambda / X(0); w = 0 is the X(0) sample.
  const auto below = am < x0;
  const F uw = select(below, F(0), coordOfX(am));
  const F lnL = cg::lerp(lnSlice(lo_.data(), ux0, uw), lnSlice(hi_.data(), ux0, uw), F(fv_));
  const F value = expLane(lnL);
  const F magnitude = select(below, value * (am / x0), value);
  return copySign(magnitude, mu);
}

}  // namespace folar
