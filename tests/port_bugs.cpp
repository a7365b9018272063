#include "port_bugs.h"

#include <cmath>

#include "folar_plus_shader.h"

namespace folar::test {

namespace {

// The fragment-stage bugs, each a change of one step of the reference's composition below.
enum class Bug {
  None,
  IlsmWithoutOddExtension,
  WeightsNotNormalised,
  HalfTexelOffsetMissing,
  GroupUpsSwapped,
  RaymapRowsFlipped,
  FacetSlotOffByOne,
  TauWithoutSigmaR,
  RadiusIgnored,
  AttenuationDropped,
  ThesisAttenuationIgnored,
  IncreaseAsDifference,
  NoHalfLine,
  LitRangeNotCutAtBackground,
  ExactMidpointAlways,
  LaserAlongZAssumed,
  PlusAsThesis,
  PlusTransmittanceDropped,
};

// Steps 2-4 (sampleFacets) with the facet-stage bugs.
RaymapSampler::Sample<float> sampleFacetsWith(Bug bug, const RaymapSampler& raymap,
                                              const RayOffset<float>& ray, float radius) {
  const auto slots = facetSlots<float>(traceFacet(ray.d));
  const auto weights = facetWeights(ray.w, slots);
  const float texel = 2.5f / float(raymap.resolution());
  float tau = 0, r = 0, sum = 0;
  for (int s = 0; s < kSlotCount; ++s) {
    if (!(weights[s] > 0.0f)) continue;
    const int group = std::max(slots[bug == Bug::FacetSlotOffByOne ? (s + 1) % kSlotCount : s], 0);
    // The up vectors of groups 0-3 (z) and 4-7 (x) exchanged: groupCoords picks the up by the index.
    const int upOf = bug == Bug::GroupUpsSwapped && group < 8 ? (group < 4 ? group + 4 : group - 4) : group;
    GroupCoords<float> c = groupCoords(ray.w, ray.v, radius, upOf);
    if (bug == Bug::HalfTexelOffsetMissing) c.a += 0.5f * texel, c.b -= 0.5f * texel;  // s N, not s N - 0.5
    if (bug == Bug::RaymapRowsFlipped) c.b = -c.b;
    const RaymapSampler::Sample<float> t = raymap.sample<float>(group, c.a, c.b);
    tau = tau + weights[s] * t.tau;
    r = r + weights[s] * t.r;
    sum = sum + weights[s];
  }
  if (bug == Bug::WeightsNotNormalised) return {tau, r};
  return {tau / sum, r / sum};
}

// Steps 1-4 (folarFacets).
FolarFacets<float> facetsWith(Bug bug, const FolarScene& scene, const Vec3f& eye, const Vec3f& fragment,
                              const Vec3f& centre, float radius, bool enclosing) {
  const RayOffset<float> ray = rayOffset(eye, fragment, centre);
  const RaymapSampler::Sample<float> s = sampleFacetsWith(bug, *scene.raymap, ray, radius);
  const float tau = bug == Bug::TauWithoutSigmaR ? s.tau : scene.sigma * radius * s.tau;
  if (!enclosing) return {ray, tau, s.r * radius};
  const float a = eyeOffset(eye, centre + ray.v, ray.d) / radius;
  return {ray, tau * frontFraction(s.r, a), s.r * radius};
}

// Step 10's Q with its bugs.
float integratedRadianceWith(Bug bug, const FolarScene& scene, const RayRange<float>& range,
                             const LaserRay<float>& laser, float x) {
  const bool general = !(laser.s < kParallelSine);
  if (general && (bug == Bug::IncreaseAsDifference || bug == Bug::IlsmWithoutOddExtension)) {
    const float ux = coordOfX(x), s = laser.s;
    const float lo = laser.q + range.tMin * s, hi = laser.q + range.tMax * s;
    if (bug == Bug::IncreaseAsDifference)
      return (scene.ilsm->integratedAt(ux, hi) - scene.ilsm->integratedAt(ux, lo)) / s;
    // L(|mu|) without its sign: a range across 0 is taken as one side's, from the nearer end to the farther.
    if (lo < 0 && hi > 0) return scene.ilsm->integratedIncrease(ux, std::min(-lo, hi), std::max(-lo, hi)) / s;
  }
  return integratedRadiance(scene, range, laser, x);
}

// The thesis variant (folarFragment) with its bugs.
RawFragment<float> thesisWith(Bug bug, const FolarScene& scene, const Vec3f& eye, const Vec3f& fragment,
                              const Vec3f& centre, float radius, float background, bool enclosing) {
  const FolarFacets<float> f = facetsWith(bug, scene, eye, fragment, centre, radius, enclosing);
  const RayOffset<float>& ray = f.ray;
  const bool exact =
      enclosing || scene.settings.midpoint == MidpointMode::Exact || bug == Bug::ExactMidpointAlways;
  const Vec3f m = exact ? centre + ray.v : fragment;
  const float rCam = enclosing ? eyeOffset(eye, m, ray.d) : length(eye - m);
  const float rBg = (bug == Bug::LitRangeNotCutAtBackground ? INFINITY : background) - rCam;
  const LaserRay<float> laser = laserRay(scene.laser, m, ray.d);
  RayRange<float> range = chordRange(f.r, rCam, rBg);
  if (bug != Bug::NoHalfLine) range = clipToHalfLine(range, laser);
  if (range.tMin > range.tMax) return {f.tau, 0.0f};
  const float x = laserDistance(laser);
  const Vec3f nIn = m + ray.d * nearestLitOffset(range, laser);
  const float q = integratedRadianceWith(bug, scene, range, laser, x);
  float a = laserAttenuation(scene, range, laser);
  if (bug == Bug::AttenuationDropped) a = 1.0f;
  if (bug == Bug::ThesisAttenuationIgnored)
    a = folar::expLane(-scene.sigma * (laser.q + range.tMax * laser.s));
  const float qat = q == 0.0f || f.tau == 0.0f ? 0.0f : q * a * f.tau;
  return {f.tau, lightFromDensity(qat, density(scene.fog, (nIn - centre) / radius))};
}

// The plus variant (folarPlusFragment) with its bugs.
RawFragment<float> plusWith(Bug bug, const FolarScene& scene, const Vec3f& eye, const Vec3f& fragment,
                            const Vec3f& centre, float radius, float background, bool enclosing) {
  if (bug == Bug::PlusAsThesis)
    return thesisWith(Bug::None, scene, eye, fragment, centre, radius, background, enclosing);
  const FolarFacets<float> f = facetsWith(bug, scene, eye, fragment, centre, radius, false);
  PlusBeforeDensity<float> b =
      folarPlusLaser(scene, eye, centre, radius, background, f.ray, f.tau, f.r, enclosing);
  if (bug == Bug::PlusTransmittanceDropped) b.transmittance[0] = b.transmittance[1] = 1.0f;
  if (!b.lit) return {b.tau, 0.0f};
  const float d1 = plusDensity(scene.fog, b.densityAt[0]), d3 = plusDensity(scene.fog, b.densityAt[1]);
  return {b.tau, plusLight(b.sigmaQ, d1, b.transmittance[0], d3, b.transmittance[1])};
}

ShadeFunction shadeWith(Bug bug) {
  return [bug](const FolarScene& s, const Vec3f& eye, const Vec3f& f, const Vec3f& c, float radius, float bg,
               bool enclosing) {
    FolarScene scene = s;
    if (bug == Bug::LaserAlongZAssumed)
      scene.laser.ex = {1, 0, 0}, scene.laser.ey = {0, 1, 0}, scene.laser.ez = {0, 0, 1};
    const float r = bug == Bug::RadiusIgnored ? 1.0f : radius;
    return scene.settings.variant == FolarVariant::Plus ? plusWith(bug, scene, eye, f, c, r, bg, enclosing)
                                                        : thesisWith(bug, scene, eye, f, c, r, bg, enclosing);
  };
}

PortingBug shaderBug(const char* name, const char* description, Bug bug) {
  EmulatedPort port;
  port.shade = shadeWith(bug);
  return {name, description, port};
}

}  // namespace

// The composition above with no bug is the reference's: tests/port_tier_test.cpp checks it gives
// every golden image bit for bit.
ShadeFunction rewrittenReferenceShade() { return shadeWith(Bug::None); }

const std::vector<PortingBug>& portingBugs() {
  static const std::vector<PortingBug> bugs = [] {
    std::vector<PortingBug> v = {
        shaderBug(
            "ilsm-without-odd-extension",
            "the ILSM read at |mu| without its sign: a lit range across the laser's nearest point taken as "
            "one side's increase (docs/method.md section 3.3's odd extension)",
            Bug::IlsmWithoutOddExtension),
        shaderBug("facet-weights-not-normalised", "S = sum w_s S_s without the division by sum w_s (eq. 29)",
                  Bug::WeightsNotNormalised),
        shaderBug(
            "half-texel-offset-missing",
            "the ray-mapped textures read at s N instead of s N - 0.5 (the texel-centre remap forgotten)",
            Bug::HalfTexelOffsetMissing),
        shaderBug("group-up-vectors-swapped", "the up vectors of groups 0-3 (z) and 4-7 (x) exchanged",
                  Bug::GroupUpsSwapped),
        shaderBug("raymap-rows-flipped", "the ray-mapped textures' v axis flipped (rows uploaded bottom up)",
                  Bug::RaymapRowsFlipped),
        shaderBug("facet-slot-off-by-one", "each slot's texture read from the next slot's group",
                  Bug::FacetSlotOffByOne),
        shaderBug("tau-without-sigma-r", "tau_n used where sigma R tau_n belongs (step 4)",
                  Bug::TauWithoutSigmaR),
        shaderBug("radius-ignored", "every normalisation by the particle's radius R dropped (R taken as 1)",
                  Bug::RadiusIgnored),
        shaderBug("laser-attenuation-dropped", "A = 1 in L = Q A tau Density (step 10)",
                  Bug::AttenuationDropped),
        shaderBug("thesis-attenuation-ignored",
                  "the scaled attenuation used where the scene asks for the thesis's",
                  Bug::ThesisAttenuationIgnored),
        shaderBug(
            "increase-as-difference-of-lookups",
            "Q formed as the difference of two ILSM lookups, which can go negative (docs/method.md section "
            "7.4)",
            Bug::IncreaseAsDifference),
        shaderBug("laser-as-a-line",
                  "the laser taken as an infinite line: the range not clipped to z >= 0 (step 7)",
                  Bug::NoHalfLine),
        shaderBug("lit-range-not-cut-at-background",
                  "the background's distance kept out of the lit range (r_bg = +inf, step 6)",
                  Bug::LitRangeNotCutAtBackground),
        shaderBug("exact-midpoint-always",
                  "M = C + v where the scene asks for the fragment midpoint (step 5)",
                  Bug::ExactMidpointAlways),
        shaderBug("laser-along-z-assumed", "the laser frame's rotation skipped: only its origin subtracted",
                  Bug::LaserAlongZAssumed),
        shaderBug("plus-as-thesis", "the thesis variant rendered where the scene asks for the plus variant",
                  Bug::PlusAsThesis),
        shaderBug("plus-transmittance-dropped", "T(t_k) = 1 in the plus variant's radiance (section 8, P10)",
                  Bug::PlusTransmittanceDropped),
    };
    auto add = [&](const char* name, const char* description, auto set) {
      EmulatedPort port;
      set(port);
      v.push_back({name, description, port});
    };
    add("background-depth-test-skipped", "fragments behind the background plane shaded and blended",
        [](EmulatedPort& p) { p.skipDepthTest = true; });
    add("blended-front-to-back", "particles sorted nearest first",
        [](EmulatedPort& p) { p.frontToBack = true; });
    add("no-enclosing-form", "a particle around the eye drawn as its billboard with the outside form",
        [](EmulatedPort& p) { p.noEnclosingForm = true; });
    add("right-eye-with-left-frustum", "the right eye rendered through the left eye's angles (not mirrored)",
        [](EmulatedPort& p) { p.rightEyeWithLeftFrustum = true; });
    add("pixel-centres-at-corners", "fragments at (px, py) instead of (px + 0.5, py + 0.5)",
        [](EmulatedPort& p) { p.offsetX = p.offsetY = -0.5; });
    add("expm1-as-exp-minus-one", "e^x - 1 formed as exp(x) - 1 in the ILSM's increase (GLSL has no expm1)",
        [](EmulatedPort& p) { p.shade = emulatedLanes("naive-expm1").shade; });
    return v;
  }();
  return bugs;
}

}  // namespace folar::test
