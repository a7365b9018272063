// Lane types: one per-fragment source, scalar and vector, identical bits.
//
// Every per-fragment function in folar is a template over a float type F. F = float is the
// scalar reference; F = FloatLanes<W> evaluates W independent fragments at once; F = double is
// used by tests to evaluate the same algorithm in higher precision. Templated code may only use
// the operations declared here (+ - * /, comparisons, select, floor, abs, sqrt, min, max,
// copySign, bit casts, integer + - & | << >>, table lookups): each is exactly rounded or exact,
// applied lane by lane with no reassociation, so a FloatLanes<W> result (or an instruction set's,
// core/simd/) is, lane for lane, the bits of the float result. docs/determinism.md explains the
// choice; tests/lanes_test.cpp and tests/isa_test.cpp check it.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

// For code that divides by zero on purpose (tests of IEEE semantics): UndefinedBehaviorSanitizer's
// float-divide-by-zero check (CI's sanitizer build) is off there, and only there.
#if defined(__clang__)
#define FOLAR_NO_SANITIZE_FLOAT_DIVIDE __attribute__((no_sanitize("float-divide-by-zero")))
#else
#define FOLAR_NO_SANITIZE_FLOAT_DIVIDE
#endif

namespace folar {

// Lane types Definition
template <int W>
struct MaskLanes;
template <int W>
struct IntLanes;

template <int W>
struct FloatLanes {
  static_assert(W >= 1 && W <= 64, "lane width out of range");
  float v[W];

  FloatLanes() = default;
  template <class T>
  requires std::is_arithmetic_v<T>
  constexpr explicit FloatLanes(T s) {
    for (int i = 0; i < W; ++i) v[i] = static_cast<float>(s);
  }
  static FloatLanes load(const float* p) {
    FloatLanes r;
    for (int i = 0; i < W; ++i) r.v[i] = p[i];
    return r;
  }
  void store(float* p) const {
    for (int i = 0; i < W; ++i) p[i] = v[i];
  }
  float operator[](int i) const { return v[i]; }
  void set(int i, float x) { v[i] = x; }
};

template <int W>
struct IntLanes {
  int32_t v[W];
  IntLanes() = default;
  constexpr explicit IntLanes(int32_t s) {
    for (int i = 0; i < W; ++i) v[i] = s;
  }
  int32_t operator[](int i) const { return v[i]; }
  void set(int i, int32_t x) { v[i] = x; }
};

// A mask lane is all ones (true) or all zeros (false), as SIMD compares produce.
template <int W>
struct MaskLanes {
  int32_t v[W];
  bool operator[](int i) const { return v[i] != 0; }
};

// LaneTraits: the integer and mask companions of a float type.
template <class F>
struct LaneTraits;
template <>
struct LaneTraits<float> {
  using Int = int32_t;
  using Mask = bool;
  static constexpr int kWidth = 1;
  static constexpr int kMantissaBits = 23;
  static constexpr int32_t kSignMask = INT32_MIN;
};
template <>
struct LaneTraits<double> {
  using Int = int64_t;
  using Mask = bool;
  static constexpr int kWidth = 1;
  static constexpr int kMantissaBits = 52;
  static constexpr int64_t kSignMask = INT64_MIN;
};
template <int W>
struct LaneTraits<FloatLanes<W>> {
  using Int = IntLanes<W>;
  using Mask = MaskLanes<W>;
  static constexpr int kWidth = W;
  static constexpr int kMantissaBits = 23;
  static constexpr int32_t kSignMask = INT32_MIN;
};

template <class F>
using IntOf = typename LaneTraits<F>::Int;
template <class F>
using MaskOf = typename LaneTraits<F>::Mask;

// FloatLanes Operators
#define FOLAR_LANES_BINARY(OP)                                              \
  template <int W>                                                          \
  inline FloatLanes<W> operator OP(FloatLanes<W> a, FloatLanes<W> b) {      \
    FloatLanes<W> r;                                                        \
    for (int i = 0; i < W; ++i) r.v[i] = a.v[i] OP b.v[i];                  \
    return r;                                                               \
  }                                                                         \
  template <int W>                                                          \
  inline FloatLanes<W>& operator OP##=(FloatLanes<W>& a, FloatLanes<W> b) { \
    return a = a OP b;                                                      \
  }
FOLAR_LANES_BINARY(+)
FOLAR_LANES_BINARY(-)
FOLAR_LANES_BINARY(*)
FOLAR_LANES_BINARY(/)
#undef FOLAR_LANES_BINARY

