// PairFloat<F>: two vectors of a lane type F evaluated side by side, every operation applied to
// both. The operations are F's, lane by lane, so the bits are F's (and so the scalar ones); the
// point is instruction-level parallelism: the noise's dependent chains (permutation, then
// gradient, then kernel) of two independent vectors interleave, hiding latencies that one
// vector leaves exposed (docs/determinism.md, benchmarks/RESULTS.md).
//
// For the per-ISA units only: its symbols carry F, and so the ISA's namespace.
#pragma once

#include <type_traits>

#include "lanes.h"
#include "noise.h"

namespace folar {

template <class F>
struct PairMask {
  MaskOf<F> a, b;
};

template <class F>
struct PairInt {
  using I = IntOf<F>;
  static constexpr int kWidth = 2 * F::kWidth;
  I a, b;
  PairInt() = default;
  PairInt(I x, I y) : a(x), b(y) {}
  explicit PairInt(int32_t s) : a(s), b(s) {}
  static PairInt load(const int32_t* p) { return {I::load(p), I::load(p + F::kWidth)}; }
  void store(int32_t* p) const { a.store(p), b.store(p + F::kWidth); }
  int32_t operator[](int i) const { return i < F::kWidth ? a[i] : b[i - F::kWidth]; }
};

template <class F>
struct PairFloat {
  static constexpr int kWidth = 2 * F::kWidth;
  F a, b;
  PairFloat() = default;
  PairFloat(F x, F y) : a(x), b(y) {}
  template <class T>
  requires std::is_arithmetic_v<T>
  explicit PairFloat(T s) : a(s), b(s) {}
  static PairFloat load(const float* p) { return {F::load(p), F::load(p + F::kWidth)}; }
  void store(float* p) const { a.store(p), b.store(p + F::kWidth); }
  float operator[](int i) const { return i < F::kWidth ? a[i] : b[i - F::kWidth]; }
};

template <class F>
struct LaneTraits<PairFloat<F>> {
  using Int = PairInt<F>;
  using Mask = PairMask<F>;
  static constexpr int kWidth = 2 * F::kWidth;
  static constexpr int kMantissaBits = 23;
  static constexpr int32_t kSignMask = INT32_MIN;
};
template <class F>
inline constexpr NoiseForm kNoiseForm<PairFloat<F>> = kNoiseForm<F>;

#define FOLAR_PAIR_BINARY(T, R, OP)         \
  template <class F>                        \
  inline R<F> operator OP(T<F> x, T<F> y) { \
    return {x.a OP y.a, x.b OP y.b};        \
  }
FOLAR_PAIR_BINARY(PairFloat, PairFloat, +)
FOLAR_PAIR_BINARY(PairFloat, PairFloat, -)
FOLAR_PAIR_BINARY(PairFloat, PairFloat, *)
FOLAR_PAIR_BINARY(PairFloat, PairFloat, /)
FOLAR_PAIR_BINARY(PairFloat, PairMask, <)
FOLAR_PAIR_BINARY(PairFloat, PairMask, <=)
FOLAR_PAIR_BINARY(PairFloat, PairMask, >)
FOLAR_PAIR_BINARY(PairFloat, PairMask, >=)
FOLAR_PAIR_BINARY(PairFloat, PairMask, ==)
FOLAR_PAIR_BINARY(PairFloat, PairMask, !=)
FOLAR_PAIR_BINARY(PairInt, PairInt, +)
FOLAR_PAIR_BINARY(PairInt, PairInt, -)
FOLAR_PAIR_BINARY(PairInt, PairInt, *)
FOLAR_PAIR_BINARY(PairInt, PairInt, &)
FOLAR_PAIR_BINARY(PairInt, PairInt, |)
FOLAR_PAIR_BINARY(PairInt, PairMask, <)
FOLAR_PAIR_BINARY(PairInt, PairMask, <=)
FOLAR_PAIR_BINARY(PairInt, PairMask, >)
FOLAR_PAIR_BINARY(PairInt, PairMask, >=)
FOLAR_PAIR_BINARY(PairInt, PairMask, ==)
FOLAR_PAIR_BINARY(PairInt, PairMask, !=)
FOLAR_PAIR_BINARY(PairMask, PairMask, &&)
FOLAR_PAIR_BINARY(PairMask, PairMask, ||)
#undef FOLAR_PAIR_BINARY

template <class F>
inline PairFloat<F>& operator+=(PairFloat<F>& x, PairFloat<F> y) {
  return x = x + y;
}
template <class F>
inline PairFloat<F>& operator-=(PairFloat<F>& x, PairFloat<F> y) {
  return x = x - y;
}
template <class F>
inline PairFloat<F>& operator*=(PairFloat<F>& x, PairFloat<F> y) {
  return x = x * y;
}
template <class F>
inline PairFloat<F>& operator/=(PairFloat<F>& x, PairFloat<F> y) {
  return x = x / y;
}
template <class F>
inline PairFloat<F> operator-(PairFloat<F> x) {
  return {-x.a, -x.b};
}
template <class F>
inline PairInt<F> operator<<(PairInt<F> x, int s) {
  return {x.a << s, x.b << s};
}
template <class F>
inline PairInt<F> operator>>(PairInt<F> x, int s) {
  return {x.a >> s, x.b >> s};
}
template <class F>
inline PairMask<F> operator!(PairMask<F> m) {
  return {!m.a, !m.b};
}
template <class F>
inline bool anyOf(PairMask<F> m) {
  return anyOf(m.a || m.b);
}

template <class F>
inline PairFloat<F> select(PairMask<F> m, PairFloat<F> x, PairFloat<F> y) {
  return {select(m.a, x.a, y.a), select(m.b, x.b, y.b)};
}
template <class F>
inline PairInt<F> select(PairMask<F> m, PairInt<F> x, PairInt<F> y) {
  return {select(m.a, x.a, y.a), select(m.b, x.b, y.b)};
}

#define FOLAR_PAIR_UNARY(R, NAME, T) \
  template <class F>                 \
  inline R<F> NAME(T<F> x) {         \
    return {NAME(x.a), NAME(x.b)};   \
  }
FOLAR_PAIR_UNARY(PairInt, asInt, PairFloat)
FOLAR_PAIR_UNARY(PairFloat, asFloat, PairInt)
FOLAR_PAIR_UNARY(PairInt, truncToInt, PairFloat)
FOLAR_PAIR_UNARY(PairFloat, toFloat, PairInt)
FOLAR_PAIR_UNARY(PairFloat, sqrtLane, PairFloat)
FOLAR_PAIR_UNARY(PairFloat, floorLane, PairFloat)
FOLAR_PAIR_UNARY(PairFloat, absLane, PairFloat)
#undef FOLAR_PAIR_UNARY

template <class F>
inline PairFloat<F> copySign(PairFloat<F> x, PairFloat<F> y) {
  return {copySign(x.a, y.a), copySign(x.b, y.b)};
}
template <class F>
inline PairFloat<F> minLane(PairFloat<F> x, PairFloat<F> y) {
  return {minLane(x.a, y.a), minLane(x.b, y.b)};
}
template <class F>
inline PairFloat<F> maxLane(PairFloat<F> x, PairFloat<F> y) {
  return {maxLane(x.a, y.a), maxLane(x.b, y.b)};
}
template <class F>
inline PairInt<F> minInt(PairInt<F> x, PairInt<F> y) {
  return {minInt(x.a, y.a), minInt(x.b, y.b)};
}
template <class F>
inline PairInt<F> maxInt(PairInt<F> x, PairInt<F> y) {
  return {maxInt(x.a, y.a), maxInt(x.b, y.b)};
}

template <class F>
inline PairInt<F> gatherTable(const int32_t* t, PairInt<F> i) {
  return {gatherTable(t, i.a), gatherTable(t, i.b)};
}
template <class F>
inline PairFloat<F> gatherTable(const float* t, PairInt<F> i) {
  return {gatherTable(t, i.a), gatherTable(t, i.b)};
}
template <class F>
inline PairFloat<F> lookup32(const float* t, PairInt<F> i) {
  return {lookup32(t, i.a), lookup32(t, i.b)};
}
template <class F>
inline PairInt<F> lookup32(const int32_t* t, PairInt<F> i) {
  return {lookup32(t, i.a), lookup32(t, i.b)};
}
template <class F>
inline PairFloat<F> gatherGradient49(const float* t, PairInt<F> j) {
  return {gatherGradient49(t, j.a), gatherGradient49(t, j.b)};
}

}  // namespace folar
