// Integrated Light Scattering Model (docs/method.md section 3.3, thesis eqs. 21-26):
// L_{sigma,x}(lambda) = integral_0^lambda L_sigma(sqrt(x^2 + s^2)) exp(-sigma s) ds, stored as ln L.
#pragma once

#include <map>

#include "build_options.h"
#include "lsm.h"
#include "lut.h"

namespace folar {

// One (sigma, x) column, x = X(t_u) for x sample u: L at every lambda sample, cumulative along w. lsmTotal is
// the 2D model's total L at the density (params.lsm.resolution samples), read by interpolation in u. First
// sample L_sigma(x) X(0); then per interval [t_{w-1}, t_w], subSteps equal steps in w, trapezoid with the
// midpoint attenuation exp(-sigma (a + b) / 2) (docs/method.md section 3.3's resolution: the trapezoid's 1/2
// included, the interval ending at the sample).
std::vector<double> integrateIlsmColumn(const IlsmParams& params, const std::vector<double>& lsmTotal,
                                        double sigma, int u);

// The table for the given density samples. lsmRows supplies the 2D model's row at each density
// coordinate v (computed with params.lsm when absent); pass the rows of an LSM build of the same
// resolution to avoid computing them twice.
IlsmTable buildIlsm(const IlsmParams& params, const SigmaSamples& samples, const BuildOptions& options,
                    const std::map<double, LsmRow>* lsmRows = nullptr);

}  // namespace folar
