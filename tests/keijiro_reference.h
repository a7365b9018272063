// keijiro/NoiseShader's SimplexNoise3D transcribed literally, as an independent reference for
// core/noise.h. It keeps the source's float4 expressions and its fold test sh = -step(h, 0)
// on the computed h (no exact tie decision). Templated so that it can also run in double,
// which is the reading docs/method.md section 1 rejects: the double h picks the other gradient at ties.
#pragma once

#include <cmath>

namespace folar::test {

template <class T>
struct V4 {
  T x, y, z, w;
};
template <class T>
struct V3 {
  T x, y, z;
};

template <class T>
T kjFloor(T v) {
  return std::floor(v);
}
template <class T>
T kjStep(T edge, T v) {
  return v >= edge ? T(1) : T(0);
}
template <class T>
T kjMod289(T x) {
  return x - kjFloor(x / T(289.0)) * T(289.0);
}
template <class T>
T kjPermute(T x) {
  return kjMod289((x * T(34.0) + T(1.0)) * x);
}
template <class T>
T kjTaylorInvSqrt(T r) {
  return T(1.79284291400159) - r * T(0.85373472095314);
}
template <class T>
T kjDot(V3<T> a, V3<T> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
T kjMin(T a, T b) {
  return a < b ? a : b;
}
template <class T>
T kjMax(T a, T b) {
  return a > b ? a : b;
}

template <class T>
T keijiroSnoise(V3<T> v) {
  const T Cx = T(1.0) / T(6.0), Cy = T(1.0) / T(3.0);
  // First corner
  const T dv = v.x * Cy + v.y * Cy + v.z * Cy;
  V3<T> i{kjFloor(v.x + dv), kjFloor(v.y + dv), kjFloor(v.z + dv)};
  const T di = i.x * Cx + i.y * Cx + i.z * Cx;
  const V3<T> x0{v.x - i.x + di, v.y - i.y + di, v.z - i.z + di};
  // Other corners
  const V3<T> g{kjStep(x0.y, x0.x), kjStep(x0.z, x0.y), kjStep(x0.x, x0.z)};
  const V3<T> l{T(1.0) - g.x, T(1.0) - g.y, T(1.0) - g.z};
  const V3<T> i1{kjMin(g.x, l.z), kjMin(g.y, l.x), kjMin(g.z, l.y)};
  const V3<T> i2{kjMax(g.x, l.z), kjMax(g.y, l.x), kjMax(g.z, l.y)};
  const V3<T> x1{x0.x - i1.x + Cx, x0.y - i1.y + Cx, x0.z - i1.z + Cx};
  const V3<T> x2{x0.x - i2.x + Cy, x0.y - i2.y + Cy, x0.z - i2.z + Cy};
  const V3<T> x3{x0.x - T(0.5), x0.y - T(0.5), x0.z - T(0.5)};
  // Permutations
  i = {kjMod289(i.x), kjMod289(i.y), kjMod289(i.z)};
  const V4<T> oz{T(0.0), i1.z, i2.z, T(1.0)}, oy{T(0.0), i1.y, i2.y, T(1.0)}, ox{T(0.0), i1.x, i2.x, T(1.0)};
  auto perm = [&](T ozc, T oyc, T oxc) {
    return kjPermute(kjPermute(kjPermute(i.z + ozc) + i.y + oyc) + i.x + oxc);
  };
  const V4<T> p{perm(oz.x, oy.x, ox.x), perm(oz.y, oy.y, ox.y), perm(oz.z, oy.z, ox.z),
                perm(oz.w, oy.w, ox.w)};
  // Gradients: 7x7 points over a square, mapped onto an octahedron.
  auto mod49 = [](T q) { return q - T(49.0) * kjFloor(q / T(49.0)); };
  const V4<T> j{mod49(p.x), mod49(p.y), mod49(p.z), mod49(p.w)};
  const V4<T> x_{kjFloor(j.x / T(7.0)), kjFloor(j.y / T(7.0)), kjFloor(j.z / T(7.0)), kjFloor(j.w / T(7.0))};
  const V4<T> y_{kjFloor(j.x - T(7.0) * x_.x), kjFloor(j.y - T(7.0) * x_.y), kjFloor(j.z - T(7.0) * x_.z),
                 kjFloor(j.w - T(7.0) * x_.w)};
  auto grid = [](T q) { return (q * T(2.0) + T(0.5)) / T(7.0) - T(1.0); };
  const V4<T> x{grid(x_.x), grid(x_.y), grid(x_.z), grid(x_.w)};
  const V4<T> y{grid(y_.x), grid(y_.y), grid(y_.z), grid(y_.w)};
  auto hf = [](T a, T b) { return T(1.0) - std::fabs(a) - std::fabs(b); };
  const V4<T> h{hf(x.x, y.x), hf(x.y, y.y), hf(x.z, y.z), hf(x.w, y.w)};
  const V4<T> b0{x.x, x.y, y.x, y.y}, b1{x.z, x.w, y.z, y.w};
  const V4<T> s0{kjFloor(b0.x) * T(2.0) + T(1.0), kjFloor(b0.y) * T(2.0) + T(1.0),
                 kjFloor(b0.z) * T(2.0) + T(1.0), kjFloor(b0.w) * T(2.0) + T(1.0)};
  const V4<T> s1{kjFloor(b1.x) * T(2.0) + T(1.0), kjFloor(b1.y) * T(2.0) + T(1.0),
                 kjFloor(b1.z) * T(2.0) + T(1.0), kjFloor(b1.w) * T(2.0) + T(1.0)};
  const V4<T> sh{-kjStep(h.x, T(0.0)), -kjStep(h.y, T(0.0)), -kjStep(h.z, T(0.0)), -kjStep(h.w, T(0.0))};
  // a0 = b0.xzyw + s0.xzyw * sh.xxyy; a1 = b1.xzyw + s1.xzyw * sh.zzww
  const V4<T> a0{b0.x + s0.x * sh.x, b0.z + s0.z * sh.x, b0.y + s0.y * sh.y, b0.w + s0.w * sh.y};
  const V4<T> a1{b1.x + s1.x * sh.z, b1.z + s1.z * sh.z, b1.y + s1.y * sh.w, b1.w + s1.w * sh.w};
  V3<T> g0{a0.x, a0.y, h.x}, g1{a0.z, a0.w, h.y}, g2{a1.x, a1.y, h.z}, g3{a1.z, a1.w, h.w};
  // Normalise gradients
  const V4<T> norm{kjTaylorInvSqrt(kjDot(g0, g0)), kjTaylorInvSqrt(kjDot(g1, g1)),
                   kjTaylorInvSqrt(kjDot(g2, g2)), kjTaylorInvSqrt(kjDot(g3, g3))};
  g0 = {g0.x * norm.x, g0.y * norm.x, g0.z * norm.x};
  g1 = {g1.x * norm.y, g1.y * norm.y, g1.z * norm.y};
  g2 = {g2.x * norm.z, g2.y * norm.z, g2.z * norm.z};
  g3 = {g3.x * norm.w, g3.y * norm.w, g3.z * norm.w};
  // Mix final noise value
  V4<T> m{kjMax(T(0.6) - kjDot(x0, x0), T(0.0)), kjMax(T(0.6) - kjDot(x1, x1), T(0.0)),
          kjMax(T(0.6) - kjDot(x2, x2), T(0.0)), kjMax(T(0.6) - kjDot(x3, x3), T(0.0))};
  m = {m.x * m.x, m.y * m.y, m.z * m.z, m.w * m.w};
  m = {m.x * m.x, m.y * m.y, m.z * m.z, m.w * m.w};
  const V4<T> px{kjDot(x0, g0), kjDot(x1, g1), kjDot(x2, g2), kjDot(x3, g3)};
  return T(42.0) * (m.x * px.x + m.y * px.y + m.z * px.z + m.w * px.w);
}

}  // namespace folar::test
