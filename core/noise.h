// Simplex noise snoise(v) and its fBm (SPEC section 1).
//
// A port of the 3D simplex noise of Ashima Arts' webgl-noise in the HLSL form of
// K. Takahashi's NoiseShader (SimplexNoise3D): mod289 / permute / taylorInvSqrt, gradients from
// a 7x7 grid folded onto an octahedron, kernel max(0.6 - |x|^2, 0)^4, result 42 * dot(m, px).
// Every operation keeps that source's order (x/289, p/49, j/7, (x_*2+0.5)/7-1, left-to-right
// dot products). One change: the octahedron fold h <= 0 is decided exactly with the integer
// test 14 - |4x_-13| - |4y_-13| <= 0 (SPEC section 1, docs/noise-ties.md), which equals the
// exact-arithmetic branch and keijiro's float result, and makes the double evaluation agree.
#pragma once

#include "cg.h"
#include "vec3.h"

namespace folar {

// SimplexCell: the four corner offsets of the simplex holding v and their permuted hashes.
template <class F> struct SimplexCell {
  Vec3T<F> x[4];  // v minus corner c, in skewed-back (world) units
  F hash[4];      // permute(permute(permute(i.z + o.z) + i.y + o.y) + i.x + o.x), in [0, 289)
};

namespace detail {
template <class F> inline F mod289(F x) { return x - floorLane(x / F(289)) * F(289); }
template <class F> inline F permute(F x) { return mod289((x * F(34) + F(1)) * x); }
}  // namespace detail

template <class F> SimplexCell<F> simplexCell(const Vec3T<F>& v) {
  using detail::mod289;
  using detail::permute;
  const F cx = F(1) / F(6), cy = F(1) / F(3);
  // First corner
  const F sv = v.x * cy + v.y * cy + v.z * cy;
  Vec3T<F> i{floorLane(v.x + sv), floorLane(v.y + sv), floorLane(v.z + sv)};
  const F si = i.x * cx + i.y * cx + i.z * cx;
  const Vec3T<F> x0{v.x - i.x + si, v.y - i.y + si, v.z - i.z + si};
  // Other corners: g = step(x0.yzx, x0.xyz), l = 1 - g, i1 = min(g, l.zxy), i2 = max(g, l.zxy)
  const Vec3T<F> g{cg::step(x0.y, x0.x), cg::step(x0.z, x0.y), cg::step(x0.x, x0.z)};
  const Vec3T<F> l{F(1) - g.x, F(1) - g.y, F(1) - g.z};
  const Vec3T<F> i1{minLane(g.x, l.z), minLane(g.y, l.x), minLane(g.z, l.y)};
  const Vec3T<F> i2{maxLane(g.x, l.z), maxLane(g.y, l.x), maxLane(g.z, l.y)};
  SimplexCell<F> cell;
  cell.x[0] = x0;
  cell.x[1] = {x0.x - i1.x + cx, x0.y - i1.y + cx, x0.z - i1.z + cx};
  cell.x[2] = {x0.x - i2.x + cy, x0.y - i2.y + cy, x0.z - i2.z + cy};
  cell.x[3] = {x0.x - F(0.5), x0.y - F(0.5), x0.z - F(0.5)};
  // Permutations
  i = {mod289(i.x), mod289(i.y), mod289(i.z)};
  const Vec3T<F> o[4] = {{F(0), F(0), F(0)}, i1, i2, {F(1), F(1), F(1)}};
  for (int c = 0; c < 4; ++c)
    cell.hash[c] = permute(permute(permute(i.z + o[c].z) + i.y + o[c].y) + i.x + o[c].x);
  return cell;
}

// Gradient grid cell (x_, y_) in {0..6}^2 of a hash, as the source computes it.
template <class F> struct GradientIndex {
  F gx, gy;
};
template <class F> inline GradientIndex<F> gradientIndex(F hash) {
  const F j = hash - F(49) * floorLane(hash / F(49));
  const F gx = floorLane(j / F(7));
  return {gx, floorLane(j - F(7) * gx)};
}

// True where the octahedron fold h = 1 - |x| - |y| is exactly 0 in exact arithmetic.
template <class F> inline MaskOf<F> gradientTie(const GradientIndex<F>& gi) {
  return F(14) - absLane(F(4) * gi.gx - F(13)) - absLane(F(4) * gi.gy - F(13)) == F(0);
}

// Kernel weight m = max(0.6 - |x|^2, 0); a corner contributes where m > 0.
template <class F> inline F cornerKernel(const Vec3T<F>& x) { return maxLane(F(0.6) - dot(x, x), F(0)); }

// 3D simplex noise in [-1, 1].
template <class F> F snoise(const Vec3T<F>& v) {
  const SimplexCell<F> cell = simplexCell(v);
  F mp[4];  // m^4 * dot(x, grad) per corner
  for (int c = 0; c < 4; ++c) {
    const GradientIndex<F> gi = gradientIndex(cell.hash[c]);
    const F x = (gi.gx * F(2) + F(0.5)) / F(7) - F(1);
    const F y = (gi.gy * F(2) + F(0.5)) / F(7) - F(1);
    const F h = F(1) - absLane(x) - absLane(y);
    // sh = -step(h, 0), with h <= 0 decided exactly on the integer grid
    const auto fold =
        F(14) - absLane(F(4) * gi.gx - F(13)) - absLane(F(4) * gi.gy - F(13)) <= F(0);
    const F sh = -select(fold, F(1), F(0));
    const F sx = floorLane(x) * F(2) + F(1);
    const F sy = floorLane(y) * F(2) + F(1);
    Vec3T<F> grad{x + sx * sh, y + sy * sh, h};
    const F norm = F(1.79284291400159) - dot(grad, grad) * F(0.85373472095314);
    grad = {grad.x * norm, grad.y * norm, grad.z * norm};
    F m = cornerKernel(cell.x[c]);
    m = m * m;
    m = m * m;
    mp[c] = m * dot(cell.x[c], grad);
  }
  return F(42) * (mp[0] + mp[1] + mp[2] + mp[3]);
}

// True where some corner with m > 0 has a gradient tie (the points where ports may differ).
template <class F> MaskOf<F> snoiseHasContributingTie(const Vec3T<F>& v) {
  const SimplexCell<F> cell = simplexCell(v);
  MaskOf<F> any = F(1) < F(0);
  for (int c = 0; c < 4; ++c)
    any = any || (gradientTie(gradientIndex(cell.hash[c])) && cornerKernel(cell.x[c]) > F(0));
  return any;
}

// fBm(p) = sum_{i=1..5} 0.5^i snoise(2^i p) (SPEC section 1: amplitude halves, frequency doubles).
inline constexpr int kFbmOctaves = 5;
template <class F> F fbm(const Vec3T<F>& p) {
  F sum(0);
  float amplitude = 0.5f, frequency = 2.0f;
  for (int octave = 1; octave <= kFbmOctaves; ++octave) {
    sum = sum + F(amplitude) * snoise(p * F(frequency));
    amplitude *= 0.5f;
    frequency *= 2.0f;
  }
  return sum;
}

}  // namespace folar
