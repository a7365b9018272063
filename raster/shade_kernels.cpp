// The fragment-stage batch kernels for one vector instruction set. Compiled once per set with its
// -m flags and FOLAR_ISA_ENUM (CMake's folar_isa_objects); its only global symbols are
// folar::<target>::kShadeKernels and lane-typed template instantiations.
#include "shade_impl.h"
#include "simd/kernel_lanes.h"

namespace folar::HWY_NAMESPACE {

extern const ShadeKernels kShadeKernels;
constinit const ShadeKernels kShadeKernels = makeShadeKernels<KernelLanes>(Isa::FOLAR_ISA_ENUM);

}  // namespace folar::HWY_NAMESPACE
