#include "ilsm.h"

#include <cfloat>
#include <cmath>
#include <stdexcept>

#include "errors.h"
#include "input_limits.h"
#include "parallel.h"

namespace folar {

namespace {

void checkIlsmParams(const IlsmParams& p) {
  if (!limits::kIlsmResolution.contains(p.resolution))
    throw InputError("ilsm resolution must be in " + limits::kIlsmResolution.text());
  if (p.subSteps < 1 || p.subSteps > 1000) throw InputError("ilsm subSteps must be in [1, 1000]");
  checkLsmParams(p.lsm);
}

// lambda at every sub-step of the w axis: t(g) = g / ((N-1) S), so g = w S is exactly sample w.
std::vector<double> lambdaGrid(const IlsmParams& p) {
  const int count = (p.resolution - 1) * p.subSteps + 1;
  std::vector<double> lambda(count);
  for (int g = 0; g < count; ++g)
    lambda[g] = lut::axisX(static_cast<double>(g) / static_cast<double>((p.resolution - 1) * p.subSteps));
  return lambda;
}

std::vector<double> attenuationGrid(const std::vector<double>& lambda, double sigma) {
  std::vector<double> att(lambda.size() - 1);
  for (size_t g = 0; g + 1 < lambda.size(); ++g)
    att[g] = std::exp(-0.5 * sigma * (lambda[g] + lambda[g + 1]));
  return att;
}

// The column at x sample u; the first sample reads the 2D model at u's own continuous index
// (exactly sample u when the resolutions agree), not at u(X(t_u)), which rounding moves off the
// sample: at the far end neighbouring samples differ by a factor 1e10.
std::vector<double> integrateColumn(const IlsmParams& p, const std::vector<double>& lsmTotal,
                                    const std::vector<double>& lambda, const std::vector<double>& att,
                                    int u) {
  const double x = lut::axisX(lut::sampleT(u, p.resolution));
  const int n = p.resolution, steps = p.subSteps, nl = static_cast<int>(lsmTotal.size());
  auto radiance = [&](double s) {
    return lut::interpolate(lsmTotal.data(), nl, lut::coordOfX(std::sqrt(x * x + s * s)));
  };
  std::vector<double> out(n);
  double fPrev = radiance(lambda[0]);
  const double lsmIndex = static_cast<double>(u) * (nl - 1) / (p.resolution - 1);
  double cumulative = lut::interpolateAt(lsmTotal.data(), nl, lsmIndex) * lambda[0];
  out[0] = cumulative;
  for (int w = 1; w < n; ++w) {
    double interval = 0.0;
    for (int i = 0; i < steps; ++i) {
      const int g = (w - 1) * steps + i;
      const double fNext = radiance(lambda[g + 1]);
      interval += 0.5 * (fPrev + fNext) * att[g] * (lambda[g + 1] - lambda[g]);
      fPrev = fNext;
    }
    cumulative += interval;
    out[w] = cumulative;
  }
  return out;
}

}  // namespace

std::vector<double> integrateIlsmColumn(const IlsmParams& p, const std::vector<double>& lsmTotal,
                                        double sigma, int u) {
  checkIlsmParams(p);
  const std::vector<double> lambda = lambdaGrid(p);
  return integrateColumn(p, lsmTotal, lambda, attenuationGrid(lambda, sigma), u);
}

IlsmTable buildIlsm(const IlsmParams& p, const SigmaSamples& samples, const BuildOptions& options,
                    const std::map<double, LsmRow>* lsmRows) {
  checkIlsmParams(p);
  const int n = p.resolution;
  const int slices = static_cast<int>(samples.indices.size());
  IlsmTable table;
  table.params = p;
  table.sigma = samples;
  table.lnL.assign(size_t(slices) * n * n, 0.0f);
  const std::vector<double> lambda = lambdaGrid(p);
  for (int slot = 0; slot < slices; ++slot) {
    const double v = lut::sampleT(samples.indices[slot], n);
    const double sigma = lut::axisSigma(v);
    LsmRow computed;
    const LsmRow* row = nullptr;
    if (lsmRows) {
      const auto it = lsmRows->find(v);
      if (it != lsmRows->end()) row = &it->second;
    }
    if (!row) {
      computed = computeLsmRow(p.lsm, v, options.threads);
      row = &computed;
    }
    const std::vector<double> att = attenuationGrid(lambda, sigma);
    parallelFor(n, 8, options.threads, [&](int64_t b, int64_t e) {
      for (int64_t u = b; u < e; ++u) {
        const std::vector<double> column = integrateColumn(p, row->total, lambda, att, static_cast<int>(u));
        for (int w = 0; w < n; ++w)
          table.lnL[(size_t(slot) * n + w) * n + u] =
              static_cast<float>(std::log(std::max(column[w], double(FLT_MIN))));
      }
      if (options.progress) options.progress->advance(e - b);
    });
  }
  return table;
}

}  // namespace folar
