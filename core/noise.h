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
  F hash[4];      // permute(permute(permute(i.z + o.z) + i.y + o.y) + i.x + o.x)
};

namespace detail {
template <class F> inline F mod289(F x) { return x - floorLane(x / F(289)) * F(289); }
template <class F> inline F permute(F x) { return mod289((x * F(34) + F(1)) * x); }

// The corners before hashing: offsets x[c], the cell i (mod 289) and the corner steps o[c].
template <class F> struct SimplexCorners {
  Vec3T<F> x[4];
  Vec3T<F> i;
  Vec3T<F> o[4];
};

template <class F> SimplexCorners<F> simplexCorners(const Vec3T<F>& v) {
  const F cx = F(1) / F(6), cy = F(1) / F(3);
  // First corner
  const F sv = v.x * cy + v.y * cy + v.z * cy;
  const Vec3T<F> i{floorLane(v.x + sv), floorLane(v.y + sv), floorLane(v.z + sv)};
  const F si = i.x * cx + i.y * cx + i.z * cx;
  const Vec3T<F> x0{v.x - i.x + si, v.y - i.y + si, v.z - i.z + si};
  // Other corners: g = step(x0.yzx, x0.xyz), l = 1 - g, i1 = min(g, l.zxy), i2 = max(g, l.zxy)
  const Vec3T<F> g{cg::step(x0.y, x0.x), cg::step(x0.z, x0.y), cg::step(x0.x, x0.z)};
  const Vec3T<F> l{F(1) - g.x, F(1) - g.y, F(1) - g.z};
  const Vec3T<F> i1{minLane(g.x, l.z), minLane(g.y, l.x), minLane(g.z, l.y)};
  const Vec3T<F> i2{maxLane(g.x, l.z), maxLane(g.y, l.x), maxLane(g.z, l.y)};
  SimplexCorners<F> c;
  c.x[0] = x0;
  c.x[1] = {x0.x - i1.x + cx, x0.y - i1.y + cx, x0.z - i1.z + cx};
  c.x[2] = {x0.x - i2.x + cy, x0.y - i2.y + cy, x0.z - i2.z + cy};
  c.x[3] = {x0.x - F(0.5), x0.y - F(0.5), x0.z - F(0.5)};
  c.i = {mod289(i.x), mod289(i.y), mod289(i.z)};  // avoid truncation effects in permutation
  c.o[0] = {F(0), F(0), F(0)};
  c.o[1] = i1;
  c.o[2] = i2;
  c.o[3] = {F(1), F(1), F(1)};
  return c;
}

// The source's normalised gradient for a hash: the 7x7 grid folded onto an octahedron.
template <class F> Vec3T<F> hashGradient(F hash);
}  // namespace detail

