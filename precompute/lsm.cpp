#include "lsm.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "errors.h"
#include "input_limits.h"
#include "parallel.h"

namespace folar {

namespace {
constexpr double kFourPi = 4.0 * std::numbers::pi;
}

void checkLsmParams(const LsmParams& p) {
  if (!limits::kLsmResolution.contains(p.resolution))
    throw InputError("lsm resolution must be in " + limits::kLsmResolution.text());
  if (p.iterations < 0 || p.iterations > 99) throw InputError("lsm iterations H must be in [0, 99]");
  if (!(p.rho >= 0.0 && p.rho <= 1.0)) throw InputError("lsm rho must be in [0, 1]");
  if (p.cells < 0 || p.cells > 200) throw InputError("lsm cells Nc must be in [0, 200]");
  if (p.layers < 0 || p.layers > 50) throw InputError("lsm layers M must be in [0, 50]");
}

double lsmDirect(double x, double sigma, double l, int layers) {
  double sum = 0.0;
  for (int k = -layers; k <= layers; ++k) {
    const double kl = k * l;
    const double X = std::sqrt(x * x + kl * kl);
    sum += std::exp(-sigma * X) / (kFourPi * X * X);
  }
  return sum;
}

LsmRow computeLsmRow(const LsmParams& p, double v, int threads) {
  checkLsmParams(p);
  const int n = p.resolution, nc = p.cells, m = p.layers;
  const double sigma = lut::axisSigma(v), l = lut::cellWidth(v);
  std::vector<double> xs(n);
  for (int s = 0; s < n; ++s) xs[s] = lut::axisX(lut::sampleT(s, n));

  LsmRow row;
  row.iterates.assign(p.iterations + 1, std::vector<double>(n));
  for (int s = 0; s < n; ++s) row.iterates[0][s] = lsmDirect(xs[s], sigma, l, m);

  // Kernel K(x_s, i, |j|, |k|): the cell's contribution weight, fixed across iterations. Stored
  // cell-major (the n samples of one cell side by side) so that the iterations below can run
  // several samples' sums in the same loop.
  const int ni = 2 * nc + 1, nj = nc + 1, nk = m + 1;
  const size_t cells = size_t(ni) * nj * nk;
  std::vector<double> kernel(cells * n);
  const int chunk = 8;
  if (p.iterations > 0) {
    parallelFor(n, chunk, threads, [&](int64_t b, int64_t e) {
      for (int64_t s = b; s < e; ++s)
        for (int i = -nc; i <= nc; ++i)
          for (int j = 0; j <= nc; ++j)
            for (int k = 0; k <= m; ++k) {
              const double dx = l * i - xs[s], dy = l * j, dz = l * k;
              const double X2 = std::max(std::sqrt(dx * dx + dy * dy + dz * dz), 0.5 * l);
              kernel[((size_t(i + nc) * nj + j) * nk + k) * n + s] =
                  l * l * l * std::exp(-sigma * X2) / (kFourPi * X2 * X2);
            }
    });
  }

  // Iterations: L_{e+1}(x) = sum_{i,j,k} rho * L_e(X1(i, j)) * K(x, i, j, k). Each sample's sum is
  // one chain of additions in (i, j, k) order; kGroup samples' chains run side by side, each in
  // that same order (the same bits), so that the adder's latency is hidden.
  constexpr int kGroup = 8;
  std::vector<double> source(size_t(ni) * nj);
  for (int e = 0; e < p.iterations; ++e) {
    const std::vector<double>& prev = row.iterates[e];
    for (int i = -nc; i <= nc; ++i)
      for (int j = 0; j <= nc; ++j) {
        const double X1 = l * std::sqrt(static_cast<double>(i * i + j * j));
        source[size_t(i + nc) * nj + j] = p.rho * lut::interpolate(prev.data(), n, lut::coordOfX(X1));
      }
    std::vector<double>& next = row.iterates[e + 1];
    auto sums = [&]<int G>(std::integral_constant<int, G>, int64_t s) {
      double sum[G] = {};
      for (int i = -nc; i <= nc; ++i)
        for (int j = -nc; j <= nc; ++j) {
          const size_t ij = size_t(i + nc) * nj + std::abs(j);
          const double a = source[ij];
          for (int k = -m; k <= m; ++k) {
            const double* K = &kernel[(ij * nk + std::abs(k)) * n + s];
            for (int g = 0; g < G; ++g) sum[g] += a * K[g];
          }
        }
      for (int g = 0; g < G; ++g) next[s + g] = sum[g];
    };
    parallelFor(n, chunk, threads, [&](int64_t b, int64_t end) {
      int64_t s = b;
      for (; s + kGroup <= end; s += kGroup) sums(std::integral_constant<int, kGroup>{}, s);
      for (; s < end; ++s) sums(std::integral_constant<int, 1>{}, s);
    });
  }

  row.total.assign(n, 0.0);
  for (int s = 0; s < n; ++s) {
    double t = 0.0;
    for (int e = 0; e <= p.iterations; ++e) t += row.iterates[e][s];
    row.total[s] = t;
  }
  return row;
}

LsmTable buildLsm(const LsmParams& p, const SigmaSamples& samples, const BuildOptions& options,
                  std::map<double, LsmRow>* keepRows) {
  checkLsmParams(p);
  const int n = p.resolution;
  const int rows = static_cast<int>(samples.indices.size());
  LsmTable table;
  table.params = p;
  table.sigma = samples;
  table.iterates.assign(p.iterations + 1, std::vector<float>(size_t(rows) * n));
  table.total.assign(size_t(rows) * n, 0.0f);
  std::vector<LsmRow> kept(keepRows ? rows : 0);
  auto store = [&](int slot, LsmRow&& row) {
    for (int s = 0; s < n; ++s) {
      table.total[size_t(slot) * n + s] = static_cast<float>(row.total[s]);
      for (int e = 0; e <= p.iterations; ++e)
        table.iterates[e][size_t(slot) * n + s] = static_cast<float>(row.iterates[e][s]);
    }
    if (options.progress) options.progress->advance(1);
    if (keepRows) kept[slot] = std::move(row);
  };
  // Rows in parallel when there are enough of them; otherwise each row uses the threads.
  const bool rowsInParallel = rows >= 2 * options.threads;
  parallelFor(rows, 1, rowsInParallel ? options.threads : 1, [&](int64_t b, int64_t e) {
    for (int64_t slot = b; slot < e; ++slot) {
      const double v = lut::sampleT(samples.indices[slot], n);
      store(static_cast<int>(slot), computeLsmRow(p, v, rowsInParallel ? 1 : options.threads));
    }
  });
  for (int slot = 0; keepRows && slot < rows; ++slot)
    (*keepRows)[lut::sampleT(samples.indices[slot], n)] = std::move(kept[slot]);
  return table;
}

}  // namespace folar
