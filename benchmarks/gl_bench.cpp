// The GLSL port on Mesa llvmpipe beside the CPU path (renderFolar), scenes A and B
// (examples/scenes/bench-a.json, bench-b.json) at 256^2, 512^2 and 1024^2, llvmpipe's
// LP_NUM_THREADS and the CPU's worker threads both 1 and 2.
//   build/benchmarks/folar_gl_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//
// BM_CpuOverGl/<scene>/<size>/<threads>: every iteration renders the frame with the CPU path, the
// port in exact mode (exact filtering, exact raster) and in engine mode (hardware filtering, GL
// raster), alternating, so that this VM's drift affects all three alike. A GL frame is its draw
// calls and glFinish (llvmpipe defers the work until then), without the read-back; a CPU frame is
// renderFolar. Counters: the mean milliseconds of each, the ratios CPU / llvmpipe, and ns per
// fragment (the CPU's fragment count, which the exact mode shades too).
//
// BM_GlFirstFrame/<threads>: a new program set (GLSL compile and link) and its first 256^2 frame
// of scene A, in which llvmpipe JIT-compiles the shader variants: the one-off cost a steady-state
// frame does not pay. Mesa's shader disk cache is disabled (MESA_SHADER_CACHE_DISABLE) so that
// every run measures the cold compile.
//
// llvmpipe reads LP_NUM_THREADS when the EGL display is initialised, so each thread count gets its
// own context (the previous one is terminated first); the benchmarks are registered grouped by
// thread count. The tables are the thesis defaults (raymap 512^2, LSM 256^2, ILSM 256^3,
// sigma = 1's samples), built into or reused from the table cache ($FOLAR_CACHE_DIR, else
// ~/.cache/folar/lut-cache).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "bench_tables.h"
#include "gl_context.h"
#include "gl_renderer.h"
#include "lut_sampling.h"
#include "parallel.h"
#include "pipeline.h"
#include "scene.h"
#include "tables.h"

namespace folar {
namespace {

using Clock = std::chrono::steady_clock;

const TableSet& tables() {
  static const TableSet t = bench::thesisTables();
  return t;
}

// llvmpipe's rasterizer threads of this process (named llvmpipe-N).
int llvmpipeThreads() {
  int n = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    std::getline(comm, name);
    n += name.rfind("llvmpipe-", 0) == 0;
  }
  return n;
}

// The context for one LP_NUM_THREADS value, and the port's two modes on it.
struct GlSetup {
  int threads = 0;
  std::unique_ptr<gl::Renderer> exact, engine;  // destroyed before the context
  std::unique_ptr<gl::GlContext> context;
};
GlSetup& glSetup(int threads) {
  static GlSetup s;
  if (s.threads != threads) {
    s.exact.reset();
    s.engine.reset();
    s.context.reset();
    s.context = std::make_unique<gl::GlContext>(threads);
    const TableSet& t = tables();
    s.exact =
        std::make_unique<gl::Renderer>(t.raymap, t.lsm, t.ilsm, 1.0, gl::Filtering::Exact, gl::Raster::Exact);
    s.engine =
        std::make_unique<gl::Renderer>(t.raymap, t.lsm, t.ilsm, 1.0, gl::Filtering::Hardware, gl::Raster::Gl);
    s.threads = threads;
  }
  return s;
}

Scene benchScene(const char* file, int size) {
  Scene s = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + file);
  s.width = s.height = size;
  return s;
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// The GL context for a thread count, or nullptr with the benchmark marked skipped (no EGL device).
GlSetup* glSetupOrSkip(benchmark::State& state, int threads) {
  try {
    return &glSetup(threads);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    for (auto _ : state) {
    }
    return nullptr;
  }
}

void BM_CpuOverGl(benchmark::State& state, const char* file) {
  const int size = int(state.range(0)), threads = int(state.range(1));
  const Scene scene = benchScene(file, size);
  GlSetup* setup = glSetupOrSkip(state, threads);
  if (!setup) return;
  const RaymapSampler raymap(tables().raymap);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  // One untimed frame of each: llvmpipe's JIT and first-touch costs stay out of the steady state.
  setup->exact->drawMono(scene);
  setup->engine->drawMono(scene);
  RenderStats stats;
  renderFolar(scene, {&raymap, &lsm, &ilsm}, threads, &stats);
  double cpu = 0, exact = 0, engine = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const ImageF image = renderFolar(scene, {&raymap, &lsm, &ilsm}, threads);
    benchmark::DoNotOptimize(image.channels[0].data());
    const auto t1 = Clock::now();
    setup->exact->drawMono(scene);
    const auto t2 = Clock::now();
    setup->engine->drawMono(scene);
    const auto t3 = Clock::now();
    cpu += seconds(t0, t1), exact += seconds(t1, t2), engine += seconds(t2, t3);
  }
  const double n = double(state.iterations()), fragments = double(stats.fragments);
  state.counters["cpu_ms"] = 1e3 * cpu / n;
  state.counters["gl_exact_ms"] = 1e3 * exact / n;
  state.counters["gl_engine_ms"] = 1e3 * engine / n;
  state.counters["cpu_over_gl_exact"] = cpu / exact;
  state.counters["cpu_over_gl_engine"] = cpu / engine;
  state.counters["cpu_ns_per_fragment"] = 1e9 * cpu / n / fragments;
  state.counters["gl_exact_ns_per_fragment"] = 1e9 * exact / n / fragments;
  state.counters["gl_engine_ns_per_fragment"] = 1e9 * engine / n / fragments;
  state.counters["fragments"] = fragments;
  state.counters["lp_threads"] = llvmpipeThreads();
  state.SetItemsProcessed(int64_t(state.iterations()) * stats.fragments);
}

