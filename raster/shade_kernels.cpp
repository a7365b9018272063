// The fragment-stage batch kernels for one vector instruction set. Compiled once per set with its
// -m flags and FOLAR_ISA_ENUM (CMake's folar_isa_objects); its only global symbols are
// folar::<target>::kShadeKernels and lane-typed template instantiations.
#include "simd/hwy_lanes.h"
#include "simd/pair_lanes.h"

#include "shade_impl.h"

namespace folar::HWY_NAMESPACE {

// The lane types of this set's kernels: the FOLAR stages in vectors of the set, the density (the
// noise) and the density-bound particle fragment in PairFloat on AVX-512, two vectors side by
// side (core/simd/pair_lanes.h; measured in benchmarks/RESULTS.md).
using KernelLanes = SimdFloat;
#if HWY_TARGET == HWY_AVX3
using NoiseLanes = PairFloat<SimdFloat>;
#else
using NoiseLanes = SimdFloat;
#endif

extern const ShadeKernels kShadeKernels;
constinit const ShadeKernels kShadeKernels = makeShadeKernels<KernelLanes, NoiseLanes>(Isa::FOLAR_ISA_ENUM);

}  // namespace folar::HWY_NAMESPACE
