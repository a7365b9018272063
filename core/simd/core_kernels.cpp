// core's batch kernels for one vector instruction set. This file is compiled once per set, each
// time with that set's -m flags and FOLAR_ISA_ENUM (core/CMakeLists.txt); its only global
// symbols are folar::<target>::kCoreKernels and the lane-typed template instantiations.
#include "simd/core_kernels_impl.h"
#include "simd/kernel_lanes.h"

namespace folar::HWY_NAMESPACE {

extern const CoreKernels kCoreKernels;
constinit const CoreKernels kCoreKernels = makeCoreKernels<KernelLanes>(Isa::FOLAR_ISA_ENUM);

}  // namespace folar::HWY_NAMESPACE
