// The fragment-stage batch kernels for one vector instruction set. Compiled once per set with its
// -m flags and FOLAR_ISA_ENUM (CMake's folar_isa_objects); its only global symbols are
// folar::<target>::kShadeKernels and lane-typed template instantiations.
#include "simd/hwy_lanes.h"
#include "simd/pair_lanes.h"

#include "shade_impl.h"

namespace folar::HWY_NAMESPACE {

// The lane type of this set's kernels: its vector, or on AVX-512 PairFloat, two vectors side by
// side (core/simd/pair_lanes.h): the dependent chains of two vectors interleave (measured in
// benchmarks/RESULTS.md: fBm 35 -> 25 ns, the FOLAR fragment 55 -> 51 ns).
#if HWY_TARGET == HWY_AVX3
using KernelLanes = PairFloat<SimdFloat>;
#else
using KernelLanes = SimdFloat;
#endif

extern const ShadeKernels kShadeKernels;
constinit const ShadeKernels kShadeKernels = makeShadeKernels<KernelLanes>(Isa::FOLAR_ISA_ENUM);

}  // namespace folar::HWY_NAMESPACE
