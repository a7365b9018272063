// The lane types of one instruction set, on Highway (libhwy-dev 1.0.3): SimdFloat, SimdInt and
// SimdMask provide exactly the operations core/lanes.h documents, so that every per-fragment
// template compiles unchanged for them.
//
// Included only by the per-ISA translation units (core/simd/*.cpp, raster/shade_*.cpp), each
// compiled with its own -m flags (core/CMakeLists.txt). Highway picks its static target from
// those flags and puts its ops, and so these types, in a namespace of that target
// (folar::N_SSE4, folar::N_AVX2, folar::N_AVX3): every symbol an ISA unit defines is distinct
// per ISA by its lane type, which tests/check_isa_objects.sh verifies with nm.
//
// Only exactly rounded or exact operations: no FMA (HWY_DISABLE_BMI2_FMA, -ffp-contract=off),
// no approximate reciprocal. Pitfalls of Highway 1.0.3 avoided here (docs/determinism.md):
// float operator!= is an ordered compare on AVX2/AVX-512 (unordered on SSE4), so != is
// Not(Eq); hn::Min/Max are the x86 instructions, whose NaN and signed-zero rules differ from
// minLane/maxLane's, so those are fixed up; hn::ConvertTo saturates, so truncToInt is cvttps.
#pragma once

#ifndef FOLAR_ISA_TU
#error "core/simd/hwy_lanes.h belongs to the per-ISA translation units only (see core/CMakeLists.txt)"
#endif

#include <hwy/highway.h>

#include <cstdint>
#include <type_traits>

#include "lanes.h"
#include "noise.h"

// The target the build asked for (FOLAR_HWY_TARGET, set per unit by CMake) must be the one
// Highway chose from the compiler flags; Highway silently falls back to a narrower one otherwise.
static_assert(HWY_TARGET == FOLAR_HWY_TARGET,
              "Highway's static target is not the one this unit is built for");

namespace folar::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;
using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

struct SimdFloat;
struct SimdInt;

// A lane is true or false; float and integer comparisons give the same type.
struct SimdMask {
  MF m;
};

struct SimdFloat {
  static constexpr int kWidth = HWY_LANES(float);
  VF v;
  SimdFloat() = default;
  explicit SimdFloat(VF x) : v(x) {}
  template <class T>
  requires std::is_arithmetic_v<T>
  explicit SimdFloat(T s) : v(hn::Set(DF(), static_cast<float>(s))) {}
  static SimdFloat load(const float* p) { return SimdFloat(hn::LoadU(DF(), p)); }
  void store(float* p) const { hn::StoreU(v, DF(), p); }
  float operator[](int i) const {
    alignas(64) float t[kWidth];
    hn::Store(v, DF(), t);
    return t[i];
  }
  void set(int i, float x) {
    alignas(64) float t[kWidth];
    hn::Store(v, DF(), t);
    t[i] = x;
    v = hn::Load(DF(), t);
  }
};

struct SimdInt {
  static constexpr int kWidth = HWY_LANES(float);
  VI v;
  SimdInt() = default;
  explicit SimdInt(VI x) : v(x) {}
  explicit SimdInt(int32_t s) : v(hn::Set(DI(), s)) {}
  static SimdInt load(const int32_t* p) { return SimdInt(hn::LoadU(DI(), p)); }
  void store(int32_t* p) const { hn::StoreU(v, DI(), p); }
  int32_t operator[](int i) const {
    alignas(64) int32_t t[kWidth];
    hn::Store(v, DI(), t);
    return t[i];
  }
};

}  // namespace folar::HWY_NAMESPACE

namespace folar {
template <>
struct LaneTraits<HWY_NAMESPACE::SimdFloat> {
  using Int = HWY_NAMESPACE::SimdInt;
  using Mask = HWY_NAMESPACE::SimdMask;
  static constexpr int kWidth = HWY_NAMESPACE::SimdFloat::kWidth;
  static constexpr int kMantissaBits = 23;
  static constexpr int32_t kSignMask = INT32_MIN;
};
}  // namespace folar

