#include "study.h"

#include <algorithm>
#include <numbers>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "head_motion.h"
#include "icosahedron.h"
#include "methods.h"
#include "image_compare.h"
#include "image_preview.h"
#include "lut_sampling.h"
#include "pipeline.h"
#include "raymarch.h"
#include "study_util.h"
#include "tables.h"

namespace folar {

namespace {

namespace fs = std::filesystem;

using study::drawChart;
using study::fmt;
using study::writeText;
double seconds(std::chrono::steady_clock::time_point start) { return study::secondsSince(start); }

struct Samplers {
  const RaymapSampler* raymap;
  std::map<double, LsmSampler> lsm;
  std::map<double, IlsmSampler> ilsm;
};

ImageF renderWith(const Scene& scene, const Samplers& s, const std::string& method, double step, int threads) {
  const FrameTables tables{s.raymap, &s.lsm.at(scene.sigma), &s.ilsm.at(scene.sigma)};
  std::vector<ImageF> images = renderViews(scene, {monoView(scene)}, parseMethod(method), tables, step, threads);
  return std::move(images.front());
}

// The thesis's figures (SPEC section 6) for the report, frame times in ms.
const std::map<std::pair<std::string, int>, double> kThesisMs = {
    {{"FOLAR A", 500}, 5.75}, {{"FOLAR A", 1000}, 5.75}, {{"FOLAR A", 2000}, 5.75}, {{"FOLAR A", 3000}, 5.75}, {{"FOLAR B", 1000}, 6.5},
    {{"FOLAR B", 1200}, 8.3},  {{"FOLAR B", 3000}, 44},   {{"ray-march A", 500}, 65}, {{"ray-march A", 1000}, 256},
    {{"ray-march A", 2000}, 1590}, {{"ray-march B", 50}, 160}, {{"ray-march B", 300}, 2200}};

}  // namespace

void runStudy(const StudyOptions& o, std::ostream& log) {
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(fs::path(o.out) / "images");
  const int size = o.full ? 512 : o.size;

  // The thesis's scenes, groups 1-5.
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const auto& e : fs::directory_iterator(o.scenesDir)) {
    const std::string name = e.path().stem().string();
    if (e.path().extension() == ".json" && name.rfind("group", 0) == 0) scenes.emplace_back(name, loadScene(e.path().string()));
  }
  std::sort(scenes.begin(), scenes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (scenes.empty()) throw std::runtime_error(o.scenesDir + ": no group*.json scenes");
  std::set<double> sigmas;
  for (auto& [name, s] : scenes) {
    s.width = s.height = size;
    sigmas.insert(s.sigma);
  }
  Scene benchA = loadScene(o.scenesDir + "/bench-a.json"), benchB = loadScene(o.scenesDir + "/bench-b.json");
  sigmas.insert(benchA.sigma);

  // Tables for every density used.
  TableRequest request;
  request.raymap.fog = scenes.front().second.fog;
  request.raymap.resolution = o.tables.raymap;
  request.lsm.resolution = o.tables.lsm;
  request.ilsm.resolution = o.tables.ilsm;
  request.sigmas.assign(sigmas.begin(), sigmas.end());
  request.threads = o.threads;
  request.quiet = true;
  const TableSet tables = ensureTables(o.tablesDir, request, log);
  const RaymapSampler raymap(tables.raymap);
  Samplers samplers{&raymap, {}, {}};
  for (double s : sigmas) {
    samplers.lsm.emplace(s, LsmSampler(tables.lsm, s));
    samplers.ilsm.emplace(s, IlsmSampler(tables.ilsm, s));
  }

  // Renders and SSE.
  std::map<std::string, ImageF> convergedOf;  // groups 1-3 at sigma 1, for the speed/accuracy sweep
  std::ostringstream sseCsv, images, sseTable;
  sseCsv << "scene,pair,channel,sse,pixels\n";
  sseTable << "| scene | pair | SSE tau (R) | SSE L (G) | SSE ln L (B) (pixels) |\n| --- | --- | ---: | ---: | --- |\n";
  images << "| scene | FOLAR | ray-march (step 0.01) | difference (heat map, R G B) |\n| --- | --- | --- | --- |\n";
  for (const auto& [name, scene] : scenes) {
    const bool raw = scene.coloring == ColoringMode::Raw;
    const ImageF folar = renderWith(scene, samplers, "folar", 0, o.threads);
    const ImageF march = renderWith(scene, samplers, "raymarch", 0.01, o.threads);
    const std::string base = (fs::path(o.out) / "images" / name).string();
    writeExr(base + "-folar.exr", folar);
    writeExr(base + "-raymarch.exr", march);
    writePng(base + "-folar.png", size, size, 3, previewRgb(folar, !raw));
    writePng(base + "-raymarch.png", size, size, 3, previewRgb(march, !raw));
    writePng(base + "-heat.png", size, size, 3, differenceHeatmap(march, folar, {"R", "G", "B"}));
    images << "| " << name << " | ![](images/" << name << "-folar.png) | ![](images/" << name << "-raymarch.png) | ![](images/"
           << name << "-heat.png) |\n";
    log << "rendered " << name << " (" << fmt(seconds(start), "%.1f") << " s)\n";
    // SSE for groups 1-3 (raw), against step 0.01 and a converged march.
    if (!raw || name.rfind("group4", 0) == 0) continue;
    const ImageF converged = renderWith(scene, samplers, "raymarch", o.convergedStep, o.threads);
    writeExr(base + "-converged.exr", converged);
    if (scene.sigma == 1.0) convergedOf[name] = converged;
    const std::pair<const char*, std::pair<const ImageF*, const ImageF*>> pairs[] = {
        {"FOLAR vs step 0.01", {&march, &folar}},
        {"FOLAR vs converged", {&converged, &folar}},
        {"step 0.01 vs converged", {&converged, &march}}};
    for (const auto& [label, imgs] : pairs) {
      const Comparison c = compareImages(*imgs.first, *imgs.second, {"R", "G", "B"}, 1e30);
      sseTable << "| " << name << " | " << label;
      for (const auto& ch : c.channels) {
        const std::string value = ch.sse.defined ? fmt(ch.sse.value) : "undefined";
        sseTable << " | " << value << (ch.name == "B" ? " (" + std::to_string(ch.sse.count) + ")" : "");
        sseCsv << name << "," << label << "," << ch.name << "," << value << "," << ch.sse.count << "\n";
      }
      sseTable << " |\n";
    }
  }

  // Timing sweeps within the budget: each size's time predicts the next (time ~ pixels).
  std::ostringstream timingCsv, timingTable;
  timingCsv << "method,scene,size,ms,fragments_or_samples\n";
  timingTable << "| method | scene | size | ms per frame | thesis ms | ray-march / FOLAR | thesis ray-march / FOLAR |\n"
              << "| --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  const auto sweepStart = std::chrono::steady_clock::now();
  const std::vector<int> folarSizes = o.full ? std::vector<int>{50, 300, 500, 1000, 1200, 2000, 3000}
                                             : std::vector<int>{32, 50, 64, 128, 256, 512, 1000};
  const std::vector<int> marchSizes = o.full ? std::vector<int>{50, 300, 500, 1000, 2000} : std::vector<int>{32, 50, 64, 128};
  std::map<std::pair<std::string, int>, double> folarMs;
  for (const char* method : {"folar", "raymarch"})
    for (const auto* bench : {&benchA, &benchB}) {
      const std::string sceneName = bench == &benchA ? "A" : "B";
      double lastMs = 0;
      int lastSize = 0;
      for (int s : (std::string(method) == "folar" ? folarSizes : marchSizes)) {
        const double predicted = lastSize ? lastMs * (double(s) * s) / (double(lastSize) * lastSize) / 1e3 : 0;
        if (seconds(sweepStart) + predicted > o.budgetSeconds) break;
        Scene sc = *bench;
        sc.width = sc.height = s;
        renderWith(sc, samplers, method, 0.01, o.threads);  // warm up caches
        const auto t0 = std::chrono::steady_clock::now();
        renderWith(sc, samplers, method, 0.01, o.threads);
        const double ms = seconds(t0) * 1e3;
        lastMs = ms, lastSize = s;
        const std::string label = std::string(method) == "folar" ? "FOLAR" : "ray-march";
        if (label == "FOLAR") folarMs[{sceneName, s}] = ms;
        const auto thesis = kThesisMs.find({label + " " + sceneName, s});
        std::string ratio = "";
        if (label == "ray-march" && folarMs.count({sceneName, s})) ratio = fmt(ms / folarMs[{sceneName, s}], "%.1f");
        std::string thesisRatio;
        const auto tf = kThesisMs.find({"FOLAR " + sceneName, s}), tr = kThesisMs.find({"ray-march " + sceneName, s});
        if (label == "ray-march" && tf != kThesisMs.end() && tr != kThesisMs.end()) thesisRatio = fmt(tr->second / tf->second, "%.1f");
        timingTable << "| " << label << " | " << sceneName << " | " << s << " | " << fmt(ms, "%.1f") << " | "
                    << (thesis != kThesisMs.end() ? fmt(thesis->second, "%.1f") : "") << " | " << ratio << " | "
                    << thesisRatio << " |\n";
        timingCsv << label << "," << sceneName << "," << s << "," << fmt(ms, "%.3f") << "\n";
      }
    }

  // Speed against accuracy: FOLAR at several ray-mapped texture resolutions and with each of its
  // two SPEC choices, the ray-march at several steps; SSE against the converged march.
  std::ostringstream speedCsv;
  speedCsv << "method,variant,scene,ms,sse_tau,sse_L\n";
  auto timeFrame = [&](const std::function<ImageF()>& render, ImageF& out) {
    out = render();  // warm-up
    const auto t0 = std::chrono::steady_clock::now();
    out = render();
    return seconds(t0) * 1e3;
  };
  auto record = [&](const char* method, const std::string& variant, const std::string& name, double ms,
                    const ImageF& img) {
    const Comparison c = compareImages(convergedOf.at(name), img, {"R", "G"}, 1e30);
    auto sse = [](const ChannelComparison& ch) { return ch.sse.defined ? fmt(ch.sse.value) : std::string("undefined"); };
    speedCsv << method << "," << variant << "," << name << "," << fmt(ms, "%.3f") << "," << sse(c.channels[0]) << ","
             << sse(c.channels[1]) << "\n";
  };
  std::vector<int> raymapSizes;
  for (int r : {64, 128, 256})
    if (r < o.tables.raymap) raymapSizes.push_back(r);
  raymapSizes.push_back(o.tables.raymap);
  for (const auto& entry : scenes) {
    // Named references, not structured bindings: lambdas below capture them (clang 14 cannot
    // capture a structured binding).
    const std::string& name = entry.first;
    const Scene& scene = entry.second;
    if (!convergedOf.count(name)) continue;
    ImageF img;
    for (int res : raymapSizes) {
      TableRequest r = request;
      r.raymap.resolution = res;
      r.sigmas = {scene.sigma};
      std::ostringstream quiet;
      const TableSet t = ensureTables(o.tablesDir, r, quiet);
      const RaymapSampler rs(t.raymap);
      Samplers local{&rs, {}, {}};
      local.lsm.emplace(scene.sigma, LsmSampler(t.lsm, scene.sigma));
      local.ilsm.emplace(scene.sigma, IlsmSampler(t.ilsm, scene.sigma));
      const double ms = timeFrame([&] { return renderWith(scene, local, "folar", 0, o.threads); }, img);
      record("FOLAR", "raymap " + std::to_string(res), name, ms, img);
    }
    for (int variant = 0; variant < 2; ++variant) {
      Scene v = scene;
      if (variant == 0) v.folar.midpoint = MidpointMode::Exact;
      if (variant == 1) v.folar.attenuation = AttenuationMode::Thesis;
      const double ms = timeFrame([&] { return renderWith(v, samplers, "folar", 0, o.threads); }, img);
      record("FOLAR", variant == 0 ? "midpoint exact" : "attenuation thesis", name, ms, img);
    }
    for (double step : {0.04, 0.02, 0.01, 0.005}) {
      const double ms = timeFrame([&] { return renderWith(scene, samplers, "raymarch", step, o.threads); }, img);
      record("ray-march", "step " + fmt(step, "%g"), name, ms, img);
    }
    log << "speed/accuracy sweep " << name << " (" << fmt(seconds(start), "%.1f") << " s)\n";
  }
  const std::string speedCsvPath = (fs::path(o.out) / "speed_accuracy.csv").string();
  writeText(speedCsvPath, speedCsv.str());
  const std::string chartPath = (fs::path(o.out) / "speed_accuracy.png").string();
  const std::string chartNote = drawChart(o.plotScript, "speed", speedCsvPath, chartPath);

  // Failure map: FOLAR against the ray-march (step 0.01) over view directions around the
  // particle (Fibonacci sphere, camera 1.73 from the centre), Group 1's particle, laser and
  // density; default settings and the thesis's attenuation.
  struct MapRow {
    Vec3d dir;
    double angleGroup, angleLaser, sseTau, sseL, sseLThesis;
    bool tauDefined, lDefined, lThesisDefined;
  };
  std::vector<MapRow> map;
  const Scene* mapBase = nullptr;
  for (const auto& entry : scenes)
    if (entry.first == "group1-sigma1") mapBase = &entry.second;
  if (mapBase && o.mapDirections > 0) {
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    const Vec3d laserDir{mapBase->laser.ez.x, mapBase->laser.ez.y, mapBase->laser.ez.z};
    for (int k = 0; k < o.mapDirections; ++k) {
      const double y = 1.0 - 2.0 * (k + 0.5) / o.mapDirections, rad = std::sqrt(std::max(0.0, 1 - y * y));
      const Vec3d dir{std::cos(golden * k) * rad, y, std::sin(golden * k) * rad};
      Scene sc = *mapBase;
      sc.width = sc.height = o.mapSize;
      const Vec3d hint = std::fabs(dir.y) > 0.99 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
      sc.camera = makeCameraBasis(dir * -1.73, dir, hint);
      const ImageF march = renderWith(sc, samplers, "raymarch", 0.01, o.threads);
      const ImageF folar = renderWith(sc, samplers, "folar", 0, o.threads);
      Scene thesis = sc;
      thesis.folar.attenuation = AttenuationMode::Thesis;
      const ImageF folarThesis = renderWith(thesis, samplers, "folar", 0, o.threads);
      const Comparison c = compareImages(march, folar, {"R", "G"}, 1e30);
      const Comparison ct = compareImages(march, folarThesis, {"G"}, 1e30);
      double angleGroup = 180;
      for (const Vec3f& n : icosahedronVertices())
        angleGroup = std::min(angleGroup, std::acos(std::clamp(dot(dir, Vec3d{n.x, n.y, n.z}), -1.0, 1.0)) * 180 / std::numbers::pi);
      const double angleLaser = std::acos(std::clamp(std::fabs(dot(dir, laserDir)), 0.0, 1.0)) * 180 / std::numbers::pi;
      map.push_back({dir, angleGroup, angleLaser, c.channels[0].sse.value, c.channels[1].sse.value, ct.channels[0].sse.value,
                     c.channels[0].sse.defined, c.channels[1].sse.defined, ct.channels[0].sse.defined});
    }
    log << "failure map: " << map.size() << " directions (" << fmt(seconds(start), "%.1f") << " s)\n";
  }
  std::ostringstream mapCsv;
  mapCsv << "x,y,z,angle_group_deg,angle_laser_deg,sse_tau,sse_L,sse_L_thesis\n";
  for (const MapRow& r : map)
    mapCsv << fmt(r.dir.x) << "," << fmt(r.dir.y) << "," << fmt(r.dir.z) << "," << fmt(r.angleGroup, "%.2f") << ","
           << fmt(r.angleLaser, "%.2f") << "," << (r.tauDefined ? fmt(r.sseTau) : "undefined") << ","
           << (r.lDefined ? fmt(r.sseL) : "undefined") << "," << (r.lThesisDefined ? fmt(r.sseLThesis) : "undefined") << "\n";
  const std::string mapCsvPath = (fs::path(o.out) / "failure_map.csv").string();
  writeText(mapCsvPath, mapCsv.str());
  const std::string mapNote = map.empty() ? "No directions were mapped." : drawChart(o.plotScript, "failure", mapCsvPath, (fs::path(o.out) / "failure_map.png").string());
  // The worst directions (default settings) with their images, and a summary by angle bands.
  std::vector<const MapRow*> ranked;
  for (const MapRow& r : map)
    if (r.lDefined) ranked.push_back(&r);
  std::sort(ranked.begin(), ranked.end(), [](const MapRow* a, const MapRow* b) { return a->sseL > b->sseL; });
  std::ostringstream worst, bands;
  worst << "| view direction | angle to group | angle to laser | SSE tau | SSE L | SSE L (thesis attenuation) | FOLAR | ray-march |\n"
        << "| --- | ---: | ---: | ---: | ---: | ---: | --- | --- |\n";
  for (size_t i = 0; i < std::min<size_t>(3, ranked.size()); ++i) {
    const MapRow& r = *ranked[i];
    Scene sc = *mapBase;
    sc.width = sc.height = std::max(o.mapSize, 64);
    sc.camera = makeCameraBasis(r.dir * -1.73, r.dir, std::fabs(r.dir.y) > 0.99 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0});
    const std::string stem = "worst" + std::to_string(i + 1);
    const std::string base = (fs::path(o.out) / "images" / stem).string();
    writePng(base + "-folar.png", sc.width, sc.height, 3, previewRgb(renderWith(sc, samplers, "folar", 0, o.threads), false));
    writePng(base + "-raymarch.png", sc.width, sc.height, 3, previewRgb(renderWith(sc, samplers, "raymarch", 0.01, o.threads), false));
    worst << "| (" << fmt(r.dir.x, "%.3f") << ", " << fmt(r.dir.y, "%.3f") << ", " << fmt(r.dir.z, "%.3f") << ") | "
          << fmt(r.angleGroup, "%.1f") << " | " << fmt(r.angleLaser, "%.1f") << " | " << fmt(r.sseTau) << " | " << fmt(r.sseL)
          << " | " << (r.lThesisDefined ? fmt(r.sseLThesis) : "undefined") << " | ![](images/" << stem
          << "-folar.png) | ![](images/" << stem << "-raymarch.png) |\n";
  }
  bands << "| angle to laser | directions | median SSE L (default) | median SSE L (thesis) |\n| --- | ---: | ---: | ---: |\n";
  for (double lo : {0.0, 10.0, 30.0, 60.0}) {
    const double hi = lo == 0 ? 10 : lo == 10 ? 30 : lo == 30 ? 60 : 90.01;
    std::vector<double> a, t;
    for (const MapRow& r : map)
      if (r.angleLaser >= lo && r.angleLaser < hi) {
        if (r.lDefined) a.push_back(r.sseL);
        if (r.lThesisDefined) t.push_back(r.sseLThesis);
      }
    auto median = [](std::vector<double> v) {
      if (v.empty()) return std::string("-");
      std::sort(v.begin(), v.end());
      return fmt(v[v.size() / 2]);
    };
    bands << "| " << fmt(lo, "%.0f") << "-" << fmt(std::min(hi, 90.0), "%.0f") << " deg | " << a.size() << " | " << median(a)
          << " | " << median(t) << " |\n";
  }

