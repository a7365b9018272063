// The fragment-stage batch kernels (raster/shade.h) for one lane type F, instantiated once per
// instruction set by raster/shade_kernels.cpp (vector sets) and raster/shade.cpp (scalar).
#pragma once

#include <type_traits>

#include "coloring.h"
#include "folar_plus_shader.h"
#include "folar_shader.h"
#include "particle_shader.h"
#include "shade.h"
#include "simd/batch.h"

namespace folar {
namespace {

// The plus variant (raster/folar_plus_shader.h) in the same three passes: the facets, the laser
// stages with the two sample points and their transmittances, then the two densities of every lit
// fragment gathered into vectors of G. L = plusLight per fragment as in folarPlusFragment, so the
// bits are the same.
template <class F, class G, bool Enclosing>
FOLAR_KERNEL void folarPlusKernel(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre,
                                  float radius, int n, const float* x, const float* y, const float* z,
                                  const float* bg, float* tau, float* L) {
  if constexpr (std::is_same_v<F, float>) {
    for (int i = 0; i < n; ++i) {
      const RawFragment<float> raw =
          folarPlusFragment(scene, eye, Vec3f{x[i], y[i], z[i]}, centre, radius, bg[i], Enclosing);
      tau[i] = raw.tau, L[i] = raw.L;
    }
  } else {
    const Vec3T<F> e(eye), c(centre);
    const F rad(radius);
    constexpr int W = kBatchWidth<F>, kChunk = 256, S = kPlusSamples;
    // Per lit fragment j: sample k's density argument at [k * kChunk + j], its transmittance beside.
    alignas(64) float r[kChunk], sigmaQ[kChunk], dx[S * kChunk], dy[S * kChunk], dz[S * kChunk],
        trans[S * kChunk], dens[S * kChunk];
    int litIndex[kChunk];
    for (int c0 = 0; c0 < n; c0 += kChunk) {
      const int m = n - c0 < kChunk ? n - c0 : kChunk;
      const float *xc = x + c0, *yc = y + c0, *zc = z + c0;
      forEachBatch<F>(m, [&](int i) {
        const FolarFacets<F> f = folarFacets(scene, e, loadBatch3<F>(xc, yc, zc, i, m), c, rad);
        storeBatch(f.tau, tau + c0, i, m);  // the whole chord's; the laser pass writes the final tau
        storeBatch(f.r, r, i, m);
      });
      int lit = 0;
      forEachBatch<F>(m, [&](int i) {
        const Vec3T<F> fragment = loadBatch3<F>(xc, yc, zc, i, m);
        const PlusBeforeDensity<F> b =
            folarPlusLaser(scene, e, c, rad, loadBatch<F>(bg + c0, i, m), rayOffset(e, fragment, c),
                           loadBatch<F>(tau + c0, i, m), loadBatch<F>(r, i, m), Enclosing);
        storeBatch(b.tau, tau + c0, i, m);
        alignas(64) float tq[W], tl[W], tx[S][W], ty[S][W], tz[S][W], tt[S][W];
        b.sigmaQ.store(tq);
        for (int k = 0; k < S; ++k)
          b.densityAt[k].x.store(tx[k]), b.densityAt[k].y.store(ty[k]), b.densityAt[k].z.store(tz[k]),
              b.transmittance[k].store(tt[k]);
        select(b.lit, F(1.0f), F(0.0f)).store(tl);
        for (int l = 0; l < W && i + l < m; ++l) {
          if (tl[l] != 0.0f) {
            litIndex[lit] = c0 + i + l, sigmaQ[lit] = tq[l];
            for (int k = 0; k < S; ++k) {
              const int at = k * kChunk + lit;
              dx[at] = tx[k][l], dy[at] = ty[k][l], dz[at] = tz[k][l], trans[at] = tt[k][l];
            }
            ++lit;
          } else {
            L[c0 + i + l] = 0.0f;
          }
        }
      });
      for (int k = 0; k < S; ++k) {
        const int o = k * kChunk;
        forEachBatch<G>(lit, [&](int i) {
          storeBatch(plusDensity(scene.fog, loadBatch3<G>(dx + o, dy + o, dz + o, i, lit)), dens + o, i, lit);
        });
      }
      for (int j = 0; j < lit; ++j)
        L[litIndex[j]] = plusLight(sigmaQ[j], dens[j], trans[j], dens[kChunk + j], trans[kChunk + j]);
    }
  }
}

// FOLAR in three passes over chunks of the batch, each a small loop the compiler keeps in
// registers: the facet stage (steps 1-4) in vectors of F, the laser stages (steps 5-10, the ray
// recomputed) in vectors of F, then the density at the lit fragments only, gathered into vectors
// of G. L = Q A tau Density per fragment as in folarFragment, so the bits are the same; unlit
// fragments get L = +0 and cost no noise.
template <class F, class G, bool Enclosing = false>
FOLAR_KERNEL void folarKernel(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre, float radius,
                              int n, const float* x, const float* y, const float* z, const float* bg,
                              float* tau, float* L) {
  const Vec3T<F> e(eye), c(centre);
  const F rad(radius);
  if (scene.settings.variant == FolarVariant::Plus)
    return folarPlusKernel<F, G, Enclosing>(scene, eye, centre, radius, n, x, y, z, bg, tau, L);
  if constexpr (std::is_same_v<F, float>) {
    for (int i = 0; i < n; ++i) {
      const RawFragment<float> raw =
          folarFragment(scene, eye, Vec3f{x[i], y[i], z[i]}, centre, radius, bg[i], Enclosing);
      tau[i] = raw.tau, L[i] = raw.L;
    }
  } else {
    constexpr int W = kBatchWidth<F>, kChunk = 256;
    alignas(64) float r[kChunk], qat[kChunk], dx[kChunk], dy[kChunk], dz[kChunk], dens[kChunk];
    int litIndex[kChunk];
    for (int c0 = 0; c0 < n; c0 += kChunk) {
      const int m = n - c0 < kChunk ? n - c0 : kChunk;
      const float *xc = x + c0, *yc = y + c0, *zc = z + c0;
      forEachBatch<F>(m, [&](int i) {
        const FolarFacets<F> f = folarFacets(scene, e, loadBatch3<F>(xc, yc, zc, i, m), c, rad, Enclosing);
        storeBatch(f.tau, tau + c0, i, m);
        storeBatch(f.r, r, i, m);
      });
      int lit = 0;
      forEachBatch<F>(m, [&](int i) {
        const Vec3T<F> fragment = loadBatch3<F>(xc, yc, zc, i, m);
        const FolarBeforeDensity<F> b =
            folarLaser(scene, e, fragment, c, rad, loadBatch<F>(bg + c0, i, m), rayOffset(e, fragment, c),
                       loadBatch<F>(tau + c0, i, m), loadBatch<F>(r, i, m), Enclosing);
        alignas(64) float tq[W], tx[W], ty[W], tz[W], tl[W];
        b.qat.store(tq), b.densityAt.x.store(tx), b.densityAt.y.store(ty), b.densityAt.z.store(tz);
        select(b.lit, F(1.0f), F(0.0f)).store(tl);
        for (int k = 0; k < W && i + k < m; ++k) {
          if (tl[k] != 0.0f) {
            litIndex[lit] = c0 + i + k, qat[lit] = tq[k], dx[lit] = tx[k], dy[lit] = ty[k], dz[lit] = tz[k];
            ++lit;
          } else {
            L[c0 + i + k] = 0.0f;
          }
        }
      });
      forEachBatch<G>(lit, [&](int i) {
        storeBatch(density(scene.fog, loadBatch3<G>(dx, dy, dz, i, lit)), dens, i, lit);
      });
      for (int j = 0; j < lit; ++j) L[litIndex[j]] = lightFromDensity(qat[j], dens[j]);
    }
  }
}

template <class F>
FOLAR_KERNEL void particleKernel(const ParticleScene& scene, const Vec3f& centre, float radius,
                                 const Vec3f& right, const Vec3f& up, int n, const float* x, const float* y,
                                 const float* z, float* tau, float* L) {
  const Vec3T<F> c(centre), r(right), u(up);
  const F rad(radius);
  forEachBatch<F>(n, [&](int i) {
    const RawFragment<F> raw = particleFragment(scene, loadBatch3<F>(x, y, z, i, n), c, rad, r, u);
    storeBatch(raw.tau, tau, i, n);
    storeBatch(raw.L, L, i, n);
  });
}

template <class F>
FOLAR_KERNEL void particleEnclosingKernel(const ParticleScene& scene, const Vec3f& eye, const Vec3f& centre,
                                          float radius, const Vec3f& right, const Vec3f& up, int n,
                                          const float* x, const float* y, const float* z, float* tau,
                                          float* L) {
  const Vec3T<F> e(eye), c(centre), r(right), u(up);
  const F rad(radius);
  forEachBatch<F>(n, [&](int i) {
    const RawFragment<F> raw =
        particleFragmentEnclosing(scene, e, loadBatch3<F>(x, y, z, i, n), c, rad, r, u);
    storeBatch(raw.tau, tau, i, n);
    storeBatch(raw.L, L, i, n);
  });
}

template <class F>
FOLAR_KERNEL void realisticKernel(const RealisticParams& params, int n, const float* tau, const float* L,
                                  float* r, float* g, float* b, float* a) {
  forEachBatch<F>(n, [&](int i) {
    const Rgba<F> c = realisticColor(params, loadBatch<F>(tau, i, n), loadBatch<F>(L, i, n));
    storeBatch(c.r, r, i, n);
    storeBatch(c.g, g, i, n);
    storeBatch(c.b, b, i, n);
    storeBatch(c.a, a, i, n);
  });
}

template <class F>
FOLAR_KERNEL void facetSampleKernel(const RaymapSampler& raymap, const Vec3f& eye, const Vec3f& centre,
                                    float radius, int n, const float* x, const float* y, const float* z,
                                    float* tauN, float* rN) {
  const Vec3T<F> e(eye), c(centre);
  const F rad(radius);
  forEachBatch<F>(n, [&](int i) {
    const RayOffset<F> ray = rayOffset(e, loadBatch3<F>(x, y, z, i, n), c);
    const RaymapSampler::Sample<F> s = sampleFacets(raymap, ray, rad);
    storeBatch(s.tau, tauN, i, n);
    storeBatch(s.r, rN, i, n);
  });
}

template <class F>
FOLAR_KERNEL void laserStagesKernel(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre,
                                    float radius, int n, const float* x, const float* y, const float* z,
                                    const float* bg, float* Q, float* A) {
  const Vec3T<F> e(eye), c(centre);
  const F rad(radius);
  forEachBatch<F>(n, [&](int i) {
    const Vec3T<F> fragment = loadBatch3<F>(x, y, z, i, n);
    const RayOffset<F> ray = rayOffset(e, fragment, c);
    const Vec3T<F> m = scene.settings.midpoint == MidpointMode::Exact ? c + ray.v : fragment;
    const F rCam = length(e - m);
    const LaserRay<F> laser = laserRay(scene.laser, m, ray.d);
    const RayRange<F> range = clipToHalfLine(chordRange(rad, rCam, loadBatch<F>(bg, i, n) - rCam), laser);
    storeBatch(integratedRadiance(scene, range, laser, laserDistance(laser)), Q, i, n);
    storeBatch(laserAttenuation(scene, range, laser), A, i, n);
  });
}

template <class F, class G = F>
constexpr ShadeKernels makeShadeKernels(Isa isa) {
  return {isa,
          kBatchWidth<F>,
          &folarKernel<F, G>,
          &particleKernel<G>,
          &realisticKernel<F>,
          &facetSampleKernel<F>,
          &laserStagesKernel<F>,
          &folarKernel<F, G, true>,
          &particleEnclosingKernel<G>};
}

}  // namespace
}  // namespace folar