template <int W>
inline FloatLanes<W> operator-(FloatLanes<W> a) {
  FloatLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = -a.v[i];
  return r;
}

#define FOLAR_LANES_COMPARE(OP)                                       \
  template <int W>                                                    \
  inline MaskLanes<W> operator OP(FloatLanes<W> a, FloatLanes<W> b) { \
    MaskLanes<W> r;                                                   \
    for (int i = 0; i < W; ++i) r.v[i] = a.v[i] OP b.v[i] ? -1 : 0;   \
    return r;                                                         \
  }                                                                   \
  template <int W>                                                    \
  inline MaskLanes<W> operator OP(IntLanes<W> a, IntLanes<W> b) {     \
    MaskLanes<W> r;                                                   \
    for (int i = 0; i < W; ++i) r.v[i] = a.v[i] OP b.v[i] ? -1 : 0;   \
    return r;                                                         \
  }
FOLAR_LANES_COMPARE(<)
FOLAR_LANES_COMPARE(<=)
FOLAR_LANES_COMPARE(>)
FOLAR_LANES_COMPARE(>=)
FOLAR_LANES_COMPARE(==)
FOLAR_LANES_COMPARE(!=)
#undef FOLAR_LANES_COMPARE

// IntLanes Operators (shifts are arithmetic for negative values, as C++20 defines them)
#define FOLAR_INT_BINARY(OP)                                     \
  template <int W>                                               \
  inline IntLanes<W> operator OP(IntLanes<W> a, IntLanes<W> b) { \
    IntLanes<W> r;                                               \
    for (int i = 0; i < W; ++i) r.v[i] = a.v[i] OP b.v[i];       \
    return r;                                                    \
  }
FOLAR_INT_BINARY(+)
FOLAR_INT_BINARY(-)
FOLAR_INT_BINARY(*)
FOLAR_INT_BINARY(&)
FOLAR_INT_BINARY(|)
#undef FOLAR_INT_BINARY
template <int W>
inline IntLanes<W> operator<<(IntLanes<W> a, int s) {
  IntLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = static_cast<int32_t>(static_cast<uint32_t>(a.v[i]) << s);
  return r;
}
template <int W>
inline IntLanes<W> operator>>(IntLanes<W> a, int s) {
  IntLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = a.v[i] >> s;
  return r;
}

// MaskLanes Operators (no short circuit: every lane is evaluated anyway)
template <int W>
inline MaskLanes<W> operator&&(MaskLanes<W> a, MaskLanes<W> b) {
  MaskLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = a.v[i] & b.v[i];
  return r;
}
template <int W>
inline MaskLanes<W> operator||(MaskLanes<W> a, MaskLanes<W> b) {
  MaskLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = a.v[i] | b.v[i];
  return r;
}
template <int W>
inline MaskLanes<W> operator!(MaskLanes<W> a) {
  MaskLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = ~a.v[i];
  return r;
}

// select(mask, a, b): a where mask is true, else b
inline float select(bool m, float a, float b) { return m ? a : b; }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline int32_t select(bool m, int32_t a, int32_t b) { return m ? a : b; }
inline int64_t select(bool m, int64_t a, int64_t b) { return m ? a : b; }
template <int W>
inline FloatLanes<W> select(MaskLanes<W> m, FloatLanes<W> a, FloatLanes<W> b) {
  FloatLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = m.v[i] ? a.v[i] : b.v[i];
  return r;
}
template <int W>
inline IntLanes<W> select(MaskLanes<W> m, IntLanes<W> a, IntLanes<W> b) {
  IntLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = m.v[i] ? a.v[i] : b.v[i];
  return r;
}

inline bool anyOf(bool m) { return m; }
template <int W>
inline bool anyOf(MaskLanes<W> m) {
  int32_t acc = 0;
  for (int i = 0; i < W; ++i) acc |= m.v[i];
  return acc != 0;
}

// Bit casts and conversions
inline int32_t asInt(float x) { return std::bit_cast<int32_t>(x); }
inline int64_t asInt(double x) { return std::bit_cast<int64_t>(x); }
inline float asFloat(int32_t i) { return std::bit_cast<float>(i); }
inline double asFloat(int64_t i) { return std::bit_cast<double>(i); }
template <int W>
inline IntLanes<W> asInt(FloatLanes<W> x) {
  IntLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = std::bit_cast<int32_t>(x.v[i]);
  return r;
}
template <int W>
inline FloatLanes<W> asFloat(IntLanes<W> x) {
  FloatLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = std::bit_cast<float>(x.v[i]);
  return r;
}

