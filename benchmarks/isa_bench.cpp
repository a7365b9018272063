// Per-instruction-set cost of the per-fragment stages through the dispatched kernels
// (core/kernels.h, raster/shade.h): BM_<stage>/<isa>, isa = scalar, sse4, avx2, avx512 (a set
// the CPU lacks is left out, said on stderr). Counter time_per_fragment = CPU time per evaluated
// point / fragment (kIsRate | kInvert; printed with its SI prefix, 61.7ns).
//   build/benchmarks/folar_isa_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// Fragments: 4096 fixed random fragments of a Group-1 view of the unit particle (as
// raster_bench's stage benchmarks: random table reads, mostly cache misses), and "Tile": the
// 64 x 64 fragments a rasterizer shades together at the centre of a 512^2 Group-1 frame
// (coherent reads). Thesis-default tables from the table cache ($FOLAR_CACHE_DIR, else
// ~/.cache/folar/lut-cache). A table of medians with min and max over the repetitions:
// benchmarks/isa_table.py (benchmarks/RESULTS.md). FOLAR's plus variant against the thesis variant,
// alternately in one run:
//   build/benchmarks/folar_isa_bench --benchmark_filter='PlusOverThesis|FolarPlus|FolarFragment'
//       --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true --benchmark_format=json >
//       plus.json
#include <benchmark/benchmark.h>

#include <chrono>
#include <iostream>
#include <random>
#include <stdexcept>
#include <thread>

#include "bench_tables.h"
#include "isa.h"
#include "kernels.h"
#include "parallel.h"
#include "pipeline.h"
#include "shade.h"
#include "tables.h"

