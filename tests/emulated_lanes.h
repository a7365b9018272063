// A scalar lane type for emulating how a correct GPU port's fragment stage may differ from the
// reference (tests of the port tier, tests/port_tier_test.cpp): EmuFloat<Tag> is a float whose
// every operation is float's, so the fragment stage instantiated on it gives the reference's bits
// (EmuFloat<ReferenceMath> is checked to), except where its Tag says otherwise:
//
//   Tag::kMath    Project: the project's own exp and log (core/elementary.h);
//                 Glibc: the C library's expf and logf, as a platform builtin close to correctly
//                 rounded; SpecBound: the project's results moved by a deterministic pseudo-random
//                 number of ulps up to what GLSL and Vulkan allow a builtin (exp and exp2:
//                 3 + 2|x| ulp, log: 3 ulp); SpecBoundAbsoluteLog: the same, but log inside
//                 [0.5, 2] off by up to 2^-21 absolutely, as those specifications also allow.
//   Tag::kNaiveExpm1  (a porting bug) expm1 as exp(x) - 1.
//   Tag::kFilterBits  0: the exact texel weights; b > 0: every table coordinate snapped to 1/2^b of
//                 a texel before its floor and weight are taken, as a texture unit with b bits of
//                 sub-texel precision does (8 on many GPUs).
//
// A distinct Tag gives distinct template instantiations, so a unit compiled with other flags
// (tests/port_contracted.cpp: contraction into fused multiply-adds) cannot lend its code to the
// reference's float instantiations.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "elementary.h"
#include "lanes.h"
#include "lut_sampling.h"

namespace folar::test {

enum class Math { Project, Glibc, SpecBound, SpecBoundAbsoluteLog };

template <class Tag>
struct EmuInt {
  int32_t v;
  EmuInt() = default;
  constexpr explicit EmuInt(int32_t s) : v(s) {}
};
template <class Tag>
struct EmuFloat {
  float v;
  EmuFloat() = default;
  template <class T>
  requires std::is_arithmetic_v<T>
  constexpr explicit EmuFloat(T s) : v(static_cast<float>(s)) {}
};

#define FOLAR_EMU_BINARY(T, OP)                        \
  template <class Tag>                                 \
  inline T<Tag> operator OP(T<Tag> a, T<Tag> b) {      \
    return T<Tag>(a.v OP b.v);                         \
  }                                                    \
  template <class Tag>                                 \
  inline T<Tag>& operator OP##=(T<Tag>& a, T<Tag> b) { \
    return a = a OP b;                                 \
  }
#define FOLAR_EMU_COMPARE(T, OP)                \
  template <class Tag>                          \
  inline bool operator OP(T<Tag> a, T<Tag> b) { \
    return a.v OP b.v;                          \
  }
FOLAR_EMU_BINARY(EmuFloat, +)
FOLAR_EMU_BINARY(EmuFloat, -)
FOLAR_EMU_BINARY(EmuFloat, *)
FOLAR_EMU_BINARY(EmuFloat, /)
FOLAR_EMU_BINARY(EmuInt, +)
FOLAR_EMU_BINARY(EmuInt, -)
FOLAR_EMU_BINARY(EmuInt, *)
FOLAR_EMU_BINARY(EmuInt, &)
FOLAR_EMU_BINARY(EmuInt, |)
FOLAR_EMU_COMPARE(EmuFloat, <)
FOLAR_EMU_COMPARE(EmuFloat, <=)
FOLAR_EMU_COMPARE(EmuFloat, >)
FOLAR_EMU_COMPARE(EmuFloat, >=)
FOLAR_EMU_COMPARE(EmuFloat, ==)
FOLAR_EMU_COMPARE(EmuFloat, !=)
FOLAR_EMU_COMPARE(EmuInt, <)
FOLAR_EMU_COMPARE(EmuInt, <=)
FOLAR_EMU_COMPARE(EmuInt, >)
FOLAR_EMU_COMPARE(EmuInt, >=)
FOLAR_EMU_COMPARE(EmuInt, ==)
FOLAR_EMU_COMPARE(EmuInt, !=)
#undef FOLAR_EMU_BINARY
#undef FOLAR_EMU_COMPARE

