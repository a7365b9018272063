// The lane type of one instruction set's batch kernels (core/simd/core_kernels.cpp,
// raster/shade_kernels.cpp): its vector, or on AVX-512 PairFloat, two vectors side by side
// (core/simd/pair_lanes.h): the dependent chains of two vectors interleave (measured in
// benchmarks/RESULTS.md: fBm 35 -> 25 ns, the FOLAR fragment 55 -> 51 ns). Included once per set,
// after Highway has chosen HWY_TARGET for the unit.
#pragma once

#include "simd/hwy_lanes.h"
#include "simd/pair_lanes.h"

namespace folar::HWY_NAMESPACE {

#if HWY_TARGET == HWY_AVX3
using KernelLanes = PairFloat<SimdFloat>;
#else
using KernelLanes = SimdFloat;
#endif

}  // namespace folar::HWY_NAMESPACE