// Integer value of x, truncated toward zero. Only defined for |x| < 2^31 (2^63 for double);
// callers guarantee it (expLane clamps first).
inline int32_t truncToInt(float x) { return static_cast<int32_t>(x); }
inline int64_t truncToInt(double x) { return static_cast<int64_t>(x); }
template <int W>
inline IntLanes<W> truncToInt(FloatLanes<W> x) {
  IntLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = static_cast<int32_t>(x.v[i]);
  return r;
}
inline float toFloat(int32_t i) { return static_cast<float>(i); }
inline double toFloat(int64_t i) { return static_cast<double>(i); }
template <int W>
inline FloatLanes<W> toFloat(IntLanes<W> x) {
  FloatLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = static_cast<float>(x.v[i]);
  return r;
}

// sqrt is correctly rounded by IEEE 754 (and -fno-math-errno keeps it inline).
inline float sqrtLane(float x) { return std::sqrt(x); }
inline double sqrtLane(double x) { return std::sqrt(x); }
// An exactly specified library function applied lane by lane.
template <int W, class Fn>
inline FloatLanes<W> perLane(FloatLanes<W> x, Fn fn) {
  FloatLanes<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = fn(x.v[i]);
  return r;
}
template <int W>
inline FloatLanes<W> sqrtLane(FloatLanes<W> x) {
  return perLane(x, [](float f) { return std::sqrt(f); });
}

// Integer min and max (indices)
inline int32_t minInt(int32_t a, int32_t b) { return b < a ? b : a; }
inline int64_t minInt(int64_t a, int64_t b) { return b < a ? b : a; }
template <int W>
inline IntLanes<W> minInt(IntLanes<W> a, IntLanes<W> b) {
  return select(b < a, b, a);
}
inline int32_t maxInt(int32_t a, int32_t b) { return a < b ? b : a; }
inline int64_t maxInt(int64_t a, int64_t b) { return a < b ? b : a; }
template <int W>
inline IntLanes<W> maxInt(IntLanes<W> a, IntLanes<W> b) {
  return select(a < b, b, a);
}

// gatherTable(table, index): table[index] in every lane (a table lookup per fragment).
inline int32_t gatherTable(const int32_t* t, int32_t i) { return t[i]; }
inline int64_t gatherTable(const int32_t* t, int64_t i) { return t[i]; }
inline float gatherTable(const float* t, int32_t i) { return t[i]; }
inline double gatherTable(const float* t, int64_t i) { return t[i]; }
template <int W>
inline IntLanes<W> gatherTable(const int32_t* t, IntLanes<W> i) {
  IntLanes<W> r;
  for (int k = 0; k < W; ++k) r.v[k] = t[i.v[k]];
  return r;
}
template <int W>
inline FloatLanes<W> gatherTable(const float* t, IntLanes<W> i) {
  FloatLanes<W> r;
  for (int k = 0; k < W; ++k) r.v[k] = t[i.v[k]];
  return r;
}

// lookup32(table, index): table[index] for a table of at most 32 entries stored padded to 32 and
// 64-byte aligned. A gather unless the lane type has a faster exact form (AVX-512 permutes
// within two registers, core/simd/hwy_lanes.h).
template <class I>
inline auto lookup32(const float* t, I i) {
  return gatherTable(t, i);
}
template <class I>
inline auto lookup32(const int32_t* t, I i) {
  return gatherTable(t, i);
}

// Generic lane functions, written once for every F
template <class F>
inline F absLane(F x) {
  using I = IntOf<F>;
  return asFloat(asInt(x) & I(~LaneTraits<F>::kSignMask));
}

// Magnitude of a with the sign of b.
template <class F>
inline F copySign(F a, F b) {
  using I = IntOf<F>;
  const I sign(LaneTraits<F>::kSignMask);
  return asFloat((asInt(a) & I(~LaneTraits<F>::kSignMask)) | (asInt(b) & sign));
}

// IEEE floor is exact, so any correct implementation gives the same bits; with SSE4.1
// (x86-64-v2, see CMakeLists.txt) it is one roundss/roundps instruction.
inline float floorLane(float x) { return std::floor(x); }
inline double floorLane(double x) { return std::floor(x); }
template <int W>
inline FloatLanes<W> floorLane(FloatLanes<W> x) {
  return perLane(x, [](float f) { return std::floor(f); });
}

// IEEE 754-2008 minNum/maxNum: if exactly one operand is NaN, the other is returned.
template <class F>
inline F minLane(F a, F b) {
  return select(b < a || a != a, b, a);
}
template <class F>
inline F maxLane(F a, F b) {
  return select(a < b || a != a, b, a);
}

}  // namespace folar
