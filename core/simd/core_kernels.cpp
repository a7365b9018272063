// core's batch kernels for one vector instruction set. This file is compiled once per set, each
// time with that set's -m flags and FOLAR_ISA_ENUM (core/CMakeLists.txt); its only global
// symbols are folar::<target>::kCoreKernels and the lane-typed template instantiations.
#include "simd/hwy_lanes.h"
#include "simd/pair_lanes.h"

#include "simd/core_kernels_impl.h"

namespace folar::HWY_NAMESPACE {

// The lane types of this set's kernels: vectors of the set, and for the noise-bound kernels
// (noise, fBm, density) PairFloat on AVX-512, two vectors side by side (core/simd/pair_lanes.h;
// measured in benchmarks/RESULTS.md).
using KernelLanes = SimdFloat;
#if HWY_TARGET == HWY_AVX3
using NoiseLanes = PairFloat<SimdFloat>;
#else
using NoiseLanes = SimdFloat;
#endif

extern const CoreKernels kCoreKernels;
constinit const CoreKernels kCoreKernels = makeCoreKernels<KernelLanes, NoiseLanes>(Isa::FOLAR_ISA_ENUM);

}  // namespace folar::HWY_NAMESPACE