namespace folar {
namespace {

constexpr int kCount = 4096;

struct Points {
  std::vector<float> x, y, z;
};
Points makePoints(float lo, float hi, bool unit, float yScale = 1.0f) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> u(lo, hi);
  Points p;
  for (int i = 0; i < kCount; ++i) {
    Vec3f v{u(rng), u(rng) * yScale, u(rng)};
    if (unit) v = normalize(v);
    p.x.push_back(v.x), p.y.push_back(v.y), p.z.push_back(v.z);
  }
  return p;
}

struct World : bench::ThesisFolar {
  FolarScene plusScene;  // scene (the thesis variant) with the plus variant's setting
  ParticleScene particles;
  Vec3f eye{0.0f, 1.472f, 0.910f};
  Points fragments, tile, noise, ball, directions;
  std::vector<float> bg, ax, mu, tau, L;
  std::vector<int32_t> group;
  World() {
    plusScene = scene;
    plusScene.settings.variant = FolarVariant::Plus;
    particles.sigma = 1.0f;
    particles.laser = scene.laser;
    particles.lsm = &lsm;
    // The fragments of raster_bench's stage benchmarks: x, z in (-0.9, 0.9), y in (-0.45, 0.45).
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(-0.9f, 0.9f);
    for (int i = 0; i < kCount; ++i) {
      const float x = u(rng), y = u(rng) * 0.5f, z = u(rng);
      fragments.x.push_back(x), fragments.y.push_back(y), fragments.z.push_back(z);
    }
    // A 64 x 64 tile at the centre of a 512^2 Group-1 frame of the same particle: the fragments
    // a rasterizer shades together, with coherent table reads.
    {
      Scene sc;
      sc.width = sc.height = 512;
      sc.camera = makeCameraBasis({0, 1.472, 0.910}, {0, -0.851, -0.526}, {0, -0.526, -0.851});
      const Projection proj = makeProjection(sc);
      for (const SetupTriangle& t : billboardTriangles(Particle{{0, 0, 0}, 2.0f}, proj, sc.nearPlane))
        for (int py = 224; py < 288; ++py)
          for (int px = 224; px < 288; ++px) {
            const Coverage c = coverage(t, px, py);
            if (!c.covered) continue;
            const Vec3d p = interpolateWorld(t, c);
            tile.x.push_back(float(p.x)), tile.y.push_back(float(p.y)), tile.z.push_back(float(p.z));
          }
      if (tile.x.size() != size_t(kCount)) throw std::runtime_error("tile is not 64 x 64 fragments");
    }
    noise = makePoints(-50, 50, false);
    ball = makePoints(-0.57f, 0.57f, false);
    directions = makePoints(-1, 1, true);
    bg.assign(kCount, INFINITY);
    std::mt19937 r2(5);
    std::uniform_real_distribution<float> v(-1.0f, 1.0f);
    for (int i = 0; i < kCount; ++i) {
      group.push_back(static_cast<int32_t>(r2() % kGroupCount));
      ax.push_back(std::exp(v(r2) * 3.0f));
      mu.push_back(v(r2) * 2.0f);
      tau.push_back(std::fabs(v(r2)) * 3.0f);
      L.push_back(std::fabs(v(r2)) * 40.0f);
    }
  }
};
const World& world() {
  static const World w;
  return w;
}

void setCounters(benchmark::State& state, int64_t perIteration) {
  state.SetItemsProcessed(state.iterations() * perIteration);
  state.counters["time_per_fragment"] = benchmark::Counter(
      double(perIteration), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Body>
void run(benchmark::State& state, Body body) {
  world();
  for (auto _ : state) body();
  setCounters(state, kCount);
}

std::vector<float>& scratch(int which) {
  static thread_local std::vector<float> s[8];
  if (s[which].size() < size_t(4 * kCount)) s[which].resize(4 * kCount);
  return s[which];
}

void registerIsa(Isa isa) {
  const std::string suffix = std::string("/") + isaName(isa);
  const CoreKernels& k = coreKernels(isa);
  const ShadeKernels& sk = shadeKernels(isa);
  auto reg = [&](const std::string& name, auto body) {
    benchmark::RegisterBenchmark(("BM_" + name + suffix).c_str(),
                                 [body](benchmark::State& st) { run(st, body); });
  };
  reg("Noise", [&k] {
    const World& w = world();
    k.snoise(kCount, w.noise.x.data(), w.noise.y.data(), w.noise.z.data(), scratch(0).data());
    benchmark::ClobberMemory();
  });
  reg("Fbm", [&k] {
    const World& w = world();
    k.fbm(kCount, w.fragments.x.data(), w.fragments.y.data(), w.fragments.z.data(), scratch(0).data());
    benchmark::ClobberMemory();
  });
  for (NoiseForm form :
       {NoiseForm::Table, NoiseForm::Arithmetic, NoiseForm::Gradient49, NoiseForm::TableGradient49}) {
    static const char* names[] = {"Table", "Arithmetic", "Gradient49", "TableGradient49"};
    reg(std::string("FbmForm") + names[static_cast<int>(form)], [&k, form] {
      const World& w = world();
      k.fbmAs(form, kCount, w.fragments.x.data(), w.fragments.y.data(), w.fragments.z.data(),
              scratch(0).data());
      benchmark::ClobberMemory();
    });
  }
  reg("Density", [&k] {
    const World& w = world();
    k.density(w.scene.fog, kCount, w.fragments.x.data(), w.fragments.y.data(), w.fragments.z.data(),
              scratch(0).data());
    benchmark::ClobberMemory();
  });
  reg("FacetTracing", [&k] {
    const World& w = world();
    static thread_local std::vector<int32_t> facet(kCount);
    k.facets(kCount, w.directions.x.data(), w.directions.y.data(), w.directions.z.data(), facet.data(),
             scratch(0).data());
    benchmark::ClobberMemory();
  });
  reg("RaymapSample", [&k] {
    const World& w = world();
    k.raymapSample(w.raymap, kCount, w.group.data(), w.fragments.x.data(), w.fragments.y.data(),
                   scratch(0).data(), scratch(1).data());
    benchmark::ClobberMemory();
  });
  reg("FacetSample", [&sk] {
    const World& w = world();
    sk.facetSample(w.raymap, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, w.fragments.x.data(), w.fragments.y.data(),
                   w.fragments.z.data(), scratch(0).data(), scratch(1).data());
    benchmark::ClobberMemory();
  });
  reg("IlsmSample", [&k] {
    const World& w = world();
    k.ilsmIntegrated(w.ilsm, kCount, w.ax.data(), w.mu.data(), scratch(0).data());
    benchmark::ClobberMemory();
  });
  reg("Coloring", [&sk] {
    const World& w = world();
    sk.realistic(RealisticParams{}, kCount, w.tau.data(), w.L.data(), scratch(0).data(), scratch(1).data(),
                 scratch(2).data(), scratch(3).data());
    benchmark::ClobberMemory();
  });
  reg("FolarFragment", [&sk] {
    const World& w = world();
    sk.folar(w.scene, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, w.fragments.x.data(), w.fragments.y.data(),
             w.fragments.z.data(), w.bg.data(), scratch(0).data(), scratch(1).data());
    benchmark::ClobberMemory();
  });
  reg("FolarFragmentTile", [&sk] {
    const World& w = world();
    sk.folar(w.scene, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, w.tile.x.data(), w.tile.y.data(), w.tile.z.data(),
             w.bg.data(), scratch(0).data(), scratch(1).data());
    benchmark::ClobberMemory();
  });
  reg("FacetSampleTile", [&sk] {
    const World& w = world();
    sk.facetSample(w.raymap, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, w.tile.x.data(), w.tile.y.data(),
                   w.tile.z.data(), scratch(0).data(), scratch(1).data());
    benchmark::ClobberMemory();
  });
  reg("LaserStagesTile", [&sk] {
    const World& w = world();
    sk.laserStages(w.scene, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, w.tile.x.data(), w.tile.y.data(),
                   w.tile.z.data(), w.bg.data(), scratch(0).data(), scratch(1).data());
    benchmark::ClobberMemory();
  });
  reg("DensityTile", [&k] {
    const World& w = world();
    k.density(w.scene.fog, kCount, w.tile.x.data(), w.tile.y.data(), w.tile.z.data(), scratch(0).data());
    benchmark::ClobberMemory();
  });
  reg("ParticleFragment", [&sk] {
    const World& w = world();
    sk.particle(w.particles, Vec3f{0, 0, 0}, 1.0f, Vec3f{1, 0, 0}, Vec3f{0, 0.526f, -0.851f}, kCount,
                w.fragments.x.data(), w.fragments.y.data(), w.fragments.z.data(), scratch(0).data(),
                scratch(1).data());
    benchmark::ClobberMemory();
  });
  // The complete fragment over one density evaluation at the same points, alternating in every
  // iteration (so this VM's drift affects both alike): random fragments, and the tile.
  for (bool tile : {false, true}) {
    benchmark::RegisterBenchmark(
        ("BM_FragmentOverDensity" + std::string(tile ? "Tile" : "") + suffix).c_str(),
        [&k, &sk, tile](benchmark::State& st) {
          const World& w = world();
          const Points& p = tile ? w.tile : w.fragments;
          double dens = 0, frag = 0;
          for (auto _ : st) {
            const auto t0 = std::chrono::steady_clock::now();
            k.density(w.scene.fog, kCount, p.x.data(), p.y.data(), p.z.data(), scratch(0).data());
            const auto t1 = std::chrono::steady_clock::now();
            sk.folar(w.scene, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, p.x.data(), p.y.data(), p.z.data(),
                     w.bg.data(), scratch(1).data(), scratch(2).data());
            const auto t2 = std::chrono::steady_clock::now();
            benchmark::ClobberMemory();
            dens += std::chrono::duration<double>(t1 - t0).count();
            frag += std::chrono::duration<double>(t2 - t1).count();
          }
          st.counters["density_ns"] = 1e9 * dens / (double(st.iterations()) * kCount);
          st.counters["fragment_ns"] = 1e9 * frag / (double(st.iterations()) * kCount);
          st.counters["fragment_over_density"] = frag / dens;
        });
  }
  reg("FolarPlusFragment", [&sk] {
    const World& w = world();
    sk.folar(w.plusScene, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, w.fragments.x.data(), w.fragments.y.data(),
             w.fragments.z.data(), w.bg.data(), scratch(0).data(), scratch(1).data());
    benchmark::ClobberMemory();
  });
  reg("FolarPlusFragmentTile", [&sk] {
    const World& w = world();
    sk.folar(w.plusScene, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, w.tile.x.data(), w.tile.y.data(),
             w.tile.z.data(), w.bg.data(), scratch(0).data(), scratch(1).data());
    benchmark::ClobberMemory();
  });
  // The plus variant's complete fragment over the thesis variant's at the same fragments, timed
  // alternately in every iteration (which goes first alternates too): random fragments and the tile.
  for (bool tile : {false, true}) {
    benchmark::RegisterBenchmark(
        ("BM_PlusOverThesis" + std::string(tile ? "Tile" : "") + suffix).c_str(),
        [&sk, tile](benchmark::State& st) {
          const World& w = world();
          const Points& p = tile ? w.tile : w.fragments;
          double thesis = 0, plus = 0;
          int64_t i = 0;
          auto time = [&](const FolarScene& scene, int out) {
            const auto t0 = std::chrono::steady_clock::now();
            sk.folar(scene, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, p.x.data(), p.y.data(), p.z.data(),
                     w.bg.data(), scratch(out).data(), scratch(out + 1).data());
            benchmark::ClobberMemory();
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          };
          for (auto _ : st) {
            if (i++ % 2) {
              thesis += time(w.scene, 0);
              plus += time(w.plusScene, 2);
            } else {
              plus += time(w.plusScene, 2);
              thesis += time(w.scene, 0);
            }
          }
          st.counters["thesis_ns"] = 1e9 * thesis / (double(st.iterations()) * kCount);
          st.counters["plus_ns"] = 1e9 * plus / (double(st.iterations()) * kCount);
          st.counters["plus_over_thesis"] = plus / thesis;
        });
  }
  // The complete fragment on 2 threads (each shading its half of 16 x 4096 tile fragments), wall time.
  benchmark::RegisterBenchmark(("BM_FolarFragmentTile2Threads" + suffix).c_str(), [&sk](
                                                                                      benchmark::State& st) {
    const World& w = world();
    constexpr int kRepeat = 16;
    for (auto _ : st) {
      parallelFor(2 * kRepeat, 1, 2, [&](int64_t b, int64_t e) {
        for (int64_t j = b; j < e; ++j)
          sk.folar(w.scene, w.eye, Vec3f{0, 0, 0}, 1.0f, kCount, w.tile.x.data(), w.tile.y.data(),
                   w.tile.z.data(), w.bg.data(), scratch(4).data(), scratch(5).data());
      });
      benchmark::ClobberMemory();
    }
    setCounters(st, int64_t(2) * kRepeat * kCount);
  })->UseRealTime();
}

}  // namespace
}  // namespace folar

int main(int argc, char** argv) {
  for (folar::Isa isa : {folar::Isa::Scalar, folar::Isa::Sse4, folar::Isa::Avx2, folar::Isa::Avx512}) {
    if (!folar::isaSupported(isa)) {
      std::cerr << "folar_isa_bench: this CPU lacks " << folar::isaMissingFeatures(isa) << ": "
                << folar::isaName(isa) << " left out\n";
      continue;
    }
    folar::registerIsa(isa);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
