// The accuracy of FOLAR's two variants (docs/method.md section 8) against the converged ray-march
// (step 0.001 unless --ref-step says otherwise; docs/accuracy.md "The plus variant"): the
// thesis's Groups 1-3 at 128^2 and the failure map's view directions (a Fibonacci sphere around
// Group 1's particle, camera 1.73 from the centre, 32^2, as `folar reproduce` places them).
// Prints SSE(tau), SSE(L) and SSE(ln L) per group and variant, the map's median and 90th
// percentile, and whether every image is finite.
//
//   build/benchmarks/folar_variant_accuracy [--size 128] [--map-size 32] [--directions 200]
//       [--threads 2] [--march-cache DIR] [--csv FILE] [--ref-step 0.001] [--sigma 1] [--diagnose]
//
// The converged marches take most of the time (about a minute on 2 threads); --march-cache keeps
// them as EXR files between runs. The tables are sized to each scene as `folar render` sizes them
// (the shipped scenes say "auto"; precompute/table_sizing.h), from the table cache
// ($FOLAR_CACHE_DIR, else ~/.cache/folar/lut-cache).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "bench_tables.h"
#include "icosahedron.h"
#include "image_compare.h"
#include "image_io.h"
#include "lut_sampling.h"
#include "parallel.h"
#include "pipeline.h"
#include "raymarch.h"
#include "scene.h"
#include "tables.h"
#include "view.h"

