// Simplex noise snoise(v) and its fBm (docs/method.md section 1).
//
// A port of the 3D simplex noise of Ashima Arts' webgl-noise in the HLSL form of
// K. Takahashi's NoiseShader (SimplexNoise3D): mod289 / permute / taylorInvSqrt, gradients from
// a 7x7 grid folded onto an octahedron, kernel max(0.6 - |x|^2, 0)^4, result 42 * dot(m, px).
// Every operation keeps that source's order (x/289, p/49, j/7, (x_*2+0.5)/7-1, left-to-right
// dot products). One change: the octahedron fold h <= 0 is decided exactly with the integer
// test 14 - |4x_-13| - |4y_-13| <= 0 (docs/method.md section 1, docs/noise-ties.md), which equals the
// exact-arithmetic branch and keijiro's float result, and makes the double evaluation agree.
#pragma once

#include <array>

#include "cg.h"
#include "vec3.h"

namespace folar {

// SimplexCell: the four corner offsets of the simplex holding v and their permuted hashes.
template <class F>
struct SimplexCell {
  Vec3T<F> x[4];  // v minus corner c, in skewed-back (world) units
  F hash[4];      // permute(permute(permute(i.z + o.z) + i.y + o.y) + i.x + o.x)
};

// gatherGradient49(table, j): table[j] for j in [0, 64), a table of 64 floats, 64-byte aligned;
// a gather, unless the lane type has a faster exact lookup (AVX-512 holds the table in
// registers, core/simd/hwy_lanes.h). Called unqualified, so that a lane type's own is found.
template <class I>
inline auto gatherGradient49(const float* table, I j) {
  return gatherTable(table, j);
}

namespace detail {
template <class F>
inline F mod289(F x) {
  return x - floorLane(x / F(289)) * F(289);
}
template <class F>
inline F permute(F x) {
  return mod289((x * F(34) + F(1)) * x);
}

// The corners before hashing: offsets x[c], the cell i (mod 289) and the corner steps o[c].
template <class F>
struct SimplexCorners {
  Vec3T<F> x[4];
  Vec3T<F> i;
  Vec3T<F> o[4];
};

template <class F>
SimplexCorners<F> simplexCorners(const Vec3T<F>& v) {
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
template <class F>
Vec3T<F> hashGradient(F hash);
}  // namespace detail

template <class F>
SimplexCell<F> simplexCell(const Vec3T<F>& v) {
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
template <class F>
struct GradientIndex {
  F gx, gy;
};
template <class F>
inline F gradientIndexJ(F hash) {
  return hash - F(49) * floorLane(hash / F(49));
}
template <class F>
inline GradientIndex<F> gradientIndex(F hash) {
  const F j = gradientIndexJ(hash);
  const F gx = floorLane(j / F(7));
  return {gx, floorLane(j - F(7) * gx)};
}

// 14 h in exact arithmetic, h = 1 - |x| - |y| with x = (4 x_ - 13) / 14: an even integer, exact
// in float. The fold (h <= 0) and the ties (h == 0) are decided on it.
template <class F>
inline F foldMeasure(const GradientIndex<F>& gi) {
  return F(14) - absLane(F(4) * gi.gx - F(13)) - absLane(F(4) * gi.gy - F(13));
}

// True where the octahedron fold h = 1 - |x| - |y| is exactly 0 in exact arithmetic.
template <class F>
inline MaskOf<F> gradientTie(const GradientIndex<F>& gi) {
  return foldMeasure(gi) == F(0);
}

template <class F>
Vec3T<F> detail::hashGradient(F hash) {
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
template <class F>
inline F cornerKernel(const Vec3T<F>& x) {
  return maxLane(F(0.6) - dot(x, x), F(0));
}

namespace detail {
// Sum of the corners' m^4 dot(x, grad), times 42, in the source's order.
template <class F>
F mixCorners(const Vec3T<F> (&x)[4], const Vec3T<F> (&grad)[4]) {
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
// permute(x) for integer x in [kPermuteMin, kPermuteMax], hashGradient(p) for the hashes p in
// the same range, and hashGradient(j) for j = 0..48 (the gradient depends on the hash only
// through j = hash - 49 floor(hash / 49)), padded to 64 entries. Arguments in the noise stay in
// that range for |v| < 2^22 or so; outside it snoise takes the arithmetic path.
inline constexpr int kPermuteMin = -2, kPermuteMax = 580;
struct NoiseTables {
  float permute[kPermuteMax - kPermuteMin + 1];
  float gradient[3][kPermuteMax - kPermuteMin + 1];
  alignas(64) float gradient49[3][64];
};
const NoiseTables& noiseTables();

template <class F>
F snoiseArithmetic(const Vec3T<F>& v) {
  const SimplexCell<F> cell = simplexCell(v);
  Vec3T<F> grad[4];
  for (int c = 0; c < 4; ++c) grad[c] = hashGradient(cell.hash[c]);
  return mixCorners(cell.x, grad);
}

// Division-free forms of the in-range steps, exact where the table path applies. For an integer
// x in [0, 2^24), floor(x / 289) with a correctly rounded division is the true quotient (the
// fraction of x / 289 is 0 or at least 1/289, far above half an ulp), so mod289(x) is x mod 289;
// x * float(1/289) errs by less than 0.005 in the quotient for x < 1.2e7, so its floor is off by
// at most one, which one correction each way undoes. Likewise hash mod 49 for an integer hash
// in [0, 289) (quotient error below 1e-5, fractions 0 or at least 1/49; only an exact multiple
// can fall one short).
template <class F>
inline F permuteInRange(F x) {  // x an integer in [0, 580]
  const F y = (x * F(34) + F(1)) * x;
  F r = y - floorLane(y * F(1.0f / 289.0f)) * F(289);
  r = select(r < F(0), r + F(289), r);
  return select(r >= F(289), r - F(289), r);
}
template <class F>
inline F hashMod49(F hash) {  // hash an integer in [0, 289)
  const F r = hash - F(49) * floorLane(hash * F(1.0f / 49.0f));
  return select(r >= F(49), r - F(49), r);
}

// The four corners' hashes, with perm = the permutation (a lookup or the arithmetic). The first
// step's argument c.i.z + o.z takes two values only (o.z is 0 or 1), so perm runs on both and
// each corner selects its own (the same bits as perm of its argument).
template <class F, class Perm>
std::array<F, 4> cornerHashes(const SimplexCorners<F>& c, Perm perm) {
  const F pz0 = perm(c.i.z), pz1 = perm(c.i.z + F(1));
  std::array<F, 4> hash;
  for (int k = 0; k < 4; ++k) {
    const F pz = k == 0 ? pz0 : k == 3 ? pz1 : select(c.o[k].z > F(0), pz1, pz0);
    hash[k] = perm(perm(pz + c.i.y + c.o[k].y) + c.i.x + c.o[k].x);
  }
  return hash;
}
}  // namespace detail

// How snoise evaluates the integer-valued steps (permutation and gradient) for a lane type.
// Every form gives the same bits: a looked-up value is the float code's own result for its
// integer argument (tests/isa_test.cpp checks every form under every ISA).
enum class NoiseForm {
  Table,            // permutation and gradient by table lookups (gathers)
  Arithmetic,       // both computed: snoiseArithmetic
  Gradient49,       // permutation computed, gradient looked up by j = hash mod 49 in 49 entries
  TableGradient49,  // permutation by table lookups, gradient by j in 49 entries
};
// The form snoise uses for F; a lane type chooses its fastest (core/simd/hwy_lanes.h).
template <class F>
inline constexpr NoiseForm kNoiseForm = NoiseForm::Table;

// 3D simplex noise, about [-1, 1], in the given form. The arithmetic path is kept for double and
// for arguments outside the tables (then for every lane of a vector).
template <NoiseForm Form, class F>
F snoiseAs(const Vec3T<F>& v) {
  if constexpr (LaneTraits<F>::kMantissaBits != 23 || Form == NoiseForm::Arithmetic) {
    return detail::snoiseArithmetic(v);
  } else {
    using I = IntOf<F>;
    const detail::NoiseTables& t = detail::noiseTables();
    const detail::SimplexCorners<F> c = detail::simplexCorners(v);
    // The largest permute argument is perm + i + 1 <= 288 + i + 1; i must also be >= 0.
    const F lo(0), hi(static_cast<float>(detail::kPermuteMax - 290));
    const auto inRange =
        c.i.x >= lo && c.i.x <= hi && c.i.y >= lo && c.i.y <= hi && c.i.z >= lo && c.i.z <= hi;
    if (anyOf(!inRange)) return detail::snoiseArithmetic(v);
    const I offset(-detail::kPermuteMin);
    constexpr bool tablePermutation = Form == NoiseForm::Table || Form == NoiseForm::TableGradient49;
    const std::array<F, 4> hash =
        tablePermutation
            ? detail::cornerHashes(c, [&](F x) { return gatherTable(t.permute, truncToInt(x) + offset); })
            : detail::cornerHashes(c, [](F x) { return detail::permuteInRange(x); });
    Vec3T<F> grad[4];
    for (int k = 0; k < 4; ++k) {
      if constexpr (Form == NoiseForm::Table) {
        const I index = truncToInt(hash[k]) + offset;
        grad[k] = {gatherTable(t.gradient[0], index), gatherTable(t.gradient[1], index),
                   gatherTable(t.gradient[2], index)};
      } else {
        // In range every hash is an integer in [0, 289), and j = hash mod 49.
        const I j = truncToInt(detail::hashMod49(hash[k]));
        grad[k] = {gatherGradient49(t.gradient49[0], j), gatherGradient49(t.gradient49[1], j),
                   gatherGradient49(t.gradient49[2], j)};
      }
    }
    return detail::mixCorners(c.x, grad);
  }
}

template <class F>
F snoise(const Vec3T<F>& v) {
  return snoiseAs<kNoiseForm<F>>(v);
}

// True where some corner with m > 0 has a gradient tie (the points where ports may differ).
template <class F>
MaskOf<F> snoiseHasContributingTie(const Vec3T<F>& v) {
  const SimplexCell<F> cell = simplexCell(v);
  MaskOf<F> any = F(1) < F(0);
  for (int c = 0; c < 4; ++c)
    any = any || (gradientTie(gradientIndex(cell.hash[c])) && cornerKernel(cell.x[c]) > F(0));
  return any;
}

// fBm(p) = sum_{i=1..5} 0.5^i snoise(2^i p) (docs/method.md section 1: amplitude halves, frequency doubles).
inline constexpr int kFbmOctaves = 5;
template <NoiseForm Form, class F>
F fbmAs(const Vec3T<F>& p) {
  F sum(0);
  float amplitude = 0.5f, frequency = 2.0f;
  for (int octave = 1; octave <= kFbmOctaves; ++octave) {
    sum = sum + F(amplitude) * snoiseAs<Form>(p * F(frequency));
    amplitude *= 0.5f;
    frequency *= 2.0f;
  }
  return sum;
}
template <class F>
F fbm(const Vec3T<F>& p) {
  return fbmAs<kNoiseForm<F>>(p);
}

// The fBm's first `octaves` terms (1 to 5), summed in the same order: at 5 it is fbm's bits, and
// each shorter sum is the longer one's partial sum (the plus variant's density samples,
// docs/method.md section 8).
template <class F>
F fbmOctaves(const Vec3T<F>& p, int octaves) {
  F sum(0);
  float amplitude = 0.5f, frequency = 2.0f;
  for (int octave = 1; octave <= octaves; ++octave) {
    sum = sum + F(amplitude) * snoiseAs<kNoiseForm<F>>(p * F(frequency));
    amplitude *= 0.5f;
    frequency *= 2.0f;
  }
  return sum;
}

}  // namespace folar