template <class Tag>
inline EmuFloat<Tag> operator-(EmuFloat<Tag> a) {
  return EmuFloat<Tag>(-a.v);
}
template <class Tag>
inline EmuInt<Tag> operator<<(EmuInt<Tag> a, int s) {
  return EmuInt<Tag>(static_cast<int32_t>(static_cast<uint32_t>(a.v) << s));
}
template <class Tag>
inline EmuInt<Tag> operator>>(EmuInt<Tag> a, int s) {
  return EmuInt<Tag>(a.v >> s);
}

template <class Tag>
inline EmuFloat<Tag> select(bool m, EmuFloat<Tag> a, EmuFloat<Tag> b) {
  return m ? a : b;
}
template <class Tag>
inline EmuInt<Tag> select(bool m, EmuInt<Tag> a, EmuInt<Tag> b) {
  return m ? a : b;
}
template <class Tag>
inline EmuInt<Tag> asInt(EmuFloat<Tag> x) {
  return EmuInt<Tag>(std::bit_cast<int32_t>(x.v));
}
template <class Tag>
inline EmuFloat<Tag> asFloat(EmuInt<Tag> x) {
  return EmuFloat<Tag>(std::bit_cast<float>(x.v));
}
template <class Tag>
inline EmuInt<Tag> truncToInt(EmuFloat<Tag> x) {
  return EmuInt<Tag>(static_cast<int32_t>(x.v));
}
template <class Tag>
inline EmuFloat<Tag> toFloat(EmuInt<Tag> x) {
  return EmuFloat<Tag>(static_cast<float>(x.v));
}
template <class Tag>
inline EmuFloat<Tag> sqrtLane(EmuFloat<Tag> x) {
  return EmuFloat<Tag>(std::sqrt(x.v));
}
template <class Tag>
inline EmuFloat<Tag> floorLane(EmuFloat<Tag> x) {
  return EmuFloat<Tag>(std::floor(x.v));
}
template <class Tag>
inline EmuInt<Tag> minInt(EmuInt<Tag> a, EmuInt<Tag> b) {
  return b < a ? b : a;
}
template <class Tag>
inline EmuInt<Tag> maxInt(EmuInt<Tag> a, EmuInt<Tag> b) {
  return a < b ? b : a;
}
template <class Tag>
inline EmuFloat<Tag> gatherTable(const float* t, EmuInt<Tag> i) {
  return EmuFloat<Tag>(t[i.v]);
}
template <class Tag>
inline EmuInt<Tag> gatherTable(const int32_t* t, EmuInt<Tag> i) {
  return EmuInt<Tag>(t[i.v]);
}

namespace detail {
// A float moved by k ulps (toward +inf for k > 0), staying finite and keeping its sign.
inline float moveUlps(float y, int k) {
  if (!std::isfinite(y) || y == 0) return y;
  for (; k > 0; --k) y = std::nextafter(y, INFINITY);
  for (; k < 0; ++k) y = std::nextafter(y, -INFINITY);
  return y;
}
// A deterministic pseudo-random integer in [-bound, bound] from the argument's bits.
inline int ulpOffset(float x, int bound, uint32_t salt) {
  uint32_t h = std::bit_cast<uint32_t>(x) ^ salt;
  h ^= h >> 16, h *= 0x7feb352du, h ^= h >> 15, h *= 0x846ca68bu, h ^= h >> 16;
  return static_cast<int>(h % uint32_t(2 * bound + 1)) - bound;
}
}  // namespace detail

