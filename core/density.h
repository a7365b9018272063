// Fog spheroid density (docs/method.md section 1, thesis 3.3.1).
//
// Density(v) = Texture(v) * Distrib(v), v = position relative to the particle centre in units
// of the spheroid radius R. FogParams is the one description of a spheroid's density that the
// lookup-table precompute, the FOLAR fragment shader and the ray-march baseline all share.
#pragma once

#include "cg.h"
#include "noise.h"
#include "vec3.h"

namespace folar {

struct FogParams {
  float alpha = 1.0f;      // noise amplitude; 0 = no noise (Texture = 1)
  float s0 = 1.0f;         // noise frequency scale
  Vec3f v0{0, 0, 0};       // noise offset
  float intensity = 1.0f;  // peak of Distrib at the centre
};

// Distrib(v) = intensity * max(1 - |v|^2, 0)
template <class F>
inline F distrib(const FogParams& fog, const Vec3T<F>& v) {
  return F(fog.intensity) * maxLane(F(1) - dot(v, v), F(0));
}

// Texture(v) = clamp(alpha * fBm(s0 * v + v0) + 1, 0, 2)
template <class F>
inline F texture(const FogParams& fog, const Vec3T<F>& v) {
  const Vec3T<F> p = v * F(fog.s0) + Vec3T<F>(fog.v0);
  return cg::clamp(F(fog.alpha) * fbm(p) + F(1), F(0), F(2));
}

// Outside the unit sphere Distrib is +0 and Texture is finite and >= 0, so the product is +0:
// the fBm is skipped there (for lanes, when no lane is inside), with the same bits.
template <class F>
inline F density(const FogParams& fog, const Vec3T<F>& v) {
  if (!anyOf(dot(v, v) < F(1))) return F(0);
  return texture(fog, v) * distrib(fog, v);
}

// Density with the fBm cut to its first `octaves` terms (fbmOctaves); 5 gives density's bits.
template <class F>
inline F densityOctaves(const FogParams& fog, const Vec3T<F>& v, int octaves) {
  if (!anyOf(dot(v, v) < F(1))) return F(0);
  const Vec3T<F> p = v * F(fog.s0) + Vec3T<F>(fog.v0);
  return cg::clamp(F(fog.alpha) * fbmOctaves(p, octaves) + F(1), F(0), F(2)) * distrib(fog, v);
}

}  // namespace folar
