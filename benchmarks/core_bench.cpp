// Per-call cost of the core per-fragment stages, scalar reference and 8-lane path side by side.
// Items are evaluations (one point or direction each): items_per_second is evaluations/s and
// time_per_item the time of one evaluation (seconds, shown with an SI prefix: 101n = 101 ns).
//   build/benchmarks/folar_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "density.h"
#include "elementary.h"
#include "icosahedron.h"
#include "lanes.h"
#include "noise.h"

namespace folar {
namespace {

constexpr int kW = 8;
using FL = FloatLanes<kW>;
constexpr int kCount = 4096;  // points per batch, a multiple of the lane width

struct Points {
  std::vector<float> x, y, z;
};

Points makePoints(float lo, float hi, bool unitDirections) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> u(lo, hi);
  Points p;
  for (int i = 0; i < kCount; ++i) {
    Vec3f v{u(rng), u(rng), u(rng)};
    if (unitDirections) v = normalize(v);
    p.x.push_back(v.x), p.y.push_back(v.y), p.z.push_back(v.z);
  }
  return p;
}

void setCounters(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * kCount);
  state.counters["time_per_item"] =
      benchmark::Counter(kCount, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Fn>
void runScalar(benchmark::State& state, const Points& p, Fn fn) {
  for (auto _ : state) {
    float acc = 0;
    for (int i = 0; i < kCount; ++i) acc += fn(Vec3f{p.x[i], p.y[i], p.z[i]});
    benchmark::DoNotOptimize(acc);
  }
  setCounters(state);
}

template <class Fn>
void runLanes(benchmark::State& state, const Points& p, Fn fn) {
  for (auto _ : state) {
    FL acc(0.0f);
    for (int i = 0; i < kCount; i += kW)
      acc = acc + fn(Vec3T<FL>{FL::load(&p.x[i]), FL::load(&p.y[i]), FL::load(&p.z[i])});
    benchmark::DoNotOptimize(acc);
  }
  setCounters(state);
}

const Points& noisePoints() {
  static const Points p = makePoints(-50, 50, false);
  return p;
}
const Points& unitBallPoints() {
  static const Points p = makePoints(-0.57f, 0.57f, false);  // inside the unit sphere
  return p;
}
const Points& directions() {
  static const Points p = makePoints(-1, 1, true);
  return p;
}

void BM_Snoise_Scalar(benchmark::State& s) {
  runScalar(s, noisePoints(), [](const Vec3f& v) { return snoise(v); });
}
void BM_Snoise_Lanes8(benchmark::State& s) {
  runLanes(s, noisePoints(), [](const Vec3T<FL>& v) { return snoise(v); });
}

const FogParams kFog{};
void BM_Density_Scalar(benchmark::State& s) {
  runScalar(s, unitBallPoints(), [](const Vec3f& v) { return density(kFog, v); });
}
void BM_Density_Lanes8(benchmark::State& s) {
  runLanes(s, unitBallPoints(), [](const Vec3T<FL>& v) { return density(kFog, v); });
}

void BM_FacetTrace_Scalar(benchmark::State& s) {
  runScalar(s, directions(), [](const Vec3f& d) { return static_cast<float>(traceFacet(d)); });
}
void BM_FacetTrace_Lanes8(benchmark::State& s) {
  runLanes(s, directions(), [](const Vec3T<FL>& d) { return toFloat(traceFacet(d)); });
}

void BM_FacetWeights_Scalar(benchmark::State& s) {
  runScalar(s, directions(), [](const Vec3f& d) {
    const auto w = facetWeights(-d, facetSlots<float>(traceFacet(d)));
    return w[0] + w[1] + w[2] + w[3];
  });
}
void BM_FacetWeights_Lanes8(benchmark::State& s) {
  runLanes(s, directions(), [](const Vec3T<FL>& d) {
    const auto w = facetWeights(-d, facetSlots<FL>(traceFacet(d)));
    return w[0] + w[1] + w[2] + w[3];
  });
}

void BM_Exp_Scalar(benchmark::State& s) {
  runScalar(s, noisePoints(), [](const Vec3f& v) { return expLane(v.x); });
}
void BM_Exp_Lanes8(benchmark::State& s) {
  runLanes(s, noisePoints(), [](const Vec3T<FL>& v) { return expLane(v.x); });
}
void BM_Log_Scalar(benchmark::State& s) {
  runScalar(s, noisePoints(), [](const Vec3f& v) { return logLane(absLane(v.x)); });
}
void BM_Log_Lanes8(benchmark::State& s) {
  runLanes(s, noisePoints(), [](const Vec3T<FL>& v) { return logLane(absLane(v.x)); });
}

BENCHMARK(BM_Snoise_Scalar);
BENCHMARK(BM_Snoise_Lanes8);
BENCHMARK(BM_Density_Scalar);
BENCHMARK(BM_Density_Lanes8);
BENCHMARK(BM_FacetTrace_Scalar);
BENCHMARK(BM_FacetTrace_Lanes8);
BENCHMARK(BM_FacetWeights_Scalar);
BENCHMARK(BM_FacetWeights_Lanes8);
BENCHMARK(BM_Exp_Scalar);
BENCHMARK(BM_Exp_Lanes8);
BENCHMARK(BM_Log_Scalar);
BENCHMARK(BM_Log_Lanes8);

}  // namespace
}  // namespace folar

BENCHMARK_MAIN();
