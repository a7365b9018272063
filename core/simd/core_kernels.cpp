// core's batch kernels for one vector instruction set. This file is compiled once per set, each
// time with that set's -m flags and FOLAR_ISA_ENUM (core/CMakeLists.txt); its only global
// symbols are folar::<target>::kCoreKernels and the lane-typed template instantiations.
#include "simd/hwy_lanes.h"
#include "simd/pair_lanes.h"

#include "simd/core_kernels_impl.h"

namespace folar::HWY_NAMESPACE {

// The lane type of this set's kernels: its vector, or on AVX-512 PairFloat, two vectors side by
// side (core/simd/pair_lanes.h): the dependent chains of two vectors interleave (measured in
// benchmarks/RESULTS.md: fBm 35 -> 25 ns, the FOLAR fragment 55 -> 51 ns).
#if HWY_TARGET == HWY_AVX3
using KernelLanes = PairFloat<SimdFloat>;
#else
using KernelLanes = SimdFloat;
#endif

extern const CoreKernels kCoreKernels;
constinit const CoreKernels kCoreKernels = makeCoreKernels<KernelLanes>(Isa::FOLAR_ISA_ENUM);

}  // namespace folar::HWY_NAMESPACE
