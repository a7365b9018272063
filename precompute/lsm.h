// Light Scattering Model L_sigma(x) (docs/method.md section 3.2, thesis eqs. 16-18): radiance at distance x
// from a laser in homogeneous fog of density sigma, as the sum of the laser's direct light L_0 and H orders
// of scattering computed by iteration over a grid of cells around the receiving point.
#pragma once

#include <map>
#include <vector>

#include "build_options.h"
#include "lut.h"

namespace folar {

// One density sample's row, in double: iterates[e][n] = L_e(X(t_n)), total[n] = sum_e L_e.
struct LsmRow {
  std::vector<std::vector<double>> iterates;
  std::vector<double> total;
};

// The row at density coordinate v (sigma = D(v), cell width l(v)). The kernel
// l^3 exp(-sigma X2) / (4 pi X2^2) is computed once per row for j, k >= 0 (it depends on j^2 and
// k^2 only) and reused by every iteration; each iteration sums over (i, j, k) in the plain order
// i, then j, then k from -Nc and -M up. This gives the same bits as the plain triple loop
// that recomputes everything (tested).
LsmRow computeLsmRow(const LsmParams& params, double v, int threads);

// L_0 at distance x: sum over k in [-M, M] of exp(-sigma X) / (4 pi X^2), X = |(x, 0, k l)|.
double lsmDirect(double x, double sigma, double l, int layers);

// The table for the given density samples (rows in parallel, or x samples in parallel when
// there are few rows). keepRows, if given, receives the double rows keyed by v.
LsmTable buildLsm(const LsmParams& params, const SigmaSamples& samples, const BuildOptions& options,
                  std::map<double, LsmRow>* keepRows = nullptr);

// Validates parameters; throws std::invalid_argument naming the parameter and its range.
void checkLsmParams(const LsmParams& params);

}  // namespace folar
