#include "shade.h"

#include <string>

#include "shade_impl.h"

namespace folar {

// The vector sets' tables, one per unit of raster/shade_kernels.cpp (Highway's target names).
namespace N_SSE4 {
extern const ShadeKernels kShadeKernels;
}
namespace N_AVX2 {
extern const ShadeKernels kShadeKernels;
}
namespace N_AVX3 {
extern const ShadeKernels kShadeKernels;
}

namespace {
constinit const ShadeKernels kScalarShadeKernels = makeShadeKernels<float>(Isa::Scalar);
}  // namespace

const ShadeKernels& shadeKernels(Isa isa) {
  return kernelTableFor(isa, kScalarShadeKernels, N_SSE4::kShadeKernels, N_AVX2::kShadeKernels,
                        N_AVX3::kShadeKernels);
}

const ShadeKernels& shadeKernels() { return shadeKernels(activeIsa()); }

void shadeFolar(const FolarScene& scene, const Vec3f& eye, const Vec3f& centre, float radius, int count,
                const float* x, const float* y, const float* z, const float* bg, float* tau, float* L) {
  shadeKernels().folar(scene, eye, centre, radius, count, x, y, z, bg, tau, L);
}

void shadeParticle(const ParticleScene& scene, const Vec3f& centre, float radius, const Vec3f& right,
                   const Vec3f& up, int count, const float* x, const float* y, const float* z, float* tau,
                   float* L) {
  shadeKernels().particle(scene, centre, radius, right, up, count, x, y, z, tau, L);
}

void colorRealistic(const RealisticParams& params, int count, const float* tau, const float* L, float* r,
                    float* g, float* b, float* a) {
  shadeKernels().realistic(params, count, tau, L, r, g, b, a);
}

}  // namespace folar
