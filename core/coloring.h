// Coloring: step 11 of the FOLAR fragment stage (thesis 3.4.4), shared by every method.
//
// Raw: (tau, L, ln L, 1); several particles add R and G (blend One One) and B = ln(G) is taken
// at resolve (-inf where G = 0, the only non-finite value an image may hold). Realistic (eqs.
// 41-46): a premultiplied colour C for back-to-front "over" blending, dst = C + (1 - C.a) dst.
#pragma once

#include "cg.h"
#include "elementary.h"
#include "vec3.h"

namespace folar {

// A fragment's raw result, the input of both colorings: the world optical thickness tau along its
// ray and the laser radiance L it scatters toward the eye.
template <class F>
struct RawFragment {
  F tau, L;
};

template <class F>
struct Rgba {
  F r, g, b, a;
};

struct RealisticParams {
  Vec3f fogColor{0.8f, 0.8f, 0.8f};
  float fogOpacity = 1.0f;  // alpha_fog
  Vec3f laserColor{1.0f, 0.1f, 0.1f};
  float a = 0.1f, b = 1.0f;  // eqs. 43-44
};

// Eqs. 41-46: aa = lerp(alpha_fog, 0, exp(-tau)), Ca = (fog.rgb, aa); ar = 1 - 1/(1 + clamp(a L, 0, 1));
// Cr = lerp((laser.rgb, ar), (1, 1, 1, ar), clamp(1 - (a L)^(-b), 0, 1)) (the whitening is 0 where
// L = 0); C = Ca aa + Cr ar, all four components.
template <class F>
Rgba<F> realisticColor(const RealisticParams& p, F tau, F L) {
  const F aa = cg::lerp(F(p.fogOpacity), F(0), expLane(-tau));
  const F aL = F(p.a) * L;
  const F ar = F(1) - F(1) / (F(1) + cg::clamp(aL, F(0), F(1)));
  // (a L)^(-b) = exp(-b log(a L)): +inf at L = 0, so the whitening clamps to 0 there.
  const F white = cg::clamp(F(1) - expLane(F(-p.b) * logLane(aL)), F(0), F(1));
  const F crR = cg::lerp(F(p.laserColor.x), F(1), white), crG = cg::lerp(F(p.laserColor.y), F(1), white),
          crB = cg::lerp(F(p.laserColor.z), F(1), white);
  return {F(p.fogColor.x) * aa + crR * ar, F(p.fogColor.y) * aa + crG * ar, F(p.fogColor.z) * aa + crB * ar,
          aa * aa + ar * ar};
}

// Premultiplied over, back to front: dst = C + (1 - C.a) dst.
template <class F>
Rgba<F> blendOver(const Rgba<F>& c, const Rgba<F>& dst) {
  const F k = F(1) - c.a;
  return {c.r + k * dst.r, c.g + k * dst.g, c.b + k * dst.b, c.a + k * dst.a};
}

}  // namespace folar