namespace folar::HWY_NAMESPACE {

// Arithmetic: one correctly rounded instruction each.
inline SimdFloat operator+(SimdFloat a, SimdFloat b) { return SimdFloat(hn::Add(a.v, b.v)); }
inline SimdFloat operator-(SimdFloat a, SimdFloat b) { return SimdFloat(hn::Sub(a.v, b.v)); }
inline SimdFloat operator*(SimdFloat a, SimdFloat b) { return SimdFloat(hn::Mul(a.v, b.v)); }
inline SimdFloat operator/(SimdFloat a, SimdFloat b) { return SimdFloat(hn::Div(a.v, b.v)); }
inline SimdFloat& operator+=(SimdFloat& a, SimdFloat b) { return a = a + b; }
inline SimdFloat& operator-=(SimdFloat& a, SimdFloat b) { return a = a - b; }
inline SimdFloat& operator*=(SimdFloat& a, SimdFloat b) { return a = a * b; }
inline SimdFloat& operator/=(SimdFloat& a, SimdFloat b) { return a = a / b; }
// Flips the sign bit (hn::Neg is an xor), as scalar negation does: -(+0) = -0, -NaN keeps its payload.
inline SimdFloat operator-(SimdFloat a) { return SimdFloat(hn::Neg(a.v)); }

// Comparisons: ordered (false with a NaN operand) except !=, which is true with a NaN operand.
inline SimdMask operator<(SimdFloat a, SimdFloat b) { return {hn::Lt(a.v, b.v)}; }
inline SimdMask operator<=(SimdFloat a, SimdFloat b) { return {hn::Le(a.v, b.v)}; }
inline SimdMask operator>(SimdFloat a, SimdFloat b) { return {hn::Gt(a.v, b.v)}; }
inline SimdMask operator>=(SimdFloat a, SimdFloat b) { return {hn::Ge(a.v, b.v)}; }
inline SimdMask operator==(SimdFloat a, SimdFloat b) { return {hn::Eq(a.v, b.v)}; }
inline SimdMask operator!=(SimdFloat a, SimdFloat b) { return {hn::Not(hn::Eq(a.v, b.v))}; }

inline SimdMask maskOf(hn::Mask<DI> m) { return {hn::RebindMask(DF(), m)}; }
inline SimdMask operator<(SimdInt a, SimdInt b) { return maskOf(hn::Lt(a.v, b.v)); }
inline SimdMask operator<=(SimdInt a, SimdInt b) { return maskOf(hn::Not(hn::Gt(a.v, b.v))); }
inline SimdMask operator>(SimdInt a, SimdInt b) { return maskOf(hn::Gt(a.v, b.v)); }
inline SimdMask operator>=(SimdInt a, SimdInt b) { return maskOf(hn::Not(hn::Lt(a.v, b.v))); }
inline SimdMask operator==(SimdInt a, SimdInt b) { return maskOf(hn::Eq(a.v, b.v)); }
inline SimdMask operator!=(SimdInt a, SimdInt b) { return maskOf(hn::Not(hn::Eq(a.v, b.v))); }

// Integer arithmetic (wrapping), bitwise ops, shifts (>> arithmetic).
inline SimdInt operator+(SimdInt a, SimdInt b) { return SimdInt(hn::Add(a.v, b.v)); }
inline SimdInt operator-(SimdInt a, SimdInt b) { return SimdInt(hn::Sub(a.v, b.v)); }
inline SimdInt operator*(SimdInt a, SimdInt b) { return SimdInt(hn::Mul(a.v, b.v)); }
inline SimdInt operator&(SimdInt a, SimdInt b) { return SimdInt(hn::And(a.v, b.v)); }
inline SimdInt operator|(SimdInt a, SimdInt b) { return SimdInt(hn::Or(a.v, b.v)); }
inline SimdInt operator<<(SimdInt a, int s) { return SimdInt(hn::ShiftLeftSame(a.v, s)); }
inline SimdInt operator>>(SimdInt a, int s) { return SimdInt(hn::ShiftRightSame(a.v, s)); }

// Masks (no short circuit).
inline SimdMask operator&&(SimdMask a, SimdMask b) { return {hn::And(a.m, b.m)}; }
inline SimdMask operator||(SimdMask a, SimdMask b) { return {hn::Or(a.m, b.m)}; }
inline SimdMask operator!(SimdMask a) { return {hn::Not(a.m)}; }
inline bool anyOf(SimdMask a) { return !hn::AllFalse(DF(), a.m); }

inline SimdFloat select(SimdMask m, SimdFloat a, SimdFloat b) {
  return SimdFloat(hn::IfThenElse(m.m, a.v, b.v));
}
inline SimdInt select(SimdMask m, SimdInt a, SimdInt b) {
  return SimdInt(hn::IfThenElse(hn::RebindMask(DI(), m.m), a.v, b.v));
}

// Bit casts and conversions.
inline SimdInt asInt(SimdFloat x) { return SimdInt(hn::BitCast(DI(), x.v)); }
inline SimdFloat asFloat(SimdInt x) { return SimdFloat(hn::BitCast(DF(), x.v)); }
// cvttps2dq, as the scalar cast compiles to cvttss2si (both give INT32_MIN out of range;
// hn::ConvertTo would saturate instead).
inline SimdInt truncToInt(SimdFloat x) {
#if HWY_TARGET == HWY_AVX3
  return SimdInt(VI{_mm512_cvttps_epi32(x.v.raw)});
#elif HWY_TARGET == HWY_AVX2
  return SimdInt(VI{_mm256_cvttps_epi32(x.v.raw)});
#else
  return SimdInt(VI{_mm_cvttps_epi32(x.v.raw)});
#endif
}
inline SimdFloat toFloat(SimdInt x) { return SimdFloat(hn::ConvertTo(DF(), x.v)); }

inline SimdFloat sqrtLane(SimdFloat x) { return SimdFloat(hn::Sqrt(x.v)); }
// One round instruction (roundps / vroundps / vrndscaleps toward -inf).
inline SimdFloat floorLane(SimdFloat x) { return SimdFloat(hn::Floor(x.v)); }
inline SimdFloat absLane(SimdFloat x) { return SimdFloat(hn::Abs(x.v)); }
inline SimdFloat copySign(SimdFloat a, SimdFloat b) { return SimdFloat(hn::CopySign(a.v, b.v)); }

// minLane(a, b) = select(b < a || a != a, b, a). The x86 min(x, y) is x < y ? x : y, so
// min(b, a) is right except where a is NaN, where b is wanted. maxLane likewise.
inline SimdFloat minLane(SimdFloat a, SimdFloat b) {
  return SimdFloat(hn::IfThenElse(hn::Not(hn::Eq(a.v, a.v)), b.v, hn::Min(b.v, a.v)));
}
inline SimdFloat maxLane(SimdFloat a, SimdFloat b) {
  return SimdFloat(hn::IfThenElse(hn::Not(hn::Eq(a.v, a.v)), b.v, hn::Max(b.v, a.v)));
}
inline SimdInt minInt(SimdInt a, SimdInt b) { return SimdInt(hn::Min(a.v, b.v)); }
inline SimdInt maxInt(SimdInt a, SimdInt b) { return SimdInt(hn::Max(a.v, b.v)); }

// table[index] per lane: the hardware gather on AVX2 and AVX-512 (vpgatherdd / vgatherdps),
// Highway's lane-by-lane loads on SSE4.
#if HWY_TARGET == HWY_AVX2
// On AVX2 the gather is written out so that its index is never ymm4: QEMU 7.2's TCG (Debian 12's
// qemu-user, which tests/qemu_isa_test.sh runs this code under) decodes a VSIB index field of 4
// without REX.X as "no index" and reads table[0] in every lane. The clobber keeps the compiler
// from putting any operand in ymm4; tests/check_isa_objects.sh checks that no AVX2 gather
// indexes with it. Tables are read-only while kernels run, so no memory clobber is needed.
inline __m256i gatherAvx2(const void* t, __m256i i, bool isFloat) {
  __m256i r, mask = _mm256_set1_epi32(-1);
  if (isFloat)
    asm("vgatherdps %[m], (%[t],%[i],4), %[r]"
        : [r] "=&x"(r), [m] "+&x"(mask)
        : [t] "r"(t), [i] "x"(i)
        : "xmm4");
  else
    asm("vpgatherdd %[m], (%[t],%[i],4), %[r]"
        : [r] "=&x"(r), [m] "+&x"(mask)
        : [t] "r"(t), [i] "x"(i)
        : "xmm4");
  return r;
}
inline SimdInt gatherTable(const int32_t* t, SimdInt i) { return SimdInt(VI{gatherAvx2(t, i.v.raw, false)}); }
inline SimdFloat gatherTable(const float* t, SimdInt i) {
  return SimdFloat(VF{_mm256_castsi256_ps(gatherAvx2(t, i.v.raw, true))});
}
#else
inline SimdInt gatherTable(const int32_t* t, SimdInt i) { return SimdInt(hn::GatherIndex(DI(), t, i.v)); }
inline SimdFloat gatherTable(const float* t, SimdInt i) { return SimdFloat(hn::GatherIndex(DF(), t, i.v)); }
#endif

}  // namespace folar::HWY_NAMESPACE

