// The plus variant of the FOLAR fragment stage (docs/method.md section 8). EXPERIMENTAL form with knobs.
#pragma once

#include "folar_shader.h"

namespace folar {

// The fraction of the lit range [tMin, tMax] below the median of the in-scatter weight
// 1 / (x^2 + mu^2) along it (mu = q + t s): the angle bisector from the laser splits the segment
// in the ratio of its ends' distances to the laser, rLo / (rLo + rHi).
template <class F> F equiangularMedianFraction(F rLo, F rHi) {
  const F sum = rLo + rHi;
  return select(sum > F(0), rLo / select(sum > F(0), sum, F(1)), F(0.5f));
}

template <class F> struct PlusSamples {
  F t[3];
  int count;
};

template <class F>
RawFragment<F> folarPlusFragment(const FolarScene& scene, const Vec3T<F>& eye, const Vec3T<F>& fragment,
                                 const Vec3T<F>& centre, F radius, F backgroundDistance, bool enclosing = false) {
  const PlusKnobs& kn = scene.settings.knobs;
  const F sigma(scene.sigma);
  const RayOffset<F> ray = rayOffset(eye, fragment, centre);
  const RaymapSampler::Sample<F> fs = sampleFacets(*scene.raymap, ray, radius);
  const F tauWhole = sigma * radius * fs.tau;
  const F hExact = sqrtLane(maxLane(F(1) - dot(ray.v, ray.v) / (radius * radius), F(0)));
  const F h = kn.chord == 1 ? hExact : fs.r;
  const F r = h * radius;
  const Vec3T<F> m = (enclosing || kn.midpoint == 0) ? centre + ray.v : fragment;
  const F aEye = eyeOffset(eye, centre + ray.v, ray.d) / radius;
  const F tau = enclosing ? tauWhole * frontFraction(h, aEye) : tauWhole;
  const F rCam = enclosing ? eyeOffset(eye, m, ray.d) : length(eye - m);
  const F rBg = backgroundDistance - rCam;
  const LaserRay<F> laser = laserRay(scene.laser, m, ray.d);
  const RayRange<F> range = clipToHalfLine(chordRange(r, rCam, rBg), laser);
  const auto lit = !(range.tMin > range.tMax);
  if (!anyOf(lit)) return {tau, F(0)};
  const F x = laserDistance(laser);
  const F q = integratedRadiance(scene, range, laser, x);
  // Sample offsets.
  F ts[3];
  int count = 0;
  const F muLo = laser.q + range.tMin * laser.s, muHi = laser.q + range.tMax * laser.s;
  const F rLo = sqrtLane(x * x + muLo * muLo), rHi = sqrtLane(x * x + muHi * muHi);
  const F fMed = equiangularMedianFraction(rLo, rHi);
  const F tMed = range.tMin + fMed * (range.tMax - range.tMin);
  const F muMed = muLo + fMed * (muHi - muLo);
  const F rMed = sqrtLane(x * x + muMed * muMed);
  const F tQ1 = range.tMin + equiangularMedianFraction(rLo, rMed) * (tMed - range.tMin);
  const F tQ3 = tMed + equiangularMedianFraction(rMed, rHi) * (range.tMax - tMed);
  if (kn.samples >= 4) {
    // EXPERIMENT: quantiles of the ILSM's own cumulative light by bisection in mu.
    const F ux = coordOfX(x);
    const F cLo = scene.ilsm->integratedAt(ux, muLo), cHi = scene.ilsm->integratedAt(ux, muHi);
    auto quantile = [&](float p) {
      const F target = cLo + F(p) * (cHi - cLo);
      F lo = muLo, hi = muHi;
      for (int it = 0; it < 20; ++it) {
        const F mid = (lo + hi) * F(0.5f);
        const auto below = scene.ilsm->integratedAt(ux, mid) < target;
        lo = select(below, mid, lo);
        hi = select(below, hi, mid);
      }
      const F mu = (lo + hi) * F(0.5f);
      const F span = muHi - muLo;
      const F f = select(span > F(0), (mu - muLo) / select(span > F(0), span, F(1)), F(0.5f));
      return range.tMin + f * (range.tMax - range.tMin);
    };
    if (kn.samples == 4) ts[count++] = quantile(0.5f);
    else ts[count++] = quantile(0.25f), ts[count++] = quantile(0.75f);
  }
  if (kn.samples == 0) ts[count++] = nearestLitOffset(range, laser);
  if (kn.samples == 1 || kn.samples == 3) ts[count++] = tMed;
  if (kn.samples == 2 || kn.samples == 3) ts[count++] = tQ1, ts[count++] = tQ3;
  F sum(0);
  for (int k = 0; k < count; ++k) {
    const F t = ts[k];
    const Vec3T<F> at = (m + ray.d * t - centre) / radius;
    const F dens = densityOctaves(scene.fog, at, kn.octaves);
    F expo(0);
    // Front optical depth: from t to the near end of the chord (or the eye).
    const F tn = t / radius;  // only meaningful for the exact midpoint
    const F upper = enclosing ? frontFraction(h, aEye) : F(1);
    const F front = tauWhole * maxLane(upper - frontFraction(h, tn), F(0));
    const F mu = laser.q + t * laser.s;
    if (kn.atten == 1) expo = -front;
    if (kn.atten == 2) expo = sigma * absLane(mu) - front;
    if (kn.atten >= 4) {
      const F nearMu = select(muLo < F(0) && muHi > F(0), F(0), minLane(absLane(muLo), absLane(muHi)));
      expo = minLane(sigma * absLane(mu), sigma * nearMu + F(float(kn.atten - 3))) - front;
    }
    const F w = (kn.atten == 0 || kn.atten == 3) ? F(1) : expLane(minLane(expo, F(80)));
    sum = sum + select(dens == F(0), F(0), dens * w);
  }
  const F mean = sum / F(float(count));
  const F a = kn.atten == 0 ? laserAttenuation(scene, range, laser) : F(1);
  const F k = kn.factor == 0 ? tau : sigma;
  const F pre = select(q == F(0) || k == F(0), F(0), q * a * k);
  const F L = select(mean == F(0), F(0), pre * mean);
  return {tau, select(lit, L, F(0))};
}

// The fragment of the scene's variant.
template <class F>
RawFragment<F> folarVariantFragment(const FolarScene& scene, const Vec3T<F>& eye, const Vec3T<F>& fragment,
                                    const Vec3T<F>& centre, F radius, F backgroundDistance, bool enclosing = false) {
  if (scene.settings.variant == FolarVariant::Plus)
    return folarPlusFragment(scene, eye, fragment, centre, radius, backgroundDistance, enclosing);
  return folarFragment(scene, eye, fragment, centre, radius, backgroundDistance, enclosing);
}

}  // namespace folar
