// Whole FOLAR frames over the settings space (issue 14): every fog density from 0.01 to 100, both
// midpoints, both attenuations and the plus variant, the thesis's 19 scene views and 200 views
// around the particle.
// Raw images may hold no NaN, L (G) is never negative, and ln L (B) is -inf exactly where L = 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "ilsm.h"
#include "lsm.h"
#include "lut_axes.h"
#include "pipeline.h"
#include "raymap.h"
#include "scene.h"

namespace folar {
namespace {

// 9 densities, a factor sqrt(10) apart, the table's ends included.
std::vector<double> sweepSigmas() {
  std::vector<double> s;
  for (int i = 0; i <= 8; ++i) s.push_back(std::pow(10.0, -2.0 + 0.5 * i));
  s.front() = lut::kSigmaMin;
  s.back() = lut::kSigmaMax;
  return s;
}

// Small tables holding every density of the sweep.
struct SweepTables {
  RaymapTable raymap;
  LsmTable lsm;
  IlsmTable ilsm;
};
const SweepTables& sweepTables() {
  static const SweepTables t = [] {
    RaymapParams rp;
    rp.resolution = 32;
    LsmParams lp;
    lp.resolution = 32;
    IlsmParams ip;
    ip.resolution = 32;
    ip.lsm = lp;
    const SigmaSamples samples = sigmaSamplesFor(sweepSigmas(), lp.resolution);
    return SweepTables{buildRaymap(rp, {2, nullptr}), buildLsm(lp, samples, {2, nullptr}),
                       buildIlsm(ip, samples, {2, nullptr})};
  }();
  return t;
}

// The thesis's scenes as shipped (examples/scenes/group*.json): their cameras, laser and particle.
std::vector<Scene> thesisScenes() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(FOLAR_SCENES_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("group", 0) == 0 && entry.path().extension() == ".json")
      paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<Scene> scenes;
  for (const std::string& p : paths) scenes.push_back(loadScene(p));
  return scenes;
}

// baseline/study.cpp's failure map: n directions on a Fibonacci sphere, the camera 1.73 from the
// particle looking at it, around Group 1's scene.
std::vector<Scene> fibonacciViews(const Scene& base, int n) {
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  std::vector<Scene> views;
  for (int k = 0; k < n; ++k) {
    const double y = 1.0 - 2.0 * (k + 0.5) / n, rad = std::sqrt(std::max(0.0, 1 - y * y));
    const Vec3d dir{std::cos(golden * k) * rad, y, std::sin(golden * k) * rad};
    Scene s = base;
    const Vec3d hint = std::fabs(dir.y) > 0.99 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
    s.camera = makeCameraBasis(dir * -1.73, dir, hint);
    views.push_back(s);
  }
  return views;
}

struct Counts {
  int64_t pixels = 0, lit = 0, dark = 0, infinite = 0, infiniteScaled = 0;
};

// Renders s raw and checks every pixel; returns false (after reporting the first bad pixel) on a
// NaN, a negative L or ln L = -inf anywhere but L = 0.
bool checkFrame(Scene s, Counts& counts, const std::string& what) {
  s.coloring = ColoringMode::Raw;
  const SweepTables& t = sweepTables();
  const RaymapSampler raymap(t.raymap);
  const LsmSampler lsm(t.lsm, s.sigma);
  const IlsmSampler ilsm(t.ilsm, s.sigma);
  const ImageF img = renderFolar(s, {&raymap, &lsm, &ilsm}, 2);
  for (int py = 0; py < img.height; ++py)
    for (int px = 0; px < img.width; ++px) {
      const float tau = img.at(0, px, py), L = img.at(1, px, py), lnL = img.at(2, px, py),
                  a = img.at(3, px, py);
      const bool ok = std::isfinite(tau) && tau >= 0 && !std::isnan(L) && L >= 0 && !std::isnan(lnL) &&
                      (lnL == -INFINITY) == (L == 0) && (lnL == INFINITY) == (L == INFINITY) && a == 1;
      if (!ok) {
        ADD_FAILURE() << what << " pixel (" << px << ", " << py << "): tau " << tau << " L " << L << " ln L "
                      << lnL;
        return false;
      }
      ++counts.pixels;
      counts.lit += L > 0;
      counts.dark += L == 0;
      counts.infinite += L == INFINITY;
      counts.infiniteScaled += L == INFINITY && s.folar.attenuation == AttenuationMode::Scaled;
    }
  return true;
}

std::string describe(const Scene& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "sigma %g, midpoint %s, attenuation %s, view (%.3f, %.3f, %.3f)", s.sigma,
                s.folar.midpoint == MidpointMode::Exact ? "exact" : "fragment",
                s.folar.attenuation == AttenuationMode::Thesis ? "thesis" : "scaled", s.camera.forward.x,
                s.camera.forward.y, s.camera.forward.z);
  return buf;
}