namespace folar::HWY_NAMESPACE {

#if HWY_TARGET == HWY_AVX3
// Tables of at most 32 entries (padded to 32, 64-byte aligned) in two registers: one vpermt2ps /
// vpermt2d per lookup. Exact: a table entry.
inline SimdFloat lookup32(const float* t, SimdInt i) {
  return SimdFloat(VF{_mm512_permutex2var_ps(_mm512_load_ps(t), i.v.raw, _mm512_load_ps(t + 16))});
}
inline SimdInt lookup32(const int32_t* t, SimdInt i) {
  return SimdInt(VI{_mm512_permutex2var_epi32(_mm512_load_si512(t), i.v.raw, _mm512_load_si512(t + 16))});
}

// The noise's 49-entry gradient table (padded to 64) held in four registers: two vpermt2ps pick
// entry j & 31 from entries 0-31 and from 32-63, bit 5 of j chooses. Exact: a table entry.
inline SimdFloat gatherGradient49(const float* t, SimdInt j) {
  const __m512i idx = j.v.raw;
  const __m512 lo = _mm512_permutex2var_ps(_mm512_load_ps(t), idx, _mm512_load_ps(t + 16));
  const __m512 hi = _mm512_permutex2var_ps(_mm512_load_ps(t + 32), idx, _mm512_load_ps(t + 48));
  return SimdFloat(VF{_mm512_mask_blend_ps(_mm512_test_epi32_mask(idx, _mm512_set1_epi32(32)), lo, hi)});
}
#endif

}  // namespace folar::HWY_NAMESPACE

namespace folar {
// The noise form of each set (measured, benchmarks/RESULTS.md).
#if HWY_TARGET == HWY_AVX3
template <>
inline constexpr NoiseForm kNoiseForm<HWY_NAMESPACE::SimdFloat> = NoiseForm::Gradient49;
#elif HWY_TARGET == HWY_AVX2
template <>
inline constexpr NoiseForm kNoiseForm<HWY_NAMESPACE::SimdFloat> = NoiseForm::Table;
#else
template <>
inline constexpr NoiseForm kNoiseForm<HWY_NAMESPACE::SimdFloat> = NoiseForm::Table;
#endif
}  // namespace folar
