// Ray-mapped textures (docs/method.md section 3.1, thesis eqs. 10-12): for each of the 12 icosahedron
// directions n_k and each texel, the optical thickness tau of the chord through the unit fog spheroid along
// n_k at the texel's offset, and the chord's half-length r.
#pragma once

#include "build_options.h"
#include "lut.h"

namespace folar {

struct RaymapTexel {
  float tau, r;
};

// Texel offsets: a = ((c+0.5)/N - 0.5)*2.5 written as (2c+1-N)/N*1.25, which is exactly odd
// under c -> N-1-c (the antipodal mirror relies on it).
float raymapTexelCoord(int index, int resolution);

// The chord through offset v along unit direction n: 0 outside the unit disc, else the midpoint
// rule with n = max(1, ceil(2h/step)) equal steps, samples at t_m = (2m+1-n)/n * h (exactly odd in
// m -> n-1-m) and pairs (m, n-1-m) summed first, so that the reversed direction gives the same bits.
RaymapTexel integrateChord(const FogParams& fog, const Vec3f& v, const Vec3f& n, float step);

// Index of the group whose direction is -n_k (same up vector): 0<->3, 1<->2, 4<->7, 5<->6, 8<->11, 9<->10.
int antipodalGroup(int k);

// Builds all 12 textures. mirror = true computes 6 and mirrors the antipodes (bit-identical to
// computing all 12: tested); false computes all 12.
RaymapTable buildRaymap(const RaymapParams& params, const BuildOptions& options, bool mirror = true);

}  // namespace folar