namespace folar {
namespace {

namespace fs = std::filesystem;

struct Options {
  int size = 128, mapSize = 32, directions = 200, threads = 2;
  std::string marchCache, csv;
  bool diagnose = false;
  double refStep = 0.001;
  std::string sigma = "1";  // the scene files' density: group{1,2,3}-sigma<sigma>.json
};

// The pixels contributing most to SSE(L) of b against a: (a'_i - b'_i)^2 of the normalised images.
void diagnose(const char* name, const ImageF& a, const ImageF& b) {
  const std::vector<float>&A = a.channel("G"), &B = b.channel("G");
  auto norm = [](const std::vector<float>& v) {
    double mean = 0;
    for (float x : v) mean += x;
    mean /= v.size();
    double ss = 0;
    for (float x : v) ss += (x - mean) * (x - mean);
    std::vector<double> r;
    for (float x : v) r.push_back((x - mean) / std::sqrt(ss));
    return r;
  };
  const std::vector<double> na = norm(A), nb = norm(B);
  std::vector<std::pair<double, int>> c;
  double total = 0;
  for (size_t i = 0; i < na.size(); ++i)
    c.push_back({(na[i] - nb[i]) * (na[i] - nb[i]), int(i)}), total += c.back().first;
  std::sort(c.rbegin(), c.rend());
  std::printf("%s: SSE %.4f; top pixels:\n", name, total);
  for (int k = 0; k < 8; ++k) {
    const int i = c[k].second;
    std::printf("  (%d,%d) share %.4f  ref %.4g (n %.4f)  folar %.4g (n %.4f)\n", i % a.width, i / a.width,
                c[k].first, A[i], na[i], B[i], nb[i]);
  }
}

struct Scores {
  double tau = NAN, L = NAN, lnL = NAN;
  bool finite = true;
};

// SSE of FOLAR against the reference on tau (R), L (G) and ln L (B, where both L > 0), and
// whether FOLAR's tau and L are finite at every pixel.
Scores score(const ImageF& reference, const ImageF& folar) {
  const Comparison c = compareImages(reference, folar, {"R", "G", "B"}, 1e30);
  Scores s;
  auto value = [](const ChannelComparison& ch) { return ch.sse.defined ? ch.sse.value : NAN; };
  s.tau = value(c.channels[0]), s.L = value(c.channels[1]), s.lnL = value(c.channels[2]);
  for (int ch = 0; ch < 2; ++ch)
    for (float v : folar.channels[ch]) s.finite = s.finite && std::isfinite(v);
  return s;
}

// The scene seen along dir from 1.73 away (examples/reproduce/failure_map_section.cpp).
Scene viewAlong(const Scene& base, const Vec3d& dir, int size) {
  Scene sc = base;
  sc.width = sc.height = size;
  sc.camera = makeCameraBasis(dir * -1.73, dir, std::fabs(dir.y) > 0.99 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0});
  return sc;
}

std::vector<Vec3d> fibonacciDirections(int n) {
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3d> dirs;
  for (int k = 0; k < n; ++k) {
    const double y = 1.0 - 2.0 * (k + 0.5) / n, rad = std::sqrt(std::max(0.0, 1 - y * y));
    dirs.push_back({std::cos(golden * k) * rad, y, std::sin(golden * k) * rad});
  }
  return dirs;
}

double percentile(std::vector<double> v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

double degrees(double radians) { return radians * 180 / std::numbers::pi; }

// The scene's tables, sized as `folar render` sizes them, with samplers at its density.
struct Tables : bench::Samplers {
  Tables(const Scene& scene, int threads)
      : Samplers(bench::cachedTables(tableRequestFor(scene, threads)), scene.sigma) {}
};

// The converged march of a scene, from the cache folder if it holds it.
ImageF convergedMarch(const Scene& scene, const Tables& t, const Options& o, const std::string& name) {
  std::string path;
  if (!o.marchCache.empty()) {
    char step[32];
    std::snprintf(step, sizeof step, "%g", o.refStep);
    path = (fs::path(o.marchCache) /
            (name + (o.refStep == 0.001 ? std::string() : std::string("-step") + step) + ".exr"))
               .string();
    if (fs::exists(path)) return readExr(path);
  }
  RaymarchSettings rs;
  rs.step = o.refStep;
  const ImageF image = renderRaymarch(scene, t.lsm, rs, o.threads);
  if (!path.empty()) {
    fs::create_directories(o.marchCache);
    writeExr(path, image);
  }
  return image;
}

ImageF folarImage(Scene scene, const Tables& t, const Options& o, FolarVariant variant) {
  scene.folar.variant = variant;
  return renderFolar(scene, t.frame(), o.threads);
}

// Group g's scene file at the density, or the sigma-1 file with its density changed.
Scene loadGroup(const std::string& group, const std::string& sigma) {
  const std::string path = std::string(FOLAR_SCENES_DIR) + "/" + group + "-sigma" + sigma + ".json";
  if (fs::exists(path)) return loadScene(path);
  Scene scene = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + group + "-sigma1.json");
  scene.sigma = std::stod(sigma);
  return scene;
}

const FolarVariant kVariants[] = {FolarVariant::Thesis, FolarVariant::Plus};
const char* kVariantNames[] = {"thesis", "plus"};

int run(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    csv << "case,variant,sse_tau,sse_L,sse_lnL,finite\n";
  }
  bool allFinite = true;
  std::printf("SSE against the ray-march at step %g, sigma %s, %d^2:\n\n", o.refStep, o.sigma.c_str(),
              o.size);
  std::printf(
      "| scene | variant | SSE(tau) | SSE(L) | SSE(ln L) | finite |\n| --- | --- | ---: | ---: | ---: | --- "
      "|\n");
  std::vector<std::string> groups;
  for (const char* g : {"group1", "group2", "group3"}) groups.push_back(std::string(g) + "-sigma" + o.sigma);
  for (const std::string& gs : groups) {
    const char* g = gs.c_str();
    Scene scene = loadGroup(gs.substr(0, 6), o.sigma);
    scene.width = scene.height = o.size;
    const Tables t(scene, o.threads);
    const ImageF march = convergedMarch(scene, t, o, std::string(g) + "-" + std::to_string(o.size));
    for (int v = 0; v < 2; ++v) {
      const ImageF img = folarImage(scene, t, o, kVariants[v]);
      if (o.diagnose) diagnose((std::string(g) + " " + kVariantNames[v]).c_str(), march, img);
      const Scores s = score(march, img);
      allFinite = allFinite && s.finite;
      std::printf("| %s | %s | %.4f | %.4f | %.4f | %s |\n", g, kVariantNames[v], s.tau, s.L, s.lnL,
                  s.finite ? "yes" : "NO");
      if (csv)
        csv << g << "," << kVariantNames[v] << "," << s.tau << "," << s.L << "," << s.lnL << "," << s.finite
            << "\n";
    }
  }
  // The failure map's directions.
  Scene base = loadGroup("group1", o.sigma);
  const Tables t(base, o.threads);
  const Vec3d laserDir(base.laser.ez);
  std::vector<double> sseL[2], sseLn[2], angleLaser;
  const std::vector<Vec3d> dirs = fibonacciDirections(o.directions);
  for (size_t k = 0; k < dirs.size(); ++k) {
    const Scene sc = viewAlong(base, dirs[k], o.mapSize);
    const ImageF march = convergedMarch(sc, t, o,
                                        "map" + o.sigma + "-" + std::to_string(o.directions) + "-" +
                                            std::to_string(k) + "-" + std::to_string(o.mapSize));
    angleLaser.push_back(degrees(std::acos(std::clamp(std::fabs(dot(dirs[k], laserDir)), 0.0, 1.0))));
    for (int v = 0; v < 2; ++v) {
      const Scores s = score(march, folarImage(sc, t, o, kVariants[v]));
      allFinite = allFinite && s.finite;
      sseL[v].push_back(s.L), sseLn[v].push_back(s.lnL);
      if (csv)
        csv << "map" << k << "," << kVariantNames[v] << "," << s.tau << "," << s.L << "," << s.lnL << ","
            << s.finite << "\n";
    }
  }
  std::printf("\nFailure map: %zu view directions, %d^2, against the same march:\n\n", dirs.size(),
              o.mapSize);
  std::printf(
      "| variant | median SSE(L) | 90th pct SSE(L) | max SSE(L) | median SSE(ln L) | 90th pct SSE(ln L) |\n"
      "| --- | ---: | ---: | ---: | ---: | ---: |\n");
  for (int v = 0; v < 2; ++v)
    std::printf("| %s | %.4f | %.4f | %.4f | %.4f | %.4f |\n", kVariantNames[v], percentile(sseL[v], 0.5),
                percentile(sseL[v], 0.9), percentile(sseL[v], 1.0), percentile(sseLn[v], 0.5),
                percentile(sseLn[v], 0.9));
  std::printf("\nBy angle to the laser (median SSE(L) thesis / plus):\n");
  for (double lo : {0.0, 10.0, 30.0, 60.0}) {
    const double hi = lo == 0 ? 10 : lo == 10 ? 30 : lo == 30 ? 60 : 90.01;
    std::vector<double> a[2];
    for (size_t k = 0; k < dirs.size(); ++k)
      if (angleLaser[k] >= lo && angleLaser[k] < hi)
        for (int v = 0; v < 2; ++v) a[v].push_back(sseL[v][k]);
    std::printf("  %2.0f-%2.0f deg (%zu): %.4f / %.4f\n", lo, std::min(hi, 90.0), a[0].size(),
                percentile(a[0], 0.5), percentile(a[1], 0.5));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("\nEvery image finite: %s (%.1f s)\n", allFinite ? "yes" : "NO", seconds);
  return allFinite ? 0 : 1;
}

}  // namespace
}  // namespace folar

int main(int argc, char** argv) {
  folar::Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--size")
      o.size = std::stoi(next());
    else if (a == "--map-size")
      o.mapSize = std::stoi(next());
    else if (a == "--directions")
      o.directions = std::stoi(next());
    else if (a == "--threads")
      o.threads = std::stoi(next());
    else if (a == "--march-cache")
      o.marchCache = next();
    else if (a == "--csv")
      o.csv = next();
    else if (a == "--diagnose")
      o.diagnose = true;
    else if (a == "--ref-step")
      o.refStep = std::stod(next());
    else if (a == "--sigma")
      o.sigma = next();
    else {
      std::fprintf(stderr,
                   "unknown option %s\nusage: %s [--size N] [--map-size N] [--directions N] [--threads N] "
                   "[--march-cache DIR] [--csv FILE] [--ref-step STEP] [--sigma S] [--diagnose]\n",
                   a.c_str(), argv[0]);
      return 2;
    }
  }
  try {
    return folar::run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "folar_variant_accuracy: %s\n", e.what());
    return 1;
  }
}
