// The fragment-stage batch kernels (raster/shade.h) for one lane type F, instantiated once per
// instruction set by raster/shade_kernels.cpp (vector sets) and raster/shade.cpp (scalar).
#pragma once

#include "coloring.h"
#include "folar_shader.h"
#include "particle_shader.h"
#include "shade.h"
#include "simd/batch.h"

namespace folar {
namespace {

template <class F>
void folarKernel(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre, float radius, int n, const float* x,
                 const float* y, const float* z, const float* bg, float* tau, float* L) {
  const Vec3T<F> e(eye), c(centre);
  const F rad(radius);
  forEachBatch<F>(n, [&](int i) {
    const FolarRaw<F> raw = folarFragment(scene, e, loadBatch3<F>(x, y, z, i, n), c, rad, loadBatch<F>(bg, i, n));
    storeBatch(raw.tau, tau, i, n);
    storeBatch(raw.L, L, i, n);
  });
}

template <class F>
void particleKernel(const ParticleScene& scene, const Vec3f& centre, float radius, const Vec3f& right,
                    const Vec3f& up, int n, const float* x, const float* y, const float* z, float* tau, float* L) {
  const Vec3T<F> c(centre), r(right), u(up);
  const F rad(radius);
  forEachBatch<F>(n, [&](int i) {
    const FolarRaw<F> raw = particleFragment(scene, loadBatch3<F>(x, y, z, i, n), c, rad, r, u);
    storeBatch(raw.tau, tau, i, n);
    storeBatch(raw.L, L, i, n);
  });
}

template <class F>
void realisticKernel(const RealisticParams& params, int n, const float* tau, const float* L, float* r, float* g,
                     float* b, float* a) {
  forEachBatch<F>(n, [&](int i) {
    const Rgba<F> c = realisticColor(params, loadBatch<F>(tau, i, n), loadBatch<F>(L, i, n));
    storeBatch(c.r, r, i, n);
    storeBatch(c.g, g, i, n);
    storeBatch(c.b, b, i, n);
    storeBatch(c.a, a, i, n);
  });
}

template <class F>
void facetSampleKernel(const RaymapSampler& raymap, const Vec3f& eye, const Vec3f& centre, float radius, int n,
                       const float* x, const float* y, const float* z, float* tauN, float* rN) {
  const Vec3T<F> e(eye), c(centre);
  const F rad(radius);
  forEachBatch<F>(n, [&](int i) {
    const RayOffset<F> ray = rayOffset(e, loadBatch3<F>(x, y, z, i, n), c);
    const RaymapSampler::Sample<F> s = sampleFacets(raymap, ray, rad);
    storeBatch(s.tau, tauN, i, n);
    storeBatch(s.r, rN, i, n);
  });
}

template <class F> constexpr ShadeKernels makeShadeKernels(Isa isa) {
  return {isa, kBatchWidth<F>, &folarKernel<F>, &particleKernel<F>, &realisticKernel<F>, &facetSampleKernel<F>};
}

}  // namespace
}  // namespace folar