  // Head motion: roll and stereo, groups 1-3 at sigma 1.
  std::string headMotion;
  {
    std::vector<std::pair<std::string, Scene>> stereoScenes;
    for (const auto& entry : scenes)
      if (entry.first == "group1-sigma1" || entry.first == "group2-sigma1" || entry.first == "group3-sigma1")
        stereoScenes.push_back(entry);
    if (mapBase && stereoScenes.size() == 3) {
      HeadMotionOptions h;
      h.out = o.out;
      h.plotScript = o.plotScript;
      h.threads = o.threads;
      headMotion = runHeadMotion(h, *mapBase, stereoScenes, {&raymap, &samplers.lsm.at(1.0), &samplers.ilsm.at(1.0)}, log);
    } else {
      headMotion = "## Head motion\n\nNot run: groups 1-3 at sigma 1 are missing from " + o.scenesDir + ".\n";
    }
  }

  std::ostringstream report;
  report << "# FOLAR against the ray-march: the thesis's study\n\n"
         << "Made by `folar reproduce` in " << fmt(seconds(start), "%.0f") << " s with " << o.threads
         << " thread(s). Renders " << size << " x " << size << " of the thesis's groups 1-5 (SPEC section 6); "
         << "tables: raymap " << o.tables.raymap << "^2, LSM " << o.tables.lsm << "^2, ILSM " << o.tables.ilsm
         << "^3; converged reference: ray-march step " << o.convergedStep << ". Numbers are also in `sse.csv` and "
         << "`timing.csv`; images (OpenEXR and PNG previews) in `images/`.\n\n"
         << "## Normalised SSE (SPEC section 6)\n\n0 = identical up to a positive affine map, 2 = uncorrelated, 4 = "
         << "inverted. ln L is compared where both images have L > 0 (pixel count in brackets). The step-0.01 "
         << "march does not resolve the beam core (SPEC section 5), so the converged comparison is the fairer one. "
         << "SPEC's independent figures at 64^2: FOLAR vs step 0.01, tau 0.011 / 0.015 / 0.020 and L 0.66 / 0.58 / "
         << "0.08 for groups 1 / 2 / 3; step 0.01 vs 0.001, L 0.25 / 0.35.\n\n"
         << sseTable.str() << "\n## Images\n\nPreviews: raw R = tau / max, G = L / max, B = ln L over its range; "
         << "realistic RGB with gamma 1/2.2. Heat map: largest |ray-march - FOLAR| over R, G, B, scaled to its "
         << "maximum (black, red, yellow, white).\n\n"
         << images.str() << "\n## Frame times\n\nScene A: one particle filling the view; B: ten particles at one place "
         << "(10 fragments per pixel). Wall time of one frame after a warm-up frame, within a budget of "
         << fmt(o.budgetSeconds, "%.0f") << " s; the thesis's times are a Radeon RX 580 in Unity, ours a 2-core CPU: "
         << "compare the ratios, not the times.\n\n"
         << timingTable.str() << "\n## Speed against accuracy\n\nGroups 1-3 at sigma 1: FOLAR with ray-mapped "
         << "textures of several resolutions and with each of its two SPEC choices (midpoint exact, the thesis's "
         << "attenuation), the ray-march at several steps; y = normalised SSE against the converged march (step "
         << o.convergedStep << "), x = time per frame. Numbers: `speed_accuracy.csv`.\n\n"
         << (chartNote.empty() ? "![speed against accuracy](speed_accuracy.png)\n" : chartNote + "\n")
         << "\n## Where FOLAR fails: view directions\n\n" << map.size() << " view directions on a Fibonacci sphere "
         << "around Group 1's particle (camera 1.73 from the centre, " << o.mapSize << "^2, sigma 1): SSE of FOLAR "
         << "against the step-0.01 ray-march of the same view. Numbers: `failure_map.csv`.\n\n"
         << (mapNote.empty() ? "![failure map](failure_map.png)\n" : mapNote + "\n") << "\n" << bands.str()
         << "\nThe worst directions (default settings):\n\n" << worst.str() << "\n" << headMotion;
  writeText((fs::path(o.out) / "report.md").string(), report.str());
  writeText((fs::path(o.out) / "sse.csv").string(), sseCsv.str());
  writeText((fs::path(o.out) / "timing.csv").string(), timingCsv.str());
  log << "wrote " << (fs::path(o.out) / "report.md").string() << " in " << fmt(seconds(start), "%.1f") << " s\n";
}

}  // namespace folar
