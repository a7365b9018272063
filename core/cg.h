// Cg semantics (thesis 3.2, docs/method.md section 0) for every lane type.
//
// clamp(x, a, b) = max(a, min(b, x)), so swapped bounds return a; lerp(a, b, f) = (1-f)a + f b,
// exact at f = 0 and f = 1 (the form a + f(b - a) is not); saturate(x) = clamp(x, 0, 1);
// step(edge, x) = x >= edge ? 1 : 0. atan2 lives in elementary.h (y first, as in Cg).
#pragma once

#include "lanes.h"

namespace folar::cg {

template <class F>
inline F min(F a, F b) {
  return minLane(a, b);
}
template <class F>
inline F max(F a, F b) {
  return maxLane(a, b);
}
template <class F>
inline F clamp(F x, F a, F b) {
  return maxLane(a, minLane(b, x));
}
template <class F>
inline F saturate(F x) {
  return clamp(x, F(0), F(1));
}
template <class F>
inline F lerp(F a, F b, F f) {
  return (F(1) - f) * a + f * b;
}
template <class F>
inline F step(F edge, F x) {
  return select(x >= edge, F(1), F(0));
}
template <class F>
inline F abs(F x) {
  return absLane(x);
}
template <class F>
inline F floor(F x) {
  return floorLane(x);
}

}  // namespace folar::cg
