#include "kernels.h"

#include "simd/core_kernels_impl.h"

namespace folar {

// The vector sets' tables, one per unit of core/simd/core_kernels.cpp (namespaces are
// Highway's target names).
namespace N_SSE4 {
extern const CoreKernels kCoreKernels;
}
namespace N_AVX2 {
extern const CoreKernels kCoreKernels;
}
namespace N_AVX3 {
extern const CoreKernels kCoreKernels;
}

namespace {
constinit const CoreKernels kScalarCoreKernels = makeCoreKernels<float>(Isa::Scalar);
}  // namespace

const CoreKernels& coreKernels(Isa isa) {
  return kernelTableFor(isa, kScalarCoreKernels, N_SSE4::kCoreKernels, N_AVX2::kCoreKernels,
                        N_AVX3::kCoreKernels);
}

const CoreKernels& coreKernels() { return coreKernels(activeIsa()); }

}  // namespace folar
