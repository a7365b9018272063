// Report section: speed against accuracy. FOLAR with ray-mapped textures of several resolutions,
// with the tables sized to the scene and with each of its two choices (docs/method.md section 4 steps 5 and
// 10), its plus variant (docs/method.md section 8) with the same tables, the ray-march at several steps; SSE
// against the converged march of groups 1-3 at sigma 1, against the median time of a frame (the variants of a
// scene take turns frame by frame).
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

#include "image_compare.h"
#include "plus_targets.h"
#include "study_context.h"
#include "study_util.h"
#include "table_sizing.h"

namespace folar::study {

namespace {

// A table set and its samplers at one density, kept alive for the variants that use it.
struct LocalTables {
  TableSet set;
  std::unique_ptr<RaymapSampler> raymap;
  Samplers samplers{nullptr, {}, {}};
};
std::unique_ptr<LocalTables> localTables(const StudyContext& c, double sigma, int raymapRes, int lightRes) {
  TableRequest r = c.request;
  r.raymap.resolution = raymapRes;
  r.lsm.resolution = r.ilsm.resolution = lightRes;
  r.sigmas = {sigma};
  std::ostringstream quiet;
  auto t = std::make_unique<LocalTables>();
  t->set = ensureTables(c.options.tablesDir, r, quiet);
  t->raymap = std::make_unique<RaymapSampler>(t->set.raymap);
  t->samplers.raymap = t->raymap.get();
  t->samplers.lsm.emplace(sigma, LsmSampler(t->set.lsm, sigma));
  t->samplers.ilsm.emplace(sigma, IlsmSampler(t->set.ilsm, sigma));
  return t;
}

}  // namespace

Section speedAccuracySection(StudyContext& c) {
  const StudyOptions& o = c.options;
  const int frames = std::max(1, o.timingFrames);
  std::ostringstream speedCsv, versus;
  versus << "| scene | tables | median ms: thesis / plus | SSE tau: thesis / plus | SSE L: thesis / plus |\n"
            "| --- | --- | ---: | ---: | ---: |\n";
  speedCsv << "method,variant,scene,frames,median_ms,min_ms,max_ms,sse_tau,sse_L\n";
  std::vector<int> raymapSizes;
  for (int r : {64, 128, 256})
    if (r < o.tables.raymap) raymapSizes.push_back(r);
  raymapSizes.push_back(o.tables.raymap);
  std::vector<double> steps = {0.04, 0.02, 0.01, 0.005};
  if (o.full) steps.push_back(0.0025);
  for (const auto& entry : c.scenes) {
    // Named references, not structured bindings: lambdas below capture them (clang 14 cannot
    // capture a structured binding).
    const std::string& name = entry.first;
    const Scene& scene = entry.second;
    if (!c.convergedOf.count(name) || scene.sigma != 1.0) continue;
    struct Variant {
      std::string method, label;
      std::function<ImageF()> render;
      std::vector<double> ms;
      ImageF image;
    };
    std::vector<Variant> variants;
    std::vector<std::unique_ptr<LocalTables>> keep;
    // The plus variant's points are measured as the thesis variant's: the same tables, in the same turns.
    const Scene plus = withVariant(scene, FolarVariant::Plus);
    for (int res : raymapSizes) {
      keep.push_back(localTables(c, scene.sigma, res, o.tables.lsm));
      const Samplers* s = &keep.back()->samplers;
      variants.push_back({kFolarLabel,
                          "raymap " + std::to_string(res),
                          [&c, &scene, s] { return c.render(scene, *s, Method::Folar); },
                          {},
                          {}});
      variants.push_back({kPlusLabel,
                          "raymap " + std::to_string(res),
                          [&c, plus, s] { return c.render(plus, *s, Method::Folar); },
                          {},
                          {}});
    }
    Scene sized = scene;
    sized.tables.automatic = true;
    const TableResolutions auto_ = resolvedTables(sized);
    keep.push_back(localTables(c, scene.sigma, auto_.raymap, auto_.lsm));
    const Samplers* autoSamplers = &keep.back()->samplers;
    const std::string autoLabel =
        "tables auto " + std::to_string(auto_.raymap) + "/" + std::to_string(auto_.lsm);
    variants.push_back({kFolarLabel,
                        autoLabel,
                        [&c, &scene, autoSamplers] { return c.render(scene, *autoSamplers, Method::Folar); },
                        {},
                        {}});
    variants.push_back({kPlusLabel,
                        autoLabel,
                        [&c, plus, autoSamplers] { return c.render(plus, *autoSamplers, Method::Folar); },
                        {},
                        {}});
    Scene exact = scene, thesis = scene;
    exact.folar.midpoint = MidpointMode::Exact;
    thesis.folar.attenuation = AttenuationMode::Thesis;
    variants.push_back(
        {kFolarLabel, "midpoint exact", [&c, exact] { return c.render(exact, Method::Folar); }, {}, {}});
    variants.push_back({kFolarLabel,
                        "attenuation thesis",
                        [&c, thesis] { return c.render(thesis, Method::Folar); },
                        {},
                        {}});
    for (double step : steps)
      variants.push_back({"ray-march",
                          "step " + fmt(step, "%g"),
                          [&c, &scene, step] { return c.render(scene, Method::Raymarch, step); },
                          {},
                          {}});
    for (Variant& v : variants) v.image = v.render();  // warm-up; its image is the one scored
    for (int rep = 0; rep < frames; ++rep)
      for (Variant& v : variants) {
        const auto t0 = std::chrono::steady_clock::now();
        v.render();
        v.ms.push_back(secondsSince(t0) * 1e3);
      }
    // Per table set: the thesis variant's and the plus variant's median ms, SSE tau and SSE L.
    std::map<std::string, std::map<std::string, std::array<double, 3>>> byTables;
    std::vector<std::string> tableLabels;  // in the order measured
    for (const Variant& v : variants) {
      const Timing t = summarize(v.ms, 0);
      const Comparison cmp = compareImages(c.convergedOf.at(name), v.image, {"R", "G"}, 1e30);
      auto value = [](const ChannelComparison& ch) { return ch.sse.defined ? ch.sse.value : NAN; };
      auto sse = [&](const ChannelComparison& ch) {
        return ch.sse.defined ? fmt(value(ch)) : std::string("undefined");
      };
      speedCsv << v.method << "," << v.label << "," << name << "," << t.frames << "," << fmt(t.median, "%.3f")
               << "," << fmt(t.min, "%.3f") << "," << fmt(t.max, "%.3f") << "," << sse(cmp.channels[0]) << ","
               << sse(cmp.channels[1]) << "\n";
      if (v.method == "ray-march") continue;
      if (!byTables.count(v.label)) tableLabels.push_back(v.label);
      byTables[v.label][v.method] = {t.median, value(cmp.channels[0]), value(cmp.channels[1])};
    }
    for (const std::string& label : tableLabels) {
      const auto& m = byTables.at(label);
      if (!m.count(kFolarLabel) || !m.count(kPlusLabel)) continue;  // the thesis variant's choices alone
      const std::array<double, 3>&a = m.at(kFolarLabel), &b = m.at(kPlusLabel);
      auto cell = [](double thesis, double plusValue, const char* format, const char* lower,
                     const char* higher) {
        const std::string w = comparedWord(thesis, plusValue);
        return (std::isfinite(thesis) ? fmt(thesis, format) : std::string("undefined")) + " / " +
               (std::isfinite(plusValue) ? fmt(plusValue, format) : std::string("undefined")) + " (plus " +
               (w == "lower"    ? lower
                : w == "higher" ? higher
                                : w.c_str()) +
               ")";
      };
      versus << "| " << name << " | " << label << " | " << cell(a[0], b[0], "%.3f", "faster", "slower")
             << " | " << cell(a[1], b[1], "%.4f", "lower", "higher") << " | "
             << cell(a[2], b[2], "%.4f", "lower", "higher") << " |\n";
    }
    c.log << "speed/accuracy sweep " << name << " (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  }
  std::ostringstream md;
  md << "## Speed against accuracy\n\nGroups 1-3 at sigma 1: FOLAR with ray-mapped textures of several "
        "resolutions "
     << "(light models at " << o.tables.lsm
     << "), with the tables sized to the scene, and with each of its two choices "
     << "(midpoint exact, the thesis's attenuation); FOLAR's plus variant (docs/method.md section 8; its own "
        "series, "
     << "\"" << kPlusLabel
     << "\") with the same tables; the ray-march at several steps. y = normalised SSE against the "
     << "converged march (step " << o.convergedStep << ", log scale), x = median time per frame over "
     << frames
     << " frames (bars: min - max; the variants of a scene take turns frame by frame). One panel per scene "
        "and channel; "
     << "the line joins the Pareto front (no other variant is both faster and more accurate). Numbers: "
     << "`speed_accuracy.csv`.\n\n![speed against accuracy](speed_accuracy.png)\n\nThe two variants with the "
        "same tables "
     << "(\"faster\" / \"lower\" compare the medians and SSE of this run; the frame times share the "
        "machine's load):\n\n"
     << versus.str();
  return {md.str(),
          {{"speed_accuracy.csv", speedCsv.str()}},
          {{"speed", {"speed_accuracy.csv"}, "speed_accuracy.png", {}}}};
}

}  // namespace folar::study
