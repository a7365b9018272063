// The FOLAR fragment stage (docs/method.md section 4, thesis 3.4): one function per step, each templated
// on the lane type, composed by folarFragment.
//
// Inputs per fragment are the thesis's v2f quantities (eye, fragment position, particle centre,
// radius) and the distance to the opaque background along the ray. World space throughout, except
// for the laser stages, which work in laser space (the laser on +z from its origin). Ray
// parameters t are offsets from the chord midpoint M along d (positive toward the eye), so
// nothing divides by s = sin(angle to the laser) except where the method's formulas need it, and there
// only for s >= 1e-6.
#pragma once

#include "cg.h"
#include "coloring.h"
#include "density.h"
#include "elementary.h"
#include "frames.h"
#include "icosahedron.h"
#include "lut_sampling.h"
#include "scene.h"

namespace folar {

// What a frame's FOLAR fragments share.
struct FolarScene {
  float sigma = 1.0f;  // fog density constant (average attenuation cross-section)
  FogParams fog;
  LaserFrame laser;
  FolarSettings settings;
  const RaymapSampler* raymap = nullptr;
  const LsmSampler* lsm = nullptr;
  const IlsmSampler* ilsm = nullptr;
};

// Below this s = sin(angle between ray and laser), Q uses its s -> 0 limit (docs/method.md section 4 step
// 10). The limit itself suggests 1e-6 (docs/method.md section 7.5); in float the difference Lx(q + tMax s) -
// Lx(q + tMin s) cancels: measured at the default table resolution, the general form errs by 0.1% at s =
// 1e-4, 1.7% at 3e-5, 27% at 3e-6 and is 0 at 1e-6, while the limit agrees with the converged general form
// within 0.34% for every s <= 1e-2. So the switch is at 1e-4 (docs/spec-resolutions.md).
inline constexpr float kParallelSine = 1e-4f;

// Step 1: ray offset and direction. d = unit vector toward the eye, w = -d, and the offset
// v = P - C from the centre to the ray's point nearest it (the negative of the thesis's o).
template <class F>
struct RayOffset {
  Vec3T<F> d, w, v;
};
template <class F>
RayOffset<F> rayOffset(const Vec3T<F>& eye, const Vec3T<F>& fragment, const Vec3T<F>& centre) {
  const Vec3T<F> d = normalize(eye - fragment);
  const Vec3T<F> l0 = eye - centre;
  return {d, -d, l0 - d * dot(l0, d)};
}

// Step 3: texture coordinates in group k: the group's up vector projected onto the plane normal
// to w, iu = normalize(i_k - (i_k.w) w), ju = w x iu; a = (v.ju)/R, b = (v.iu)/R.
template <class F>
struct GroupCoords {
  F a, b;
};
template <class F>
GroupCoords<F> groupCoords(const Vec3T<F>& w, const Vec3T<F>& v, F radius, IntOf<F> group) {
  // Up vectors by group: (0,0,1) for 0..3, (1,0,0) for 4..7, (0,1,0) for 8..11.
  using I = IntOf<F>;
  const auto zUp = group < I(4), xUp = !zUp && group < I(8);
  const auto yUp = !zUp && !xUp;
  const Vec3T<F> up{select(xUp, F(1), F(0)), select(yUp, F(1), F(0)), select(zUp, F(1), F(0))};
  // Zero only in a lane whose slot is null (weight 0, w along that group's up): its divisor is
  // kept at 1 there, so no lane divides by zero; every other lane is normalize's division.
  const Vec3T<F> projected = up - w * dot(up, w);
  const F len = length(projected);
  const Vec3T<F> iu = projected / select(len == F(0), F(1), len);
  const Vec3T<F> ju = cross(w, iu);
  return {dot(v, ju) / radius, dot(v, iu) / radius};
}

// Steps 2-4: facet tracing, the three textures sampled at their coordinates, eq. 30 blend.
// Returns the normalised (tau_n, r_n).
template <class F>
RaymapSampler::Sample<F> sampleFacets(const RaymapSampler& raymap, const RayOffset<F>& ray, F radius) {
  using I = IntOf<F>;
  const auto slots = facetSlots<F>(traceFacet(ray.d));
  const auto weights = facetWeights(ray.w, slots);
  F tau(0), r(0), sum(0);
  for (int s = 0; s < kSlotCount; ++s) {
    // A slot weighing 0 in every lane (always the null slot) adds exactly +0: skip its fetches.
    if (!anyOf(weights[s] > F(0))) continue;
    const I group = maxInt(slots[s], I(0));  // a null slot has weight 0; read any texture
    const GroupCoords<F> c = groupCoords(ray.w, ray.v, radius, group);
    const RaymapSampler::Sample<F> texel = raymap.sample<F>(group, c.a, c.b);
    tau = tau + weights[s] * texel.tau;
    r = r + weights[s] * texel.r;
    sum = sum + weights[s];
  }
  return {tau / sum, r / sum};
}

// Steps 5-6: the lit range along the ray, as offsets from M: the chord [-r, r] clamped to the
// part between the background (-r_bg) and the eye (r_cam). docs/method.md section 4 step 6's reading of eq.
// 33's swapped bounds: tMin = clamp(-r, -r_bg, r_cam), tMax = clamp(r, -r_bg, r_cam).
template <class F>
struct RayRange {
  F tMin, tMax;  // empty when tMin > tMax
};
template <class F>
RayRange<F> chordRange(F r, F rCam, F rBg) {
  return {cg::clamp(-r, -rBg, rCam), cg::clamp(r, -rBg, rCam)};
}

// The ray in laser space: p = M, d = direction toward the eye; s = |d.xy| (eq. 38);
// q = p.dXY / |dXY| (the laser-space lambda*s of M); negC = -c = -(p.dXY)/s^2, the offset from M
// to the ray's point nearest the laser in XY (0 when dXY = 0 exactly).
template <class F>
struct LaserRay {
  Vec3T<F> p, d;
  F s, q, negC;
};
template <class F>
LaserRay<F> laserRay(const LaserFrame& laser, const Vec3T<F>& midpoint, const Vec3T<F>& dWorld) {
  const Vec3T<F> p = laser.pointToLaser(midpoint), d = laser.dirToLaser(dWorld);
  const F s2 = d.x * d.x + d.y * d.y;
  const F s = sqrtLane(s2);
  const F pd = p.x * d.x + p.y * d.y;
  const auto parallel = s2 == F(0);
  const F safeS = select(parallel, F(1), s), safeS2 = select(parallel, F(1), s2);
  return {p, d, s, select(parallel, F(0), pd / safeS), select(parallel, F(0), -pd / safeS2)};
}

// Step 7: the laser is a half-line (laser-space z >= 0): clip the range to p.z + t d.z >= 0.
template <class F>
RayRange<F> clipToHalfLine(RayRange<F> range, const LaserRay<F>& ray) {
  const F dz = ray.d.z, pz = ray.p.z;
  const F tCross = -pz / select(dz == F(0), F(1), dz);
  const auto up = dz > F(0), down = dz < F(0);
  range.tMin = select(up, maxLane(range.tMin, tCross), range.tMin);
  range.tMax = select(down, minLane(range.tMax, tCross), range.tMax);
  // Parallel to the laser's z = 0 plane: all or nothing.
  const auto behind = dz == F(0) && pz < F(0);
  range.tMax = select(behind, range.tMin - F(1), range.tMax);
  return range;
}

// Step 8: distance between the laser line and the ray (eqs. 36-37): |p . normalize(-dy, dx, 0)|,
// or |p.xy| when the ray is parallel to the laser.
template <class F>
F laserDistance(const LaserRay<F>& ray) {
  const auto parallel = ray.s == F(0);
  const F s = select(parallel, F(1), ray.s);
  const F across = absLane((ray.p.y * ray.d.x - ray.p.x * ray.d.y) / s);
  return select(parallel, sqrtLane(ray.p.x * ray.p.x + ray.p.y * ray.p.y), across);
}

// Step 9: the lit point nearest the laser, as an offset from M: lin = clamp(0, lmin, lmax) in
// lambda is clamp(-c, tMin, tMax) in t; the point is M + t_in d (docs/method.md section 4 step 9's reading of
// eq. 35).
template <class F>
F nearestLitOffset(const RayRange<F>& range, const LaserRay<F>& ray) {
  return cg::clamp(ray.negC, range.tMin, range.tMax);
}

// Step 10's Q = (Lx(lmax s) - Lx(lmin s)) / s with lambda s = q + t s, and its s -> 0 limit
// (tMax - tMin) L_sigma(sqrt(x^2 + q^2)) exp(-sigma |q|). Never negative for tMin <= tMax: the
// difference is the table's increase from lmin s to lmax s, formed so that it cannot change sign
// (IlsmSampler::integratedIncrease). The plain difference of the two lookups went negative where
// both ends lie on one side of the laser's nearest point, past the beam core, where Lx has
// saturated: there the two lookups' rounding (an ulp of ln L each) exceeds the true increase
// (docs/accuracy.md, "Q and L are never negative").
template <class F>
F integratedRadiance(const FolarScene& scene, const RayRange<F>& range, const LaserRay<F>& ray, F x) {
  const F sigma(scene.sigma);
  const auto tiny = ray.s < F(kParallelSine);
  const F s = select(tiny, F(1), ray.s);
  // Each form is evaluated only if some lane selects it (the same bits: select takes one per lane).
  F general(0), limit(0);
  if (anyOf(!tiny)) {
    const F ux = coordOfX(x);
    general = scene.ilsm->integratedIncrease(ux, ray.q + range.tMin * s, ray.q + range.tMax * s) / s;
  }
  if (anyOf(tiny))
    limit = (range.tMax - range.tMin) * scene.lsm->radiance(sqrtLane(x * x + ray.q * ray.q)) *
            expLane(-sigma * absLane(ray.q));
  return select(tiny, limit, general);
}

// Step 10's attenuation A: scaled exp(-sigma s lmax) = exp(-sigma (q + tMax s)), bounded; or the
// thesis's exp(-sigma lmax) = exp(-sigma (c + tMax)), unbounded as the ray turns parallel.
template <class F>
F laserAttenuation(const FolarScene& scene, const RayRange<F>& range, const LaserRay<F>& ray) {
  const F sigma(scene.sigma);
  if (scene.settings.attenuation == AttenuationMode::Thesis) return expLane(-sigma * (range.tMax - ray.negC));
  return expLane(-sigma * (ray.q + range.tMax * ray.s));
}

// Everything of a fragment but the density at its lit point: tau, the product Q A tau (exactly 0
// where Q or tau is 0), the density's argument (N_in - C) / R, and whether the fragment sees the
// laser at all. L is lightFromDensity(qat, Density(densityAt)) where lit, else 0 (folarFragment).
template <class F>
struct FolarBeforeDensity {
  F tau, qat;
  Vec3T<F> densityAt;
  MaskOf<F> lit;
};

// Steps 1-4: the ray, the world optical thickness tau = sigma R tau_n and the chord
// half-length r = R r_n.
template <class F>
struct FolarFacets {
  RayOffset<F> ray;
  F tau, r;
};
// An eye inside the particle (docs/method.md section 7.10) sees only the part of each chord in
// front of it: the fraction of the radial profile's integral from the chord's far end (-h) to the
// eye's offset a along it (both in units of R, a clamped to [-h, h]):
// F = (3 h^2 (a + h) - (a^3 + h^3)) / (4 h^3), 1 for an eye beyond the chord's near end, 1/2 at its
// midpoint, 0 where the chord vanishes (h = 0).
template <class F>
F frontFraction(F h, F a) {
  const F ac = cg::clamp(a, -h, h);
  const F h2 = h * h, h3 = h2 * h;
  const F front = F(3) * h2 * (ac + h) - (ac * ac * ac + h3);
  return select(h > F(0), front / select(h > F(0), F(4) * h3, F(1)), F(0));
}

// The eye's offset along the ray from the chord's midpoint C + v, positive toward the eye: the
// upper end of the lit range for an eye inside the particle (the thesis's r_cam = |eye - M| is its
// magnitude when M lies in front of the eye).
template <class F>
F eyeOffset(const Vec3T<F>& eye, const Vec3T<F>& m, const Vec3T<F>& d) {
  return dot(eye - m, d);
}

template <class F>
FolarFacets<F> folarFacets(const FolarScene& scene, const Vec3T<F>& eye, const Vec3T<F>& fragment,
                           const Vec3T<F>& centre, F radius, bool enclosing = false) {
  const RayOffset<F> ray = rayOffset(eye, fragment, centre);
  const RaymapSampler::Sample<F> s = sampleFacets(*scene.raymap, ray, radius);
  const F tau = F(scene.sigma) * radius * s.tau;
  if (!enclosing) return {ray, tau, s.r * radius};
  // The eye inside the particle: the chord's part in front of it.
  const F a = eyeOffset(eye, centre + ray.v, ray.d) / radius;
  return {ray, tau * frontFraction(s.r, a), s.r * radius};
}

// Steps 5-10 after folarFacets. enclosing: the eye is inside the particle, whose fragments lie on
// a quad at the near plane (raster/setup.h); M is then the exact midpoint C + v and the lit range
// ends at the eye's own offset (possibly behind M), whatever the scene's midpoint setting.
template <class F>
FolarBeforeDensity<F> folarLaser(const FolarScene& scene, const Vec3T<F>& eye, const Vec3T<F>& fragment,
                                 const Vec3T<F>& centre, F radius, F backgroundDistance,
                                 const RayOffset<F>& ray, F tau, F r, bool enclosing = false) {
  // Step 5: the chord midpoint, the fragment (thesis) or C + v (exact).
  const Vec3T<F> m = enclosing || scene.settings.midpoint == MidpointMode::Exact ? centre + ray.v : fragment;
  const F rCam = enclosing ? eyeOffset(eye, m, ray.d) : length(eye - m);
  const F rBg = backgroundDistance - rCam;  // +inf without a background
  const LaserRay<F> laser = laserRay(scene.laser, m, ray.d);
  const RayRange<F> range = clipToHalfLine(chordRange(r, rCam, rBg), laser);
  const auto lit = !(range.tMin > range.tMax);
  if (!anyOf(lit)) return {tau, F(0), Vec3T<F>{F(0), F(0), F(0)}, lit};  // L is exactly 0 in every lane
  const F x = laserDistance(laser);
  const F tIn = nearestLitOffset(range, laser);
  const Vec3T<F> nIn = m + ray.d * tIn;
  const F q = integratedRadiance(scene, range, laser, x);
  const F a = laserAttenuation(scene, range, laser);
  // A zero factor makes L exactly 0 even where the thesis attenuation overflowed to +inf (its
  // exponent is unbounded near parallel, docs/method.md section 4 step 10): +inf * 0 would be NaN.
  const F qat = select(q == F(0) || tau == F(0), F(0), q * a * tau);
  return {tau, qat, (nIn - centre) / radius, lit};
}

// L = Q A tau Density(N_in), exactly 0 where the density is 0 (see folarLaser).
template <class F>
inline F lightFromDensity(F qat, F dens) {
  return select(dens == F(0), F(0), qat * dens);
}

template <class F>
FolarBeforeDensity<F> folarBeforeDensity(const FolarScene& scene, const Vec3T<F>& eye,
                                         const Vec3T<F>& fragment, const Vec3T<F>& centre, F radius,
                                         F backgroundDistance, bool enclosing = false) {
  const FolarFacets<F> f = folarFacets(scene, eye, fragment, centre, radius, enclosing);
  return folarLaser(scene, eye, fragment, centre, radius, backgroundDistance, f.ray, f.tau, f.r, enclosing);
}

// The FOLAR fragment: world optical thickness and laser radiance. enclosing: the eye is inside
// the particle (folarLaser).
template <class F>
RawFragment<F> folarFragment(const FolarScene& scene, const Vec3T<F>& eye, const Vec3T<F>& fragment,
                             const Vec3T<F>& centre, F radius, F backgroundDistance, bool enclosing = false) {
  const FolarBeforeDensity<F> b =
      folarBeforeDensity(scene, eye, fragment, centre, radius, backgroundDistance, enclosing);
  if (!anyOf(b.lit)) return {b.tau, F(0)};
  const F L = lightFromDensity(b.qat, density(scene.fog, b.densityAt));
  return {b.tau, select(b.lit, L, F(0))};
}

}  // namespace folar
