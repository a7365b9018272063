// Vec3T: a 3-vector over any lane type (float, double, FloatLanes<W>).
//
// The per-fragment code needs vectors whose components are lanes, which GLM's vec does not
// allow; GLM stays the independent reference in the tests. Every operation is written out in a
// fixed order (dot is ((x*x' + y*y') + z*z')), so results are the same bits for every lane type.
#pragma once

#include "lanes.h"

namespace folar {

template <class F>
struct Vec3T {
  F x, y, z;

  Vec3T() = default;
  constexpr Vec3T(F x_, F y_, F z_) : x(x_), y(y_), z(z_) {}
  // Broadcast a vector of another lane type (e.g. Vec3T<float> -> Vec3T<FloatLanes<8>>).
  template <class G>
  requires(!std::is_same_v<F, G>) constexpr explicit Vec3T(const Vec3T<G>& o)
      : x(F(o.x)), y(F(o.y)), z(F(o.z)) {}

  Vec3T& operator+=(const Vec3T& o) { return *this = *this + o; }
  Vec3T& operator-=(const Vec3T& o) { return *this = *this - o; }
  friend Vec3T operator+(const Vec3T& a, const Vec3T& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3T operator-(const Vec3T& a, const Vec3T& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3T operator-(const Vec3T& a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3T operator*(const Vec3T& a, F s) { return {a.x * s, a.y * s, a.z * s}; }
  friend Vec3T operator*(F s, const Vec3T& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend Vec3T operator/(const Vec3T& a, F s) { return {a.x / s, a.y / s, a.z / s}; }
};

using Vec3f = Vec3T<float>;
using Vec3d = Vec3T<double>;

template <class F>
inline F dot(const Vec3T<F>& a, const Vec3T<F>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class F>
inline Vec3T<F> cross(const Vec3T<F>& a, const Vec3T<F>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class F>
inline F length(const Vec3T<F>& a) {
  return sqrtLane(dot(a, a));
}
// Division by the length (three correctly rounded divisions), not a reciprocal square root.
template <class F>
inline Vec3T<F> normalize(const Vec3T<F>& a) {
  return a / length(a);
}
template <class F>
inline Vec3T<F> absLane(const Vec3T<F>& a) {
  return {absLane(a.x), absLane(a.y), absLane(a.z)};
}

}  // namespace folar
