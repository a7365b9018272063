#include "kernels.h"

#include <stdexcept>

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
  if (isa == Isa::Auto) isa = bestIsa();
  if (!isaSupported(isa))
    throw std::runtime_error(std::string("instruction set ") + isaName(isa) + ": this CPU lacks " +
                             isaMissingFeatures(isa));
  switch (isa) {
    case Isa::Sse4:
      return N_SSE4::kCoreKernels;
    case Isa::Avx2:
      return N_AVX2::kCoreKernels;
    case Isa::Avx512:
      return N_AVX3::kCoreKernels;
    default:
      return kScalarCoreKernels;
  }
}

const CoreKernels& coreKernels() { return coreKernels(activeIsa()); }

}  // namespace folar
