// core's batch kernels (core/kernels.h) for one lane type F, instantiated once per instruction
// set by core/simd/core_kernels.cpp (vector sets) and core/kernels.cpp (scalar).
#pragma once

#include <array>

#include "density.h"
#include "elementary.h"
#include "icosahedron.h"
#include "kernels.h"
#include "lut_sampling.h"
#include "noise.h"
#include "simd/batch.h"

namespace folar {
namespace {

// The fixed tables of the Gather lane tests.
constexpr std::array<float, 1024> kTestFloatTable = [] {
  std::array<float, 1024> t{};
  for (int i = 0; i < 1024; ++i) t[i] = static_cast<float>((i * 7919) % 1024) * 0.37f - 150.0f;
  return t;
}();
constexpr std::array<int32_t, 1024> kTestIntTable = [] {
  std::array<int32_t, 1024> t{};
  for (int i = 0; i < 1024; ++i) t[i] = (i * 7919) % 1024 - 500;
  return t;
}();

template <class F>
F boolLanes(MaskOf<F> m) {
  return select(m, F(1.0f), F(0.0f));
}

template <class F>
FOLAR_KERNEL void unaryKernel(UnaryOp op, int n, const float* a, float* out) {
  using I = IntOf<F>;
  forEachBatch<F>(n, [&](int i) {
    const F x = loadBatch<F>(a, i, n);
    F r(0.0f);
    switch (op) {
      case UnaryOp::Neg:
        r = -x;
        break;
      case UnaryOp::Abs:
        r = absLane(x);
        break;
      case UnaryOp::Floor:
        r = floorLane(x);
        break;
      case UnaryOp::Sqrt:
        r = sqrtLane(x);
        break;
      case UnaryOp::Exp:
        r = expLane(x);
        break;
      case UnaryOp::Log:
        r = logLane(x);
        break;
      case UnaryOp::Atan:
        r = atanLane(x);
        break;
      case UnaryOp::Trunc:
        r = asFloat(truncToInt(x));
        break;
      case UnaryOp::ToFloat:
        r = toFloat(asInt(x));
        break;
      case UnaryOp::Gather:
        r = gatherTable(kTestFloatTable.data(), asInt(x) & I(1023));
        break;
      case UnaryOp::GatherInt:
        r = asFloat(gatherTable(kTestIntTable.data(), asInt(x) & I(1023)));
        break;
    }
    storeBatch(r, out, i, n);
  });
}

// The lane tests divide by zero on purpose (IEEE's +-inf and NaN are what they check), so the
// sanitizer's float-divide-by-zero check is off for this one division.
template <class F>
FOLAR_NO_SANITIZE_FLOAT_DIVIDE inline F ieeeDivide(F a, F b) {
  return a / b;
}

template <class F>
FOLAR_KERNEL void binaryKernel(BinaryOp op, int n, const float* a, const float* b, float* out) {
  using I = IntOf<F>;
  forEachBatch<F>(n, [&](int i) {
    const F x = loadBatch<F>(a, i, n), y = loadBatch<F>(b, i, n);
    // Integer operands small enough that + - * cannot overflow (signed overflow is undefined
    // for the scalar reference).
    const I ix = asInt(x) >> 17, iy = asInt(y) >> 17;
    F r(0.0f);
    switch (op) {
      case BinaryOp::Add:
        r = x + y;
        break;
      case BinaryOp::Sub:
        r = x - y;
        break;
      case BinaryOp::Mul:
        r = x * y;
        break;
      case BinaryOp::Div:
        r = ieeeDivide(x, y);
        break;
      case BinaryOp::Min:
        r = minLane(x, y);
        break;
      case BinaryOp::Max:
        r = maxLane(x, y);
        break;
      case BinaryOp::CopySign:
        r = copySign(x, y);
        break;
      case BinaryOp::Atan2:
        r = atan2Lane(x, y);
        break;
      case BinaryOp::Lt:
        r = boolLanes<F>(x < y);
        break;
      case BinaryOp::Le:
        r = boolLanes<F>(x <= y);
        break;
      case BinaryOp::Gt:
        r = boolLanes<F>(x > y);
        break;
      case BinaryOp::Ge:
        r = boolLanes<F>(x >= y);
        break;
      case BinaryOp::Eq:
        r = boolLanes<F>(x == y);
        break;
      case BinaryOp::Ne:
        r = boolLanes<F>(x != y);
        break;
      case BinaryOp::Select:
        r = select(asInt(x) < asInt(y), x, y);
        break;
      case BinaryOp::IntAdd:
        r = asFloat(ix + iy);
        break;
      case BinaryOp::IntSub:
        r = asFloat(ix - iy);
        break;
      case BinaryOp::IntMul:
        r = asFloat(ix * iy);
        break;
      case BinaryOp::IntAnd:
        r = asFloat(asInt(x) & asInt(y));
        break;
      case BinaryOp::IntOr:
        r = asFloat(asInt(x) | asInt(y));
        break;
      case BinaryOp::IntShl:
        r = asFloat((asInt(x) & I(0xffff)) << 7);
        break;
      case BinaryOp::IntShr:
        r = asFloat(asInt(x) >> 7);
        break;
      case BinaryOp::IntLt:
        r = boolLanes<F>(asInt(x) < asInt(y));
        break;
      case BinaryOp::IntEq:
        r = boolLanes<F>((asInt(x) & I(3)) == (asInt(y) & I(3)));
        break;
      case BinaryOp::IntMin:
        r = asFloat(minInt(asInt(x), asInt(y)));
        break;
      case BinaryOp::IntMax:
        r = asFloat(maxInt(asInt(x), asInt(y)));
        break;
      case BinaryOp::AndMask:
        r = boolLanes<F>(x < y && y < F(1.0f));
        break;
      case BinaryOp::OrMask:
        r = boolLanes<F>(x < y || x != x);
        break;
      case BinaryOp::NotMask:
        r = boolLanes<F>(!(x < y));
        break;
      case BinaryOp::Any:
        r = F(anyOf(x < y) ? 1.0f : 0.0f);
        break;
    }
    storeBatch(r, out, i, n);
  });
}

template <class F>
FOLAR_KERNEL void snoiseKernel(int n, const float* x, const float* y, const float* z, float* out) {
  forEachBatch<F>(n, [&](int i) { storeBatch(snoise(loadBatch3<F>(x, y, z, i, n)), out, i, n); });
}

template <class F>
FOLAR_KERNEL void fbmKernel(int n, const float* x, const float* y, const float* z, float* out) {
  forEachBatch<F>(n, [&](int i) { storeBatch(fbm(loadBatch3<F>(x, y, z, i, n)), out, i, n); });
}

template <class F>
FOLAR_KERNEL void snoiseAsKernel(NoiseForm form, int n, const float* x, const float* y, const float* z,
                                 float* out) {
  forEachBatch<F>(n, [&](int i) {
    const Vec3T<F> v = loadBatch3<F>(x, y, z, i, n);
    const F r = form == NoiseForm::Table        ? snoiseAs<NoiseForm::Table>(v)
                : form == NoiseForm::Arithmetic ? snoiseAs<NoiseForm::Arithmetic>(v)
                : form == NoiseForm::Gradient49 ? snoiseAs<NoiseForm::Gradient49>(v)
                                                : snoiseAs<NoiseForm::TableGradient49>(v);
    storeBatch(r, out, i, n);
  });
}

template <class F>
FOLAR_KERNEL void fbmAsKernel(NoiseForm form, int n, const float* x, const float* y, const float* z,
                              float* out) {
  forEachBatch<F>(n, [&](int i) {
    const Vec3T<F> v = loadBatch3<F>(x, y, z, i, n);
    const F r = form == NoiseForm::Table        ? fbmAs<NoiseForm::Table>(v)
                : form == NoiseForm::Arithmetic ? fbmAs<NoiseForm::Arithmetic>(v)
                : form == NoiseForm::Gradient49 ? fbmAs<NoiseForm::Gradient49>(v)
                                                : fbmAs<NoiseForm::TableGradient49>(v);
    storeBatch(r, out, i, n);
  });
}

template <class F>
FOLAR_KERNEL void densityKernel(const FogParams& fog, int n, const float* x, const float* y, const float* z,
                                float* out) {
  forEachBatch<F>(n, [&](int i) { storeBatch(density(fog, loadBatch3<F>(x, y, z, i, n)), out, i, n); });
}

template <class F>
FOLAR_KERNEL void textureDistribKernel(const FogParams& fog, int n, const float* x, const float* y,
                                       const float* z, float* tex, float* dist) {
  forEachBatch<F>(n, [&](int i) {
    const Vec3T<F> v = loadBatch3<F>(x, y, z, i, n);
    storeBatch(texture(fog, v), tex, i, n);
    storeBatch(distrib(fog, v), dist, i, n);
  });
}

// The ray-march's per-sample sum (baseline/raymarch.cpp): sigma_i = sum_j sigma Density((x - C_j) / R_j).
template <class F>
FOLAR_KERNEL void densitySumKernel(const FogParams& fog, float sigma, const ParticleList& particles, int n,
                                   const float* x, const float* y, const float* z, float* out) {
  forEachBatch<F>(n, [&](int i) {
    const Vec3T<F> p = loadBatch3<F>(x, y, z, i, n);
    F sum(0.0f);
    for (int j = 0; j < particles.count; ++j) {
      const Vec3T<F> c{F(particles.cx[j]), F(particles.cy[j]), F(particles.cz[j])};
      sum = sum + F(sigma) * density(fog, (p - c) / F(particles.radius[j]));
    }
    storeBatch(sum, out, i, n);
  });
}

template <class F>
FOLAR_KERNEL void marchSamplesKernel(const FogParams& fog, float sigma, const ParticleList& particles,
                                     const LaserFrame& laser, const LsmSampler& lsm, int n, const float* x,
                                     const float* y, const float* z, float* sigmaOut, float* laserZ,
                                     float* radiance) {
  forEachBatch<F>(n, [&](int i) {
    const Vec3T<F> p = loadBatch3<F>(x, y, z, i, n);
    F sum(0.0f);
    for (int j = 0; j < particles.count; ++j) {
      const Vec3T<F> c{F(particles.cx[j]), F(particles.cy[j]), F(particles.cz[j])};
      sum = sum + F(sigma) * density(fog, (p - c) / F(particles.radius[j]));
    }
    const Vec3T<F> q = laser.pointToLaser(p);
    storeBatch(sum, sigmaOut, i, n);
    storeBatch(q.z, laserZ, i, n);
    storeBatch(lsm.radiance(sqrtLane(q.x * q.x + q.y * q.y)), radiance, i, n);
  });
}

template <class F>
FOLAR_KERNEL void facetsKernel(int n, const float* dx, const float* dy, const float* dz, int32_t* facet,
                               float* weights) {
  forEachBatch<F>(n, [&](int i) {
    const Vec3T<F> d = loadBatch3<F>(dx, dy, dz, i, n);
    const IntOf<F> f = traceFacet(d);
    const std::array<F, kSlotCount> w = facetWeights(-d, facetSlots<F>(f));
    storeBatchInt<F>(f, facet, i, n);
    constexpr int W = kBatchWidth<F>;
    alignas(64) float t[kSlotCount][W];
    for (int s = 0; s < kSlotCount; ++s) storeBatch(w[s], t[s], 0, W);
    for (int k = 0; k < W && i + k < n; ++k)
      for (int s = 0; s < kSlotCount; ++s) weights[kSlotCount * (i + k) + s] = t[s][k];
  });
}

template <class F>
FOLAR_KERNEL void raymapSampleKernel(const RaymapSampler& sampler, int n, const int32_t* group,
                                     const float* a, const float* b, float* tau, float* r) {
  forEachBatch<F>(n, [&](int i) {
    const RaymapSampler::Sample<F> s =
        sampler.sample<F>(loadBatchInt<F>(group, i, n), loadBatch<F>(a, i, n), loadBatch<F>(b, i, n));
    storeBatch(s.tau, tau, i, n);
    storeBatch(s.r, r, i, n);
  });
}

template <class F>
FOLAR_KERNEL void lsmRadianceKernel(const LsmSampler& sampler, int n, const float* x, float* out) {
  forEachBatch<F>(n, [&](int i) { storeBatch(sampler.radiance(loadBatch<F>(x, i, n)), out, i, n); });
}

template <class F>
FOLAR_KERNEL void ilsmIntegratedKernel(const IlsmSampler& sampler, int n, const float* x, const float* mu,
                                       float* out) {
  forEachBatch<F>(n, [&](int i) {
    storeBatch(sampler.integrated(loadBatch<F>(x, i, n), loadBatch<F>(mu, i, n)), out, i, n);
  });
}

// F: the set's vector; G: the lane type of the noise-bound kernels (two vectors side by side on
// AVX-512, core/simd/pair_lanes.h).
template <class F, class G = F>
constexpr CoreKernels makeCoreKernels(Isa isa) {
  return {isa,
          kBatchWidth<F>,
          &unaryKernel<F>,
          &binaryKernel<F>,
          &snoiseKernel<G>,
          &fbmKernel<G>,
          &snoiseAsKernel<G>,
          &fbmAsKernel<G>,
          &densityKernel<G>,
          &textureDistribKernel<G>,
          &densitySumKernel<G>,
          &marchSamplesKernel<G>,
          &facetsKernel<F>,
          &raymapSampleKernel<F>,
          &lsmRadianceKernel<F>,
          &ilsmIntegratedKernel<F>};
}

}  // namespace
}  // namespace folar
