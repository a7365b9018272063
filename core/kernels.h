// Dispatched batch kernels of core's per-sample math, one set per instruction set (core/isa.h).
//
// Each kernel evaluates `count` independent points (structure of arrays) in vectors of its set's
// width, the last partial vector padded by repeating the last point; outputs are written for the
// `count` points only. Every set gives, point for point, the bits of the scalar float templates
// (tests/isa_test.cpp). Inputs and outputs may not overlap unless stated.
#pragma once

#include <cstdint>

#include "density.h"
#include "frames.h"
#include "isa.h"
#include "lut_sampling.h"
#include "vec3.h"

namespace folar {

// Element-wise operations for the lane tests: out[i] = op(a[i]) or op(a[i], b[i]). Comparisons
// give 1.0f or 0.0f; Trunc gives asFloat(truncToInt(a)) (|a| < 2^31); the integer operations
// act on asInt(a) and asInt(b) and give asFloat of the integer result; Gather reads a fixed
// 1024-entry table at asInt(a) & 1023.
enum class UnaryOp { Neg, Abs, Floor, Sqrt, Exp, Log, Atan, Trunc, ToFloat, Gather, GatherInt };
enum class BinaryOp {
  Add,
  Sub,
  Mul,
  Div,
  Min,
  Max,
  CopySign,
  Atan2,
  Lt,
  Le,
  Gt,
  Ge,
  Eq,
  Ne,
  Select,
  IntAdd,
  IntSub,
  IntMul,
  IntAnd,
  IntOr,
  IntShl,
  IntShr,
  IntLt,
  IntEq,
  IntMin,
  IntMax,
  AndMask,
  OrMask,
  NotMask,
  Any
};

// A list of particles for densitySum: centres and the radii R = size / 2 (as float).
struct ParticleList {
  int count;
  const float *cx, *cy, *cz, *radius;
};

struct CoreKernels {
  Isa isa;
  int width;  // lanes per kernel vector: isaWidth(isa), or twice that (AVX-512 evaluates two side by side)
  void (*unary)(UnaryOp op, int count, const float* a, float* out);
  void (*binary)(BinaryOp op, int count, const float* a, const float* b, float* out);
  // snoise(p), fbm(p)
  void (*snoise)(int count, const float* x, const float* y, const float* z, float* out);
  void (*fbm)(int count, const float* x, const float* y, const float* z, float* out);
  // the same in a given form of the noise (core/noise.h; the kernels above use the set's own)
  void (*snoiseAs)(NoiseForm form, int count, const float* x, const float* y, const float* z, float* out);
  void (*fbmAs)(NoiseForm form, int count, const float* x, const float* y, const float* z, float* out);
  // Density(v), and Texture(v) and Distrib(v) separately (v in units of R)
  void (*density)(const FogParams& fog, int count, const float* x, const float* y, const float* z,
                  float* out);
  void (*textureDistrib)(const FogParams& fog, int count, const float* x, const float* y, const float* z,
                         float* texture, float* distrib);
  // sum over particles in list order of sigma * Density((p - C) / R), starting from +0
  void (*densitySum)(const FogParams& fog, float sigma, const ParticleList& particles, int count,
                     const float* x, const float* y, const float* z, float* out);
  // The ray-march's samples (baseline/raymarch.cpp): sigma[i] as densitySum, and at the sample's
  // laser-space position q: laserZ[i] = q.z and radiance[i] = lsm.radiance(sqrt(q.x^2 + q.y^2)).
  void (*marchSamples)(const FogParams& fog, float sigma, const ParticleList& particles,
                       const LaserFrame& laser, const LsmSampler& lsm, int count, const float* x,
                       const float* y, const float* z, float* sigmaOut, float* laserZ, float* radiance);
  // traceFacet(d) and the four slot weights facetWeights(-d, facetSlots(facet)); weights[4 i + s]
  void (*facets)(int count, const float* dx, const float* dy, const float* dz, int32_t* facet,
                 float* weights);
  void (*raymapSample)(const RaymapSampler& sampler, int count, const int32_t* group, const float* a,
                       const float* b, float* tau, float* r);
  void (*lsmRadiance)(const LsmSampler& sampler, int count, const float* x, float* out);
  void (*ilsmIntegrated)(const IlsmSampler& sampler, int count, const float* x, const float* mu, float* out);
};

// The kernels of the active set (activeIsa()), or of a given one (throws std::runtime_error when
// the CPU lacks it; Auto = bestIsa()).
const CoreKernels& coreKernels();
const CoreKernels& coreKernels(Isa isa);

}  // namespace folar