void BM_GlFirstFrame(benchmark::State& state) {
  const int threads = int(state.range(0));
  GlSetup* setup = glSetupOrSkip(state, threads);
  if (!setup) return;
  const Scene scene = benchScene("bench-a.json", 256);
  double compile = 0, first = 0, second = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    gl::Renderer r(tables().raymap, tables().lsm, tables().ilsm, 1.0, gl::Filtering::Exact,
                   gl::Raster::Exact);
    const auto t1 = Clock::now();
    r.drawMono(scene);
    const auto t2 = Clock::now();
    r.drawMono(scene);
    const auto t3 = Clock::now();
    compile += seconds(t0, t1), first += seconds(t1, t2), second += seconds(t2, t3);
  }
  (void)setup;
  const double n = double(state.iterations());
  state.counters["compile_link_upload_ms"] = 1e3 * compile / n;
  state.counters["first_frame_ms"] = 1e3 * first / n;
  state.counters["second_frame_ms"] = 1e3 * second / n;
}

// Grouped by thread count: one context each.
#define FOLAR_GL_CASES(THREADS)                                             \
  BENCHMARK(BM_GlFirstFrame)                                                \
      ->Name("BM_GlFirstFrame/threads:" #THREADS)                           \
      ->Arg(THREADS)                                                        \
      ->Iterations(3)                                                       \
      ->Unit(benchmark::kMillisecond)                                       \
      ->UseRealTime();                                                      \
  BENCHMARK_CAPTURE(BM_CpuOverGl, SceneA_threads_##THREADS, "bench-a.json") \
      ->Args({256, THREADS})                                                \
      ->Args({512, THREADS})                                                \
      ->Args({1024, THREADS})                                               \
      ->Unit(benchmark::kMillisecond)                                       \
      ->UseRealTime();                                                      \
  BENCHMARK_CAPTURE(BM_CpuOverGl, SceneB_threads_##THREADS, "bench-b.json") \
      ->Args({256, THREADS})                                                \
      ->Args({512, THREADS})                                                \
      ->Args({1024, THREADS})                                               \
      ->Unit(benchmark::kMillisecond)                                       \
      ->UseRealTime();
FOLAR_GL_CASES(1)
FOLAR_GL_CASES(2)

}  // namespace
}  // namespace folar

int main(int argc, char** argv) {
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