template <class F> SimplexCell<F> simplexCell(const Vec3T<F>& v) {
  using detail::permute;
  const detail::SimplexCorners<F> c = detail::simplexCorners(v);
  SimplexCell<F> cell;
  for (int k = 0; k < 4; ++k) {
    cell.x[k] = c.x[k];
    cell.hash[k] = permute(permute(permute(c.i.z + c.o[k].z) + c.i.y + c.o[k].y) + c.i.x + c.o[k].x);
  }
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

// 14 h in exact arithmetic, h = 1 - |x| - |y| with x = (4 x_ - 13) / 14: an even integer, exact
// in float. The fold (h <= 0) and the ties (h == 0) are decided on it.
template <class F> inline F foldMeasure(const GradientIndex<F>& gi) {
  return F(14) - absLane(F(4) * gi.gx - F(13)) - absLane(F(4) * gi.gy - F(13));
}

// True where the octahedron fold h = 1 - |x| - |y| is exactly 0 in exact arithmetic.
template <class F> inline MaskOf<F> gradientTie(const GradientIndex<F>& gi) { return foldMeasure(gi) == F(0); }

template <class F> Vec3T<F> detail::hashGradient(F hash) {
  const GradientIndex<F> gi = gradientIndex(hash);
  const F x = (gi.gx * F(2) + F(0.5)) / F(7) - F(1);
  const F y = (gi.gy * F(2) + F(0.5)) / F(7) - F(1);
  const F h = F(1) - absLane(x) - absLane(y);
  // sh = -step(h, 0), with h <= 0 decided exactly on the integer grid
  const auto fold = foldMeasure(gi) <= F(0);
  const F sh = -select(fold, F(1), F(0));
  const F sx = floorLane(x) * F(2) + F(1);
  const F sy = floorLane(y) * F(2) + F(1);
  const Vec3T<F> grad{x + sx * sh, y + sy * sh, h};
  const F norm = F(1.79284291400159) - dot(grad, grad) * F(0.85373472095314);
  return {grad.x * norm, grad.y * norm, grad.z * norm};
}

// Kernel weight m = max(0.6 - |x|^2, 0); a corner contributes where m > 0.
template <class F> inline F cornerKernel(const Vec3T<F>& x) { return maxLane(F(0.6) - dot(x, x), F(0)); }

namespace detail {
// Sum of the corners' m^4 dot(x, grad), times 42, in the source's order.
template <class F> F mixCorners(const Vec3T<F> (&x)[4], const Vec3T<F> (&grad)[4]) {
  F mp[4];
  for (int c = 0; c < 4; ++c) {
    F m = cornerKernel(x[c]);
    m = m * m;
    m = m * m;
    mp[c] = m * dot(x[c], grad[c]);
  }
  return F(42) * (mp[0] + mp[1] + mp[2] + mp[3]);
}

// Tables of the source's integer-valued steps, each entry computed by the float code above for
// its integer argument, so that a lookup returns the same bits as the arithmetic:
// permute(x) for integer x in [kPermuteMin, kPermuteMax], and hashGradient(p) for the hashes
// p in the same range. Arguments in the noise stay in that range for |v| < 2^22 or so; outside
// it snoise takes the arithmetic path.
inline constexpr int kPermuteMin = -2, kPermuteMax = 580;
struct NoiseTables {
  float permute[kPermuteMax - kPermuteMin + 1];
  float gradient[3][kPermuteMax - kPermuteMin + 1];
};
const NoiseTables& noiseTables();

template <class F> F snoiseArithmetic(const Vec3T<F>& v) {
  const SimplexCell<F> cell = simplexCell(v);
  Vec3T<F> grad[4];
  for (int c = 0; c < 4; ++c) grad[c] = hashGradient(cell.hash[c]);
  return mixCorners(cell.x, grad);
}
}  // namespace detail

// 3D simplex noise, about [-1, 1]. For float lanes the integer-valued steps (permutation and
// gradient) are table lookups of the same float results (docs/noise-ties.md); the arithmetic
// path is kept for double and for arguments outside the tables.
template <class F> F snoise(const Vec3T<F>& v) {
  if constexpr (LaneTraits<F>::kMantissaBits == 23) {
    using I = IntOf<F>;
    const detail::NoiseTables& t = detail::noiseTables();
    const detail::SimplexCorners<F> c = detail::simplexCorners(v);
    // The largest permute argument is perm + i + 1 <= 288 + i + 1; i must also be >= 0.
    const F lo(0), hi(static_cast<float>(detail::kPermuteMax - 290));
    const auto inRange = c.i.x >= lo && c.i.x <= hi && c.i.y >= lo && c.i.y <= hi && c.i.z >= lo && c.i.z <= hi;
    if (anyOf(!inRange)) return detail::snoiseArithmetic(v);
    const I offset(-detail::kPermuteMin);
    auto perm = [&](F x) { return gatherTable(t.permute, truncToInt(x) + offset); };
    Vec3T<F> grad[4];
    for (int k = 0; k < 4; ++k) {
      const F hash = perm(perm(perm(c.i.z + c.o[k].z) + c.i.y + c.o[k].y) + c.i.x + c.o[k].x);
      const I index = truncToInt(hash) + offset;
      grad[k] = {gatherTable(t.gradient[0], index), gatherTable(t.gradient[1], index),
                 gatherTable(t.gradient[2], index)};
    }
    return detail::mixCorners(c.x, grad);
  } else {
    return detail::snoiseArithmetic(v);
  }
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