// Every view, density, midpoint and attenuation; views as given, at size x size pixels.
Counts sweep(const std::vector<Scene>& views, int size) {
  Counts counts;
  for (const Scene& view : views)
    for (const double sigma : sweepSigmas())
      for (const MidpointMode midpoint : {MidpointMode::Fragment, MidpointMode::Exact})
        for (const AttenuationMode attenuation : {AttenuationMode::Scaled, AttenuationMode::Thesis}) {
          Scene s = view;
          s.width = s.height = size;
          s.sigma = sigma;
          s.folar.midpoint = midpoint;
          s.folar.attenuation = attenuation;
          if (!checkFrame(s, counts, describe(s))) return counts;
        }
  return counts;
}

void report(const char* what, const Counts& c) {
  std::printf(
      "[ sweep    ] %s: %lld pixels, L > 0 at %lld (+inf at %lld, %lld of them scaled), L = 0 at %lld\n",
      what, static_cast<long long>(c.pixels), static_cast<long long>(c.lit),
      static_cast<long long>(c.infinite), static_cast<long long>(c.infiniteScaled),
      static_cast<long long>(c.dark));
}

TEST(FolarSweep, ThesisScenesHaveNoNaNAndNoNegativeLAtAnyDensityMidpointOrAttenuation) {
  const std::vector<Scene> scenes = thesisScenes();
  ASSERT_EQ(scenes.size(), 19u);
  const Counts c = sweep(scenes, 32);
  report("19 thesis scenes, 32^2", c);
  EXPECT_EQ(c.pixels, 19 * 9 * 2 * 2 * 32 * 32);
  EXPECT_EQ(c.infiniteScaled, 0);
  EXPECT_GT(c.lit, c.pixels / 4);  // the beam is in view
  EXPECT_GT(c.dark, 0);
}

TEST(FolarSweep, FailureMapViewsHaveNoNaNAndNoNegativeLAtAnyDensityMidpointOrAttenuation) {
  const std::vector<Scene> views =
      fibonacciViews(loadScene(std::string(FOLAR_SCENES_DIR) + "/group1-sigma1.json"), 200);
  const Counts c = sweep(views, 16);
  report("200 views on a Fibonacci sphere, 16^2", c);
  EXPECT_EQ(c.pixels, 200 * 9 * 2 * 2 * 16 * 16);
  EXPECT_GT(c.infinite, 0);  // the thesis attenuation's overflow is exercised (and reported as +inf)
  // Measured, not a guarantee of the method: the scaled attenuation's exponent, bounded by
  // sigma (|q| + R), exceeds 88.7 only at sigma near 100, where Q has then fallen to 0 (below the
  // table's FLT_MIN floor): L is 0 there, never +inf.
  EXPECT_EQ(c.infiniteScaled, 0);
}

// The plus variant (docs/method.md section 8) over the same scenes, views and densities (it has
// one midpoint and one attenuation): finite everywhere, as the thesis variant's scaled form is.
Counts sweepPlus(const std::vector<Scene>& views, int size) {
  Counts counts;
  for (const Scene& view : views)
    for (const double sigma : sweepSigmas()) {
      Scene s = view;
      s.width = s.height = size;
      s.sigma = sigma;
      s.folar.variant = FolarVariant::Plus;
      if (!checkFrame(s, counts, "plus variant, " + describe(s))) return counts;
    }
  return counts;
}

TEST(FolarSweep, PlusVariantIsFiniteWithNoNegativeLOnTheThesisScenesAndTheFailureMapViewsAtAnyDensity) {
  const Counts scenes = sweepPlus(thesisScenes(), 32);
  report("plus variant, 19 thesis scenes, 32^2", scenes);
  EXPECT_EQ(scenes.pixels, 19 * 9 * 32 * 32);
  EXPECT_EQ(scenes.infinite, 0);
  EXPECT_GT(scenes.lit, scenes.pixels / 4);
  const Counts map =
      sweepPlus(fibonacciViews(loadScene(std::string(FOLAR_SCENES_DIR) + "/group1-sigma1.json"), 200), 16);
  report("plus variant, 200 views on a Fibonacci sphere, 16^2", map);
  EXPECT_EQ(map.pixels, 200 * 9 * 16 * 16);
  EXPECT_EQ(map.infinite, 0);
}

}  // namespace
}  // namespace folar
