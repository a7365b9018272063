// A deliberately unsafe per-ISA unit, built with the AVX-512 flags but never linked: the test
// IsaObjects.CheckFailsOnAFloatInstantiationAndAnFma runs tests/check_isa_objects.sh on it and
// expects it to fail, naming the float instantiation of fbm (a weak symbol the linker could pick
// for the scalar path, running AVX-512 code on any CPU) and the fused multiply-add.
#include "density.h"
#include "simd/hwy_lanes.h"

namespace folar::HWY_NAMESPACE {

// Lane-typed: allowed (its symbol names N_AVX3).
SimdFloat demoDensity(const FogParams& fog, const Vec3T<SimdFloat>& v) { return density(fog, v); }

// An FMA: rounds once where the scalar path rounds twice.
SimdFloat demoFused(SimdFloat a, SimdFloat b, SimdFloat c) { return SimdFloat(hn::MulAdd(a.v, b.v, c.v)); }

}  // namespace folar::HWY_NAMESPACE

// The leak: fbm<float> compiled with AVX-512 flags, as a weak definition.
template float folar::fbm<float>(const folar::Vec3f&);
