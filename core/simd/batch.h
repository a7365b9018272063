// Batch loops over structure-of-arrays inputs for any lane type F (float or an ISA's SimdFloat):
// vectors of F's width, the last partial vector padded by repeating the last element, results
// stored for the real elements only.
//
// For the kernel units only (core/simd/, raster/shade_*.cpp). Everything here is in an anonymous
// namespace, so an ISA unit's copies have internal linkage and cannot be shared with another
// unit by the linker (tests/check_isa_objects.sh).
#pragma once

#include <cstdint>
#include <type_traits>

#include "lanes.h"
#include "vec3.h"

// A batch kernel: everything it calls is inlined into it (the per-fragment templates are large,
// and out of line GCC passes their vector arguments and results through memory).
#define FOLAR_KERNEL [[gnu::flatten]]

namespace folar {
namespace {

template <class F>
inline constexpr int kBatchWidth = LaneTraits<F>::kWidth;

template <class F>
F loadBatch(const float* p, int i, int n) {
  if constexpr (std::is_same_v<F, float>) {
    (void)n;
    return p[i];
  } else {
    constexpr int W = kBatchWidth<F>;
    if (i + W <= n) return F::load(p + i);
    alignas(64) float t[W];
    for (int k = 0; k < W; ++k) t[k] = p[i + k < n ? i + k : n - 1];
    return F::load(t);
  }
}

template <class F>
IntOf<F> loadBatchInt(const int32_t* p, int i, int n) {
  if constexpr (std::is_same_v<F, float>) {
    (void)n;
    return p[i];
  } else {
    constexpr int W = kBatchWidth<F>;
    using I = IntOf<F>;
    if (i + W <= n) return I::load(p + i);
    alignas(64) int32_t t[W];
    for (int k = 0; k < W; ++k) t[k] = p[i + k < n ? i + k : n - 1];
    return I::load(t);
  }
}

template <class F>
Vec3T<F> loadBatch3(const float* x, const float* y, const float* z, int i, int n) {
  return {loadBatch<F>(x, i, n), loadBatch<F>(y, i, n), loadBatch<F>(z, i, n)};
}

// Stores the lanes of v (a lane type of F's width, or T itself for scalar F) at p[i..], only
// those below n.
template <class F, class V, class T>
void storeLanes(const V& v, T* p, int i, int n) {
  if constexpr (std::is_same_v<F, float>) {
    (void)n;
    p[i] = v;
  } else {
    constexpr int W = kBatchWidth<F>;
    if (i + W <= n) return v.store(p + i);
    alignas(64) T t[W];
    v.store(t);
    for (int k = 0; i + k < n; ++k) p[i + k] = t[k];
  }
}

template <class F>
void storeBatch(const F& v, float* p, int i, int n) {
  storeLanes<F>(v, p, i, n);
}

template <class F>
void storeBatchInt(const IntOf<F>& v, int32_t* p, int i, int n) {
  storeLanes<F>(v, p, i, n);
}

// fn(i) for i = 0, W, 2W, ... < n
template <class F, class Fn>
inline void forEachBatch(int n, Fn&& fn) {
  for (int i = 0; i < n; i += kBatchWidth<F>) fn(i);
}

}  // namespace
}  // namespace folar
