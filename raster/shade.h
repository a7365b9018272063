// The fragment stages as dispatched batch kernels, for the rasterizer: one call shades a batch of
// fragments of one particle seen from one eye, in vectors of the active instruction set's width
// (core/isa.h: 1 scalar, 4 SSE4, 8 AVX2, 16 AVX-512, which evaluates two registers side by side:
// ShadeKernels::width = 32). The last partial vector is padded by
// repeating the last fragment; results are written for the `count` fragments only, each the
// bits of the scalar template (folarFragment<float>, particleFragment<float>,
// realisticColor<float>) for that fragment (tests/isa_test.cpp, tests/isa_golden_test.cpp).
// Pure functions of their arguments: callable from any number of threads at once.
//
// Batches of any size work; a multiple of shadeKernels().width (32 covers every set) avoids
// padded lanes. Arrays are structure-of-arrays, unaligned is fine, inputs and outputs must not
// overlap.
#pragma once

#include <cstdint>

#include "coloring.h"
#include "folar_shader.h"
#include "isa.h"
#include "particle_shader.h"

namespace folar {

// FOLAR (docs/method.md section 4): fragment i at world position (x[i], y[i], z[i]) on the billboard of
// the particle (centre, radius), seen from eye, with the opaque background at distance bg[i]
// along the eye ray (+inf for none) -> world optical thickness tau[i] and laser radiance L[i].
void shadeFolar(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre, float radius, int count,
                const float* x, const float* y, const float* z, const float* bg, float* tau, float* L);

// The classic particle fog (raster/particle_shader.h): the card's unit axes right and up.
void shadeParticle(const ParticleScene& scene, const Vec3f& centre, float radius, const Vec3f& right,
                   const Vec3f& up, int count, const float* x, const float* y, const float* z, float* tau,
                   float* L);

// Realistic coloring (eqs. 41-46) of tau[i], L[i]: the premultiplied colour (r, g, b, a)[i].
void colorRealistic(const RealisticParams& params, int count, const float* tau, const float* L, float* r,
                    float* g, float* b, float* a);

// The same for one given set, plus stage kernels for benchmarks: steps 1-4 alone (facet
// tracing, the three ray-mapped samples and their blend: normalised tau_n and r_n), and the laser
// stages.
struct ShadeKernels {
  Isa isa;
  int width;  // lanes per kernel vector: isaWidth(isa), or twice that (AVX-512: two registers side by side)
  void (*folar)(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre, float radius, int count,
                const float* x, const float* y, const float* z, const float* bg, float* tau, float* L);
  void (*particle)(const ParticleScene& scene, const Vec3f& centre, float radius, const Vec3f& right,
                   const Vec3f& up, int count, const float* x, const float* y, const float* z, float* tau,
                   float* L);
  void (*realistic)(const RealisticParams& params, int count, const float* tau, const float* L, float* r,
                    float* g, float* b, float* a);
  void (*facetSample)(const RaymapSampler& raymap, const Vec3f& eye, const Vec3f& centre, float radius,
                      int count, const float* x, const float* y, const float* z, float* tauN, float* rN);
  // Steps 1 and 5-10 without the facet sample and the density: the lit range of a chord of
  // half-length r = R, Q and the attenuation A (for the stage benchmarks).
  void (*laserStages)(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre, float radius, int count,
                      const float* x, const float* y, const float* z, const float* bg, float* Q, float* A);
  // The same two shaders for a particle that encloses the eye (its fragments on a quad at the
  // near plane; docs/method.md section 7.10): folarFragment(..., enclosing = true) and
  // particleFragmentEnclosing.
  void (*folarEnclosing)(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre, float radius,
                         int count, const float* x, const float* y, const float* z, const float* bg,
                         float* tau, float* L);
  void (*particleEnclosing)(const ParticleScene& scene, const Vec3f& eye, const Vec3f& centre, float radius,
                            const Vec3f& right, const Vec3f& up, int count, const float* x, const float* y,
                            const float* z, float* tau, float* L);
};

// The kernels of the active set, or of a given one (throws std::runtime_error when the CPU
// lacks it; Auto = bestIsa()).
const ShadeKernels& shadeKernels();
const ShadeKernels& shadeKernels(Isa isa);

}  // namespace folar
