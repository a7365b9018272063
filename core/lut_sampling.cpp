#include "lut_sampling.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "errors.h"
#include "icosahedron.h"

namespace folar {

RaymapSampler::RaymapSampler(const RaymapTable& table) : n_(table.resolution()) {
  const size_t texels = size_t(n_) * n_;
  tau_.resize(kGroupCount * texels);
  r_.resize(kGroupCount * texels);
  for (int g = 0; g < kGroupCount; ++g)
    for (size_t i = 0; i < texels; ++i) {
      tau_[g * texels + i] = table.channels[2 * g][i];
      r_[g * texels + i] = table.channels[2 * g + 1][i];
    }
}

namespace {

// The two density samples around sigma and the weight of the upper one.
struct DensityBracket {
  int lo, hi;
  float weight;
};
DensityBracket densityBracket(double sigma, int n) {
  checkDensity(sigma, "fog density sigma");
  const double t = lut::coordOfSigma(sigma);
  const lut::Bracket b = lut::bracket(n, t);
  return {b.lo, b.hi, static_cast<float>(std::clamp(t, 0.0, 1.0) * (n - 1) - b.lo)};
}

}  // namespace

LsmSampler::LsmSampler(const LsmTable& table, double sigma) : n_(table.resolution()) {
  const DensityBracket b = densityBracket(sigma, n_);
  const size_t lo = size_t(table.slotOf(b.lo)) * n_, hi = size_t(table.slotOf(b.hi)) * n_;
  lo_.assign(table.total.begin() + lo, table.total.begin() + lo + n_);
  hi_.assign(table.total.begin() + hi, table.total.begin() + hi + n_);
  fv_ = b.weight;
}

IlsmSampler::IlsmSampler(const IlsmTable& table, double sigma) : n_(table.resolution()) {
  const DensityBracket b = densityBracket(sigma, n_);
  const size_t slice = size_t(n_) * n_;
  const size_t lo = size_t(table.slotOf(b.lo)) * slice, hi = size_t(table.slotOf(b.hi)) * slice;
  lo_.assign(table.lnL.begin() + lo, table.lnL.begin() + lo + slice);
  hi_.assign(table.lnL.begin() + hi, table.lnL.begin() + hi + slice);
  fv_ = b.weight;
  // integratedIncrease needs every column non-decreasing along lambda (the table is cumulative).
  for (const std::vector<float>* s : {&lo_, &hi_})
    for (int w = 1; w < n_; ++w)
      for (int u = 0; u < n_; ++u)
        if (!((*s)[size_t(w) * n_ + u] >= (*s)[size_t(w - 1) * n_ + u]))
          throw InputError("ilsm: ln L decreases along lambda at x sample " + std::to_string(u) +
                           ", lambda sample " + std::to_string(w) + " (an integrated model never does)");
}

}  // namespace folar
