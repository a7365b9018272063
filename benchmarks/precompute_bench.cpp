// Wall time to build the lookup tables on all cores (in memory; `folar precompute` adds the
// OpenEXR writes, reported separately in RESULTS.md).
//   build/benchmarks/folar_precompute_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <map>

#include "ilsm.h"
#include "lsm.h"
#include "parallel.h"
#include "raymap.h"

namespace folar {
namespace {

// The thesis's default set (or one density's), as ensureTables builds it.
void buildSet(const std::vector<double>& sigmas) {
  const int threads = defaultThreadCount();
  const RaymapParams raymap;
  const LsmParams lsm;
  IlsmParams ilsm;
  ilsm.lsm = lsm;
  benchmark::DoNotOptimize(buildRaymap(raymap, {threads, nullptr}));
  std::map<double, LsmRow> rows;
  benchmark::DoNotOptimize(buildLsm(lsm, sigmaSamplesFor(sigmas, lsm.resolution), {threads, nullptr}, &rows));
  benchmark::DoNotOptimize(
      buildIlsm(ilsm, sigmaSamplesFor(sigmas, ilsm.resolution), {threads, nullptr}, &rows));
}

void BM_Precompute_FullDefaultSet(benchmark::State& state) {
  for (auto _ : state) buildSet({});
}
void BM_Precompute_OneDensitySet(benchmark::State& state) {
  for (auto _ : state) buildSet({1.0});
}
void BM_Precompute_Raymap512(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(buildRaymap(RaymapParams{}, {defaultThreadCount(), nullptr}));
  state.SetItemsProcessed(state.iterations() * 12 * 512 * 512);
}
void BM_Precompute_LsmRow256(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(computeLsmRow(LsmParams{}, 0.5, defaultThreadCount()));
}

BENCHMARK(BM_Precompute_FullDefaultSet)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Precompute_OneDensitySet)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Precompute_Raymap512)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Precompute_LsmRow256)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace folar

BENCHMARK_MAIN();
