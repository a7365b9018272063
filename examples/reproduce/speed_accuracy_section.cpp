// Report section: speed against accuracy. FOLAR with ray-mapped textures of several resolutions
// and with each of its two settings (docs/method.md section 4 steps 5 and 10), the ray-march at several steps; SSE against the converged
// march of groups 1-3 at sigma 1, against the time of a frame.
#include <functional>
#include <sstream>

#include "image_compare.h"
#include "study_context.h"
#include "study_util.h"

namespace folar::study {

Section speedAccuracySection(StudyContext& c) {
  const StudyOptions& o = c.options;
  std::ostringstream speedCsv;
  speedCsv << "method,variant,scene,ms,sse_tau,sse_L\n";
  auto timeFrame = [&](const std::function<ImageF()>& render, ImageF& out) {
    out = render();  // warm-up
    const auto t0 = std::chrono::steady_clock::now();
    out = render();
    return secondsSince(t0) * 1e3;
  };
  auto record = [&](const char* method, const std::string& variant, const std::string& name, double ms, const ImageF& img) {
    const Comparison cmp = compareImages(c.convergedOf.at(name), img, {"R", "G"}, 1e30);
    auto sse = [](const ChannelComparison& ch) { return ch.sse.defined ? fmt(ch.sse.value) : std::string("undefined"); };
    speedCsv << method << "," << variant << "," << name << "," << fmt(ms, "%.3f") << "," << sse(cmp.channels[0]) << ","
             << sse(cmp.channels[1]) << "\n";
  };
  std::vector<int> raymapSizes;
  for (int r : {64, 128, 256})
    if (r < o.tables.raymap) raymapSizes.push_back(r);
  raymapSizes.push_back(o.tables.raymap);
  for (const auto& entry : c.scenes) {
    // Named references, not structured bindings: lambdas below capture them (clang 14 cannot
    // capture a structured binding).
    const std::string& name = entry.first;
    const Scene& scene = entry.second;
    if (!c.convergedOf.count(name)) continue;
    ImageF img;
    for (int res : raymapSizes) {
      TableRequest r = c.request;
      r.raymap.resolution = res;
      r.sigmas = {scene.sigma};
      std::ostringstream quiet;
      const TableSet t = ensureTables(o.tablesDir, r, quiet);
      const RaymapSampler rs(t.raymap);
      Samplers local{&rs, {}, {}};
      local.lsm.emplace(scene.sigma, LsmSampler(t.lsm, scene.sigma));
      local.ilsm.emplace(scene.sigma, IlsmSampler(t.ilsm, scene.sigma));
      const double ms = timeFrame([&] { return c.render(scene, local, Method::Folar); }, img);
      record("FOLAR", "raymap " + std::to_string(res), name, ms, img);
    }
    for (int variant = 0; variant < 2; ++variant) {
      Scene v = scene;
      if (variant == 0) v.folar.midpoint = MidpointMode::Exact;
      if (variant == 1) v.folar.attenuation = AttenuationMode::Thesis;
      const double ms = timeFrame([&] { return c.render(v, Method::Folar); }, img);
      record("FOLAR", variant == 0 ? "midpoint exact" : "attenuation thesis", name, ms, img);
    }
    for (double step : {0.04, 0.02, 0.01, 0.005}) {
      const double ms = timeFrame([&] { return c.render(scene, Method::Raymarch, step); }, img);
      record("ray-march", "step " + fmt(step, "%g"), name, ms, img);
    }
    c.log << "speed/accuracy sweep " << name << " (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  }
  std::ostringstream md;
  md << "## Speed against accuracy\n\nGroups 1-3 at sigma 1: FOLAR with ray-mapped textures of several resolutions "
     << "and with each of its two choices (midpoint exact, the thesis's attenuation), the ray-march at several steps; "
     << "y = normalised SSE against the converged march (step " << o.convergedStep << "), x = time per frame. "
     << "Numbers: `speed_accuracy.csv`.\n\n![speed against accuracy](speed_accuracy.png)\n";
  return {md.str(), {{"speed_accuracy.csv", speedCsv.str()}}, {{"speed", "speed_accuracy.csv", "speed_accuracy.png"}}};
}

}  // namespace folar::study
