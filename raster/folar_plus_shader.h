// The plus variant of the FOLAR fragment stage (docs/method.md section 8; `"folar": {"variant":
// "plus"}`): the thesis variant's steps 1-8 and Q, with two of its heuristics replaced by
// consequences of its own model.
//
// - The in-scattered light is weighted by the density where it comes from: at the quartiles of
//   the in-scatter weight 1/r^2 along the lit range (r the distance to the laser), in closed form,
//   instead of at the one lit point nearest the laser (step 9).
// - It is attenuated by the optical depth in front of each of those points, the ray-mapped tau
//   split by the radial profile's closed-form integral along the chord, instead of
//   exp(-sigma s lmax) (step 10); and scaled by sigma, as the ray-march's in-scatter is, instead of
//   by the chord's whole optical thickness tau.
//
// L = sigma Q (Density_3(p1) T1 + Density_3(p3) T3) / 2, Density_3 the density with the fBm's
// first three octaves. Each stage is one function, templated on the lane type like the thesis
// variant's (raster/folar_shader.h); the midpoint is always the exact C + v, whatever
// folar.midpoint says, and folar.attenuation does not apply.
#pragma once

#include "folar_shader.h"

namespace folar {

// The density samples per fragment and the fBm octaves each uses (docs/method.md section 8:
// measured against 1 sample, 3 samples and 1-5 octaves, docs/accuracy.md).
inline constexpr int kPlusSamples = 2;
inline constexpr int kPlusOctaves = 3;
static_assert(kPlusSamples == 2, "plusLight and the batch kernel combine two samples");

// The fraction of a segment below the median of the weight 1/r^2 along it, r the distance from
// a line (the laser) to the segment's point: the angle bisector from the line's nearest point
// splits the segment in the ratio of its ends' distances, rLo / (rLo + rHi). 1/2 where both are 0
// (a segment of one point on the laser).
template <class F>
F bisectorFraction(F rLo, F rHi) {
  const F sum = rLo + rHi;
  const auto positive = sum > F(0);
  return select(positive, rLo / select(positive, sum, F(1)), F(0.5f));
}

// Step P9: the quartiles of the in-scatter weight 1/(x^2 + mu^2) along the lit range, as offsets
// from M (mu = q + t s; the weight is equiangular: equal angles seen from the laser hold equal
// weight). The median splits [tMin, tMax] by bisectorFraction of the ends' distances, each
// quartile its half by the same rule. For s -> 0 every fraction tends to 1/2 (the weight is
// constant along a ray parallel to the laser): no division by s.
template <class F>
struct PlusQuartiles {
  F t[kPlusSamples];
};
template <class F>
PlusQuartiles<F> inScatterQuartiles(const RayRange<F>& range, const LaserRay<F>& ray, F x) {
  const F muLo = ray.q + range.tMin * ray.s, muHi = ray.q + range.tMax * ray.s;
  const F x2 = x * x;
  const F rLo = sqrtLane(x2 + muLo * muLo), rHi = sqrtLane(x2 + muHi * muHi);
  const F half = bisectorFraction(rLo, rHi);
  const F tMed = range.tMin + half * (range.tMax - range.tMin);
  const F muMed = muLo + half * (muHi - muLo);
  const F rMed = sqrtLane(x2 + muMed * muMed);
  return {{range.tMin + bisectorFraction(rLo, rMed) * (tMed - range.tMin),
           tMed + bisectorFraction(rMed, rHi) * (range.tMax - tMed)}};
}

// Step P10: the optical depth between the point at normalised offset t (units of R, from the
// exact midpoint) and the eye: the whole chord's tauWhole times the radial profile's share from t
// to the chord's near end, 1 - F(h, t), or to the eye inside the particle, F(h, a) - F(h, t)
// (frontFraction, the closed-form integral of h^2 - t^2). The noise along the chord is not split
// (the tables hold whole chords), only the profile is.
template <class F>
F frontOpticalDepth(F tauWhole, F h, F t, F upperShare) {
  return tauWhole * maxLane(upperShare - frontFraction(h, t), F(0));
}

// What a plus fragment has before its density samples: tau, sigma Q, the samples' density
// arguments (units of R from the centre) and transmittances, and whether it sees the laser.
template <class F>
struct PlusBeforeDensity {
  F tau, sigmaQ;
  Vec3T<F> densityAt[kPlusSamples];
  F transmittance[kPlusSamples];
  MaskOf<F> lit;
};

// Steps 5-8, Q, P9 and P10 after folarFacets (called with enclosing = false: tauWhole is the
// whole chord's sigma R tau_n). enclosing: the eye is inside the particle (docs/method.md section
// 7.10): the lit range and the front depths end at the eye, and tau is the chord's part in front
// of it.
template <class F>
PlusBeforeDensity<F> folarPlusLaser(const FolarScene& scene, const Vec3T<F>& eye, const Vec3T<F>& centre,
                                    F radius, F backgroundDistance, const RayOffset<F>& ray, F tauWhole, F r,
                                    bool enclosing = false) {
  // Step 5 with the exact midpoint: the radial profile and the front depths are measured from it.
  const Vec3T<F> m = centre + ray.v;
  const F h = r / radius;
  const F rCam = enclosing ? eyeOffset(eye, m, ray.d) : length(eye - m);
  const F upperShare = enclosing ? frontFraction(h, rCam / radius) : F(1);
  const F tau = enclosing ? tauWhole * upperShare : tauWhole;
  PlusBeforeDensity<F> b;
  b.tau = tau;
  const LaserRay<F> laser = laserRay(scene.laser, m, ray.d);
  const RayRange<F> range = clipToHalfLine(chordRange(r, rCam, backgroundDistance - rCam), laser);
  b.lit = !(range.tMin > range.tMax);
  if (!anyOf(b.lit)) {  // L is exactly 0 in every lane
    b.sigmaQ = F(0);
    for (int k = 0; k < kPlusSamples; ++k) b.densityAt[k] = {F(0), F(0), F(0)}, b.transmittance[k] = F(0);
    return b;
  }
  const F x = laserDistance(laser);
  b.sigmaQ = F(scene.sigma) * integratedRadiance(scene, range, laser, x);
  const PlusQuartiles<F> p = inScatterQuartiles(range, laser, x);
  for (int k = 0; k < kPlusSamples; ++k) {
    b.densityAt[k] = (ray.v + ray.d * p.t[k]) / radius;
    b.transmittance[k] = expLane(-frontOpticalDepth(tauWhole, h, p.t[k] / radius, upperShare));
  }
  return b;
}

// The density of the plus variant's samples: the fBm's first kPlusOctaves octaves.
template <class F>
F plusDensity(const FogParams& fog, const Vec3T<F>& v) {
  return densityOctaves(fog, v, kPlusOctaves);
}

// L = sigma Q (D1 T1 + D3 T3) / 2: non-negative and finite factors, so exactly 0 where Q is 0 or
// both samples' density is.
template <class F>
inline F plusLight(F sigmaQ, F d1, F t1, F d3, F t3) {
  return sigmaQ * ((d1 * t1 + d3 * t3) * F(0.5f));
}

// The plus fragment: world optical thickness and laser radiance.
template <class F>
RawFragment<F> folarPlusFragment(const FolarScene& scene, const Vec3T<F>& eye, const Vec3T<F>& fragment,
                                 const Vec3T<F>& centre, F radius, F backgroundDistance,
                                 bool enclosing = false) {
  const FolarFacets<F> f = folarFacets(scene, eye, fragment, centre, radius);
  const PlusBeforeDensity<F> b =
      folarPlusLaser(scene, eye, centre, radius, backgroundDistance, f.ray, f.tau, f.r, enclosing);
  if (!anyOf(b.lit)) return {b.tau, F(0)};
  const F d1 = plusDensity(scene.fog, b.densityAt[0]), d3 = plusDensity(scene.fog, b.densityAt[1]);
  return {b.tau, select(b.lit, plusLight(b.sigmaQ, d1, b.transmittance[0], d3, b.transmittance[1]), F(0))};
}

// The fragment of the scene's variant (folar.variant).
template <class F>
RawFragment<F> folarVariantFragment(const FolarScene& scene, const Vec3T<F>& eye, const Vec3T<F>& fragment,
                                    const Vec3T<F>& centre, F radius, F backgroundDistance,
                                    bool enclosing = false) {
  if (scene.settings.variant == FolarVariant::Plus)
    return folarPlusFragment(scene, eye, fragment, centre, radius, backgroundDistance, enclosing);
  return folarFragment(scene, eye, fragment, centre, radius, backgroundDistance, enclosing);
}

}  // namespace folar
