// The classic particle fog that FOLAR replaces (docs/spec-resolutions.md, "classic particle fog").
//
// Each billboard is a flat card textured in its own coordinates: (u, v) = ((x - C) . right,
// (x - C) . up) / R, the quad's axes as built for the eye it faces, so u, v are in [-1, 1] on the
// quad and the pattern turns with the quad (with the head, under a head roll). Per fragment:
//   d(u, v) = Density((u, v, 0))                     core's fBm texture x distribution on the card's
//                                                    plane: the same noise, falloff and FogParams
//   tau     = sigma * d(u, v) * 2 R sqrt(1 - u^2 - v^2)   the card's alpha as the optical depth of
//                                                    the particle sphere's chord behind (u, v)
//   L       = L_sigma(x) * (1 - exp(-tau))           the card lit by the laser where it stands:
//                                                    all of its fog at the fragment's position x,
//                                                    so the in-scatter integral sum sigma L_sigma T
//                                                    ds collapses to L_sigma (1 - T); 0 behind the
//                                                    laser's origin (laser-space z < 0)
// tau and L go through the same raw or realistic coloring as FOLAR's. Nothing depends on the eye
// except through the quad's orientation: that is the flatness FOLAR exists to remove.
#pragma once

#include "coloring.h"
#include "density.h"
#include "frames.h"
#include "lut_sampling.h"

namespace folar {

struct ParticleScene {
  float sigma = 1.0f;
  FogParams fog;
  LaserFrame laser;
  const LsmSampler* lsm = nullptr;
};

// One fragment (or a batch of lanes) of the classic shader: world position on the card, the
// particle's centre and radius, and the card's unit axes.
template <class F>
RawFragment<F> particleFragment(const ParticleScene& scene, const Vec3T<F>& fragment, const Vec3T<F>& centre,
                                F radius, const Vec3T<F>& right, const Vec3T<F>& up) {
  const Vec3T<F> rel = fragment - centre;
  const F u = dot(rel, right) / radius, v = dot(rel, up) / radius;
  const F inside = F(1) - (u * u + v * v);
  const F thickness = F(2) * radius * sqrtLane(cg::max(inside, F(0)));
  const F d = density(scene.fog, Vec3T<F>{u, v, F(0)});
  const F tau = F(scene.sigma) * d * thickness;
  const Vec3T<F> q = scene.laser.pointToLaser(fragment);
  const F x = sqrtLane(q.x * q.x + q.y * q.y);
  const F lit = select(q.z >= F(0), scene.lsm->radiance(x), F(0));
  const F L = select(tau > F(0), lit * (F(1) - expLane(-tau)), F(0));
  return {tau, L};
}

// The card of a particle that encloses the eye (docs/method.md section 7.10): a quad at the near
// plane, textured like any card at its fragment's (u, v) on the card's axes (the eye's camera
// axes), with the optical depth of the particle's chord along the fragment's ray in front of the
// eye: sigma d(u, v) max(0, h - s), h the chord's half-length and s the eye's offset along the ray
// from the chord's midpoint (world units). L as for any card.
template <class F>
RawFragment<F> particleFragmentEnclosing(const ParticleScene& scene, const Vec3T<F>& eye,
                                         const Vec3T<F>& fragment, const Vec3T<F>& centre, F radius,
                                         const Vec3T<F>& right, const Vec3T<F>& up) {
  const Vec3T<F> rel = fragment - centre;
  const F u = dot(rel, right) / radius, v = dot(rel, up) / radius;
  const Vec3T<F> w = normalize(fragment - eye);
  const Vec3T<F> e = eye - centre;
  const F along = dot(e, w);                  // the eye's offset from the ray's point nearest C
  const F miss2 = dot(e, e) - along * along;  // squared distance of the ray from C
  const F h = sqrtLane(cg::max(radius * radius - miss2, F(0)));
  const F front = cg::clamp(h - along, F(0), F(2) * h);
  const F d = density(scene.fog, Vec3T<F>{u, v, F(0)});
  const F tau = F(scene.sigma) * d * front;
  const Vec3T<F> q = scene.laser.pointToLaser(fragment);
  const F x = sqrtLane(q.x * q.x + q.y * q.y);
  const F lit = select(q.z >= F(0), scene.lsm->radiance(x), F(0));
  const F L = select(tau > F(0), lit * (F(1) - expLane(-tau)), F(0));
  return {tau, L};
}

}  // namespace folar