// exp and log as the Tag's platform has them (the project's own for Math::Project).
template <class Tag>
requires(Tag::kMath != Math::Project) inline EmuFloat<Tag> expLane(EmuFloat<Tag> x) {
  if constexpr (Tag::kMath == Math::Glibc) return EmuFloat<Tag>(std::exp(x.v));
  const float y = folar::expLane(x.v);
  const int bound = 3 + static_cast<int>(std::min(2.0f * std::fabs(x.v), 1000.0f));
  return EmuFloat<Tag>(detail::moveUlps(y, detail::ulpOffset(x.v, bound, 0x9e3779b9u)));
}
template <class Tag>
requires(Tag::kMath != Math::Project) inline EmuFloat<Tag> logLane(EmuFloat<Tag> x) {
  if constexpr (Tag::kMath == Math::Glibc) return EmuFloat<Tag>(std::log(x.v));
  const float y = folar::logLane(x.v);
  // Inside [0.5, 2] GLSL and Vulkan bound log's error absolutely, by 2^-21, not by ulps.
  if (Tag::kMath == Math::SpecBoundAbsoluteLog && x.v >= 0.5f && x.v <= 2.0f)
    return EmuFloat<Tag>(y + float(detail::ulpOffset(x.v, 1000, 0x85ebca6bu)) * (1.0f / 1000) * 0x1p-21f);
  return EmuFloat<Tag>(detail::moveUlps(y, detail::ulpOffset(x.v, 3, 0x85ebca6bu)));
}

// A porting bug, not a variation: e^x - 1 formed as exp(x) - 1 (GLSL has no expm1), which loses the
// increase of ln L where it is small (docs/method.md section 4 step 10).
template <class Tag>
requires(Tag::kNaiveExpm1) inline EmuFloat<Tag> expm1Lane(EmuFloat<Tag> x) {
  return folar::expLane(x) - EmuFloat<Tag>(1);
}

// Tags: the reference itself, each variation alone. A unit that needs a lane type of its own (other
// flags) derives a tag of internal linkage from one of these.
template <Math M, int FilterBits = 0, bool Naive = false>
struct Lanes {
  static constexpr Math kMath = M;
  static constexpr int kFilterBits = FilterBits;
  static constexpr bool kNaiveExpm1 = Naive;
};
struct ReferenceMath : Lanes<Math::Project> {};
struct NaiveExpm1 : Lanes<Math::Project, 0, true> {};
struct GlibcMath : Lanes<Math::Glibc> {};
struct SpecBoundMath : Lanes<Math::SpecBound> {};
struct SpecBoundAbsoluteLog : Lanes<Math::SpecBoundAbsoluteLog> {};
struct EightBitFilter : Lanes<Math::Project, 8> {};
struct FourBitFilter : Lanes<Math::Project, 4> {};

}  // namespace folar::test

namespace folar {
template <class Tag>
struct LaneTraits<test::EmuFloat<Tag>> {
  using Int = test::EmuInt<Tag>;
  using Mask = bool;
  static constexpr int kWidth = 1;
  static constexpr int kMantissaBits = 23;
  static constexpr int32_t kSignMask = INT32_MIN;
};

// b bits of sub-texel precision: the continuous index snapped to 1/2^b before the floor (a tag
// whose kFilterBits is not 0 specialises detail::texelIndex with this).
template <class F>
detail::TexelIndex<F> snappedTexelIndex(F c, int n, int bits) {
  using I = IntOf<F>;
  const float scale = float(1 << bits);
  const F snapped(std::fmin(std::nearbyint(c.v * scale) / scale, float(n - 1)));
  const F i0f = floorLane(snapped);
  const I i0 = truncToInt(i0f);
  return {i0, minInt(i0 + I(1), I(n - 1)), snapped - i0f};
}
template <>
inline detail::TexelIndex<test::EmuFloat<test::EightBitFilter>> detail::texelIndex(
    test::EmuFloat<test::EightBitFilter> c, int n) {
  return snappedTexelIndex(c, n, test::EightBitFilter::kFilterBits);
}
template <>
inline detail::TexelIndex<test::EmuFloat<test::FourBitFilter>> detail::texelIndex(
    test::EmuFloat<test::FourBitFilter> c, int n) {
  return snappedTexelIndex(c, n, test::FourBitFilter::kFilterBits);
}
}  // namespace folar
