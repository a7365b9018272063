// FOLAR fragment stages and whole frames. Items are fragments: items_per_second is fragments/s,
// time_per_item the time of one fragment (SI prefix: 120n = 120 ns).
//   build/benchmarks/folar_raster_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Stereo against two mono frames:
//   build/benchmarks/folar_raster_bench --benchmark_filter='Stereo|TwoMono' --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// The tables are the thesis defaults (raymap 512, LSM and ILSM 256, whatever a scene file says),
// built into (or reused from) $FOLAR_CACHE_DIR or the default cache (~/.cache/folar/lut-cache).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "bench_tables.h"
#include "coloring.h"
#include "folar_shader.h"
#include "lut_sampling.h"
#include "parallel.h"
#include "pipeline.h"
#include "raymarch.h"
#include "scene.h"
#include "tables.h"

namespace folar {
namespace {

constexpr int kW = 8;
using FL = FloatLanes<kW>;
constexpr int kCount = 4096;

struct World : bench::ThesisFolar {
  std::vector<Vec3f> eyes, fragments;
  World() {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(-0.9f, 0.9f);
    const Vec3f eye{0.0f, 1.472f, 0.910f};
    for (int i = 0; i < kCount; ++i) {
      eyes.push_back(eye);
      fragments.push_back({u(rng), u(rng) * 0.5f, u(rng)});
    }
  }
};
const World& world() {
  static const World w;
  return w;
}

void setCounters(benchmark::State& state, int64_t perIteration) {
  state.SetItemsProcessed(state.iterations() * perIteration);
  state.counters["time_per_item"] = benchmark::Counter(
      double(perIteration), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

Vec3T<FL> lanesOf(const std::vector<Vec3f>& v, int i) {
  float x[kW], y[kW], z[kW];
  for (int k = 0; k < kW; ++k) x[k] = v[i + k].x, y[k] = v[i + k].y, z[k] = v[i + k].z;
  return {FL::load(x), FL::load(y), FL::load(z)};
}

// A stage over all fragments, scalar (Lanes = false) or 8 lanes; fn(eye, fragment) -> value.
template <bool Lanes, class Fn>
void runStage(benchmark::State& state, Fn fn) {
  const World& w = world();
  for (auto _ : state) {
    if constexpr (Lanes) {
      FL acc(0.0f);
      for (int i = 0; i < kCount; i += kW) acc = acc + fn(lanesOf(w.eyes, i), lanesOf(w.fragments, i));
      benchmark::DoNotOptimize(acc);
    } else {
      float acc = 0;
      for (int i = 0; i < kCount; ++i) acc += fn(w.eyes[i], w.fragments[i]);
      benchmark::DoNotOptimize(acc);
    }
  }
  setCounters(state, kCount);
}

#define FOLAR_STAGE_BENCH(NAME, BODY)                                   \
  void BM_##NAME##_Scalar(benchmark::State& s) {                        \
    runStage<false>(s, [](const auto& eye, const auto& frag) { BODY }); \
  }                                                                     \
  void BM_##NAME##_Lanes8(benchmark::State& s) {                        \
    runStage<true>(s, [](const auto& eye, const auto& frag) { BODY });  \
  }                                                                     \
  BENCHMARK(BM_##NAME##_Scalar);                                        \
  BENCHMARK(BM_##NAME##_Lanes8);

template <class V>
using FOf = std::remove_cvref_t<decltype(std::declval<V>().x)>;

FOLAR_STAGE_BENCH(Stage_FacetTracing, {
  using F = FOf<decltype(eye)>;
  return F(toFloat(traceFacet(rayOffset(eye, frag, std::remove_cvref_t<decltype(eye)>(Vec3f{0, 0, 0})).d)));
})
FOLAR_STAGE_BENCH(Stage_TableSampling, {
  using F = FOf<decltype(eye)>;
  return world().raymap.sample<F>(IntOf<F>(3), frag.x, frag.y).tau;
})
FOLAR_STAGE_BENCH(Stage_FacetInterpolation, {
  using F = FOf<decltype(eye)>;
  return sampleFacets(world().raymap,
                      rayOffset(eye, frag, std::remove_cvref_t<decltype(eye)>(Vec3f{0, 0, 0})), F(1.0f))
      .tau;
})
FOLAR_STAGE_BENCH(Stage_LaserRange, {
  using F = FOf<decltype(eye)>;
  const auto ray = rayOffset(eye, frag, std::remove_cvref_t<decltype(eye)>(Vec3f{0, 0, 0}));
  const LaserRay<F> lr = laserRay(world().scene.laser, frag, ray.d);
  const RayRange<F> range = clipToHalfLine(chordRange(F(0.5f), length(eye - frag), F(INFINITY)), lr);
  return laserDistance(lr) + nearestLitOffset(range, lr);
})
FOLAR_STAGE_BENCH(Stage_IntegratedTableSampling, {
  using F = FOf<decltype(eye)>;
  return world().ilsm.integrated(absLane(frag.x) + F(0.01f), frag.y);
})
FOLAR_STAGE_BENCH(Stage_Density, {
  (void)eye;
  return density(world().scene.fog, frag);
})
FOLAR_STAGE_BENCH(Stage_Coloring, {
  using F = FOf<decltype(eye)>;
  return realisticColor(RealisticParams{}, absLane(frag.x), absLane(frag.y) * F(100.0f)).a;
})
FOLAR_STAGE_BENCH(Fragment_Complete, {
  using F = FOf<decltype(eye)>;
  return folarFragment(world().scene, eye, frag, std::remove_cvref_t<decltype(eye)>(Vec3f{0, 0, 0}), F(1.0f),
                       F(INFINITY))
      .L;
})

// The complete fragment against one density (fBm) evaluation, timed in the same run.
void BM_Fragment_RatioToDensity(benchmark::State& state) {
  const World& w = world();
  double densitySeconds = 0, fragmentSeconds = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    float a = 0;
    for (int i = 0; i < kCount; ++i) a += density(w.scene.fog, w.fragments[i]);
    auto t1 = std::chrono::steady_clock::now();
    float b = 0;
    for (int i = 0; i < kCount; ++i)
      b += folarFragment(w.scene, w.eyes[i], w.fragments[i], Vec3f{0, 0, 0}, 1.0f, INFINITY).L;
    auto t2 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(a + b);
    densitySeconds += std::chrono::duration<double>(t1 - t0).count();
    fragmentSeconds += std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["fragment_over_density"] = fragmentSeconds / densitySeconds;
}
BENCHMARK(BM_Fragment_RatioToDensity);

// Whole frames: scene A (one particle filling the view) and B (10 particles at one place).
void BM_Frame(benchmark::State& state, const char* scenePath) {
  const World& w = world();
  Scene scene = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + scenePath);
  scene.width = scene.height = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  RenderStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(renderFolar(scene, w.frame(), threads, &stats));
  setCounters(state, stats.fragments);
  state.counters["fragments"] = double(stats.fragments);
}
BENCHMARK_CAPTURE(BM_Frame, SceneA, "bench-a.json")
    ->Args({128, 2})
    ->Args({256, 2})
    ->Args({512, 1})
    ->Args({512, 2})
    ->Args({1024, 1})
    ->Args({1024, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, SceneB, "bench-b.json")
    ->Args({64, 2})
    ->Args({128, 2})
    ->Args({512, 1})
    ->Args({512, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The ray-march baseline (step 0.01) on the same scenes, sizes and threads; items are density samples.
void BM_RaymarchFrame(benchmark::State& state, const char* scenePath) {
  const World& w = world();
  Scene scene = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + scenePath);
  scene.width = scene.height = static_cast<int>(state.range(0));
  RaymarchStats stats;
  for (auto _ : state)
    benchmark::DoNotOptimize(renderRaymarch(scene, w.lsm, {}, static_cast<int>(state.range(1)), &stats));
  setCounters(state, stats.samples);
}
BENCHMARK_CAPTURE(BM_RaymarchFrame, SceneA, "bench-a.json")
    ->Args({128, 1})
    ->Args({128, 2})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RaymarchFrame, SceneB, "bench-b.json")
    ->Args({64, 2})
    ->Args({128, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The classic particle fog on the same scenes and sizes (items: fragments), for the cost of a
// FOLAR fragment against the card it replaces.
void BM_ParticleFrame(benchmark::State& state, const char* scenePath) {
  const World& w = world();
  Scene scene = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + scenePath);
  scene.width = scene.height = static_cast<int>(state.range(0));
  RenderStats stats;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        renderParticleViews(scene, {monoView(scene)}, w.lsm, static_cast<int>(state.range(1)), &stats));
  setCounters(state, stats.fragments);
}
BENCHMARK_CAPTURE(BM_ParticleFrame, SceneA, "bench-a.json")
    ->Args({512, 1})
    ->Args({512, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ParticleFrame, SceneB, "bench-b.json")
    ->Args({512, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// FOLAR and the classic fog alternating in every iteration (same fragments), so this VM's drift
// affects both alike: the ratio is FOLAR's cost per fragment over the card's.
void BM_FolarOverParticle(benchmark::State& state, const char* scenePath) {
  const World& w = world();
  Scene scene = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + scenePath);
  scene.width = scene.height = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  double folar = 0, particle = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderFolar(scene, w.frame(), threads));
    auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderParticleViews(scene, {monoView(scene)}, w.lsm, threads));
    auto t2 = std::chrono::steady_clock::now();
    folar += std::chrono::duration<double>(t1 - t0).count();
    particle += std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["folar_ms"] = 1e3 * folar / state.iterations();
  state.counters["particle_ms"] = 1e3 * particle / state.iterations();
  state.counters["folar_over_particle"] = folar / particle;
}
BENCHMARK_CAPTURE(BM_FolarOverParticle, SceneA, "bench-a.json")
    ->Args({512, 1})
    ->Args({512, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FolarOverParticle, SceneB, "bench-b.json")
    ->Args({512, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// FOLAR's plus variant against its thesis variant, whole frames alternating in every iteration
// (which goes first alternates too), so this VM's drift affects both alike.
void BM_PlusFrameOverThesis(benchmark::State& state, const char* scenePath) {
  const World& w = world();
  Scene thesis = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + scenePath);
  thesis.width = thesis.height = static_cast<int>(state.range(0));
  Scene plus = thesis;
  plus.folar.variant = FolarVariant::Plus;
  const int threads = static_cast<int>(state.range(1));
  double thesisSeconds = 0, plusSeconds = 0;
  auto time = [&](const Scene& scene) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderFolar(scene, w.frame(), threads));
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  int64_t i = 0;
  for (auto _ : state) {
    if (i++ % 2) {
      thesisSeconds += time(thesis);
      plusSeconds += time(plus);
    } else {
      plusSeconds += time(plus);
      thesisSeconds += time(thesis);
    }
  }
  state.counters["thesis_ms"] = 1e3 * thesisSeconds / state.iterations();
  state.counters["plus_ms"] = 1e3 * plusSeconds / state.iterations();
  state.counters["plus_over_thesis"] = plusSeconds / thesisSeconds;
}
BENCHMARK_CAPTURE(BM_PlusFrameOverThesis, SceneA, "bench-a.json")
    ->Args({512, 1})
    ->Args({512, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PlusFrameOverThesis, SceneB, "bench-b.json")
    ->Args({512, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Stereo: the two eyes (ipd 0.064, the camera's frustum and resolution per eye) rendered as one
// job (the tiles or rows of both eyes shared among the workers) against the same two eyes as two
// separate frames. Args: per-eye size, threads, method (0 FOLAR, 1 ray-march).
struct StereoCase {
  Scene scene;
  std::array<View, 2> eyes;
  bool raymarch;  // else FOLAR
  int threads;
};
// The views rendered in one job by the case's method; returns the fragments or density samples.
int64_t renderJob(const StereoCase& c, const std::vector<View>& views) {
  const World& w = world();
  if (c.raymarch) {
    RaymarchStats stats;
    benchmark::DoNotOptimize(
        renderRaymarchViews(c.scene, views, w.lsm, RaymarchSettings{}, c.threads, &stats));
    return stats.samples;
  }
  RenderStats stats;
  benchmark::DoNotOptimize(renderFolarViews(c.scene, views, w.frame(), c.threads, &stats));
  return stats.fragments;
}
StereoCase stereoCase(const benchmark::State& state, const char* scenePath) {
  world();  // load the tables before any timing
  StereoCase c;
  c.scene = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + scenePath);
  c.scene.width = c.scene.height = static_cast<int>(state.range(0));
  c.scene.stereo = StereoParams{};
  c.eyes = stereoViews(c.scene);
  c.threads = static_cast<int>(state.range(1));
  c.raymarch = state.range(2) != 0;
  return c;
}
int64_t renderStereoJob(const StereoCase& c) { return renderJob(c, {c.eyes[0], c.eyes[1]}); }
int64_t renderTwoMonoFrames(const StereoCase& c) {
  return renderJob(c, {c.eyes[0]}) + renderJob(c, {c.eyes[1]});
}
void BM_StereoFrame(benchmark::State& state, const char* scenePath) {
  const StereoCase c = stereoCase(state, scenePath);
  int64_t work = 0;
  for (auto _ : state) work = renderStereoJob(c);
  setCounters(state, work);
}
void BM_TwoMonoFrames(benchmark::State& state, const char* scenePath) {
  const StereoCase c = stereoCase(state, scenePath);
  int64_t work = 0;
  for (auto _ : state) work = renderTwoMonoFrames(c);
  setCounters(state, work);
}
// Both in every iteration, alternating, so drift of this VM affects both alike.
void BM_StereoOverTwoMono(benchmark::State& state, const char* scenePath) {
  const StereoCase c = stereoCase(state, scenePath);
  double stereo = 0, mono = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    renderStereoJob(c);
    auto t1 = std::chrono::steady_clock::now();
    renderTwoMonoFrames(c);
    auto t2 = std::chrono::steady_clock::now();
    stereo += std::chrono::duration<double>(t1 - t0).count();
    mono += std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["stereo_ms"] = 1e3 * stereo / state.iterations();
  state.counters["two_mono_ms"] = 1e3 * mono / state.iterations();
  state.counters["stereo_over_two_mono"] = stereo / mono;
}
#define FOLAR_STEREO_BENCH(FN)                  \
  BENCHMARK_CAPTURE(FN, SceneA, "bench-a.json") \
      ->Args({512, 1, 0})                       \
      ->Args({512, 2, 0})                       \
      ->Args({128, 2, 1})                       \
      ->Unit(benchmark::kMillisecond)           \
      ->UseRealTime();                          \
  BENCHMARK_CAPTURE(FN, SceneB, "bench-b.json") \
      ->Args({512, 2, 0})                       \
      ->Args({64, 2, 1})                        \
      ->Unit(benchmark::kMillisecond)           \
      ->UseRealTime();
FOLAR_STEREO_BENCH(BM_StereoFrame)
FOLAR_STEREO_BENCH(BM_TwoMonoFrames)
FOLAR_STEREO_BENCH(BM_StereoOverTwoMono)

}  // namespace
}  // namespace folar

namespace folar {
namespace {

// Particle count against cost per fragment: N particles spread over scene B's view (random
// centres at depth 1.5-4 inside the frustum, sizes chosen so the frame holds about as many
// fragments as scene B's 10 per pixel), against scene B itself, alternating in every iteration.
// Binning makes a tile look only at the triangles that can touch it, so the ratio should stay
// near 1 as N grows; args: particles, size, threads.
Scene spreadScene(const Scene& base, int count, int size) {
  Scene s = base;
  s.width = s.height = size;
  s.particles.clear();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1), depthOf(1.5, 4.0);
  const double halfTan = std::tan(s.fovYDeg * std::numbers::pi / 360.0);
  // Side in pixels so that count * side^2 = 10 * size^2.
  const double sidePixels = size * std::sqrt(10.0 / count);
  const Vec3d eye(s.camera.position), forward(s.camera.forward), right(s.camera.right), up(s.camera.up);
  for (int i = 0; i < count; ++i) {
    const double depth = depthOf(rng);
    const double extent = depth * halfTan;  // half the view's width at this depth
    const double worldSide = sidePixels / size * 2 * extent;
    const Vec3d c = eye + forward * depth + right * (u(rng) * extent) + up * (u(rng) * extent);
    s.particles.push_back(Particle{Vec3f(c), float(worldSide)});
  }
  return s;
}

void BM_ParticleCountOverSceneB(benchmark::State& state) {
  const World& w = world();
  const int count = static_cast<int>(state.range(0)), size = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  Scene sceneB = loadScene(std::string(FOLAR_SCENES_DIR) + "/bench-b.json");
  sceneB.width = sceneB.height = size;
  const Scene spread = spreadScene(sceneB, count, size);
  double spreadSeconds = 0, bSeconds = 0;
  RenderStats spreadStats, bStats;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderFolar(spread, w.frame(), threads, &spreadStats));
    auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderFolar(sceneB, w.frame(), threads, &bStats));
    auto t2 = std::chrono::steady_clock::now();
    spreadSeconds += std::chrono::duration<double>(t1 - t0).count();
    bSeconds += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = double(state.iterations());
  const double spreadNs = 1e9 * spreadSeconds / n / double(spreadStats.fragments);
  const double bNs = 1e9 * bSeconds / n / double(bStats.fragments);
  state.counters["fragments"] = double(spreadStats.fragments);
  state.counters["ns_per_fragment"] = spreadNs;
  state.counters["sceneB_ns_per_fragment"] = bNs;
  state.counters["over_sceneB"] = spreadNs / bNs;
}
BENCHMARK(BM_ParticleCountOverSceneB)
    ->Args({10, 512, 2})
    ->Args({100, 512, 2})
    ->Args({1000, 512, 2})
    ->Args({10000, 512, 2})
    ->Args({100000, 512, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace folar

BENCHMARK_MAIN();
