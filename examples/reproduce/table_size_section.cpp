// Report section: tables sized to the scene ("tables": "auto", precompute/table_sizing.h). FOLAR
// (and, for the light models, the ray-march) rendered with smaller tables against the same render
// with the thesis's, over table resolution, render size, noise and density; whether the rule's
// pick meets the stated bound in every measured case; per shipped scene the rule's tables, their
// error, and the build time and memory they save.
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "ilsm.h"
#include "image_compare.h"
#include "lsm.h"
#include "raymap.h"
#include "scene.h"
#include "study_context.h"
#include "study_util.h"
#include "table_sizing.h"

namespace folar::study {

namespace {

namespace fs = std::filesystem;

// The bound (precompute/table_sizing.h).
constexpr double kBoundSse = 1e-3, kBoundRel = 0.01;

struct Errors {
  double sseTau = NAN, sseL = NAN, relTau = NAN, relL = NAN;
  bool within() const {
    auto ok = [](double v, double b) { return !std::isfinite(v) || v < b; };  // undefined SSE: both constant
    return ok(sseTau, kBoundSse) && ok(sseL, kBoundSse) && relTau < kBoundRel && relL < kBoundRel;
  }
};

Errors errors(const ImageF& reference, const ImageF& image) {
  Errors e;
  const NormalisedSse t = normalisedSse(reference.channels[0], image.channels[0], {});
  const NormalisedSse l = normalisedSse(reference.channels[1], image.channels[1], {});
  if (t.defined) e.sseTau = t.value;
  if (l.defined) e.sseL = l.value;
  double maxT = 0, maxL = 0, dT = 0, dL = 0;
  for (size_t i = 0; i < reference.channels[0].size(); ++i) {
    maxT = std::max(maxT, double(std::fabs(reference.channels[0][i])));
    maxL = std::max(maxL, double(std::fabs(reference.channels[1][i])));
    dT = std::max(dT, double(std::fabs(reference.channels[0][i] - image.channels[0][i])));
    dL = std::max(dL, double(std::fabs(reference.channels[1][i] - image.channels[1][i])));
  }
  e.relTau = maxT > 0 ? dT / maxT : 0;
  e.relL = maxL > 0 ? dL / maxL : 0;
  return e;
}

// Table sets by (fog, raymap, light resolution, sigma), built or read from the study's cache.
class TableCache {
 public:
  explicit TableCache(const StudyContext& c) : c_(c) {}
  const FrameTables& get(const FogParams& fog, int raymap, int light, double sigma) {
    const auto key = std::make_tuple(fog.alpha, fog.s0, raymap, light, sigma);
    auto it = sets_.find(key);
    if (it == sets_.end()) {
      auto e = std::make_unique<Entry>();
      TableRequest r;
      r.raymap.fog = fog;
      r.raymap.resolution = raymap;
      r.lsm.resolution = r.ilsm.resolution = light;
      r.sigmas = {sigma};
      r.threads = c_.options.threads;
      r.quiet = true;
      std::ostringstream quiet;
      e->set = ensureTables(c_.options.tablesDir, r, quiet);
      e->raymap = std::make_unique<RaymapSampler>(e->set.raymap);
      e->lsm = std::make_unique<LsmSampler>(e->set.lsm, sigma);
      e->ilsm = std::make_unique<IlsmSampler>(e->set.ilsm, sigma);
      e->tables = {e->raymap.get(), e->lsm.get(), e->ilsm.get()};
      it = sets_.emplace(key, std::move(e)).first;
    }
    return it->second->tables;
  }
  void clear() { sets_.clear(); }

 private:
  struct Entry {
    TableSet set;
    std::unique_ptr<RaymapSampler> raymap;
    std::unique_ptr<LsmSampler> lsm;
    std::unique_ptr<IlsmSampler> ilsm;
    FrameTables tables;
  };
  const StudyContext& c_;
  std::map<std::tuple<float, float, int, int, double>, std::unique_ptr<Entry>> sets_;
};

ImageF renderWith(const StudyContext& c, const Scene& s, const FrameTables& t, Method m) {
  return renderViews(s, {monoView(s)}, m, t, 0.01, c.options.threads).front();
}

// Builds a table set in memory (no cache) and returns its build time and size.
struct Built {
  double raymapSeconds = 0, lightSeconds = 0, raymapBytes = 0, lightBytes = 0;
};
Built buildTimed(const FogParams& fog, int raymap, int light, double sigma, int threads, bool withRaymap) {
  Built b;
  RaymapParams rp;
  rp.fog = fog;
  rp.resolution = raymap;
  if (withRaymap) {
    const auto t0 = std::chrono::steady_clock::now();
    const RaymapTable t = buildRaymap(rp, {threads, nullptr});
    b.raymapSeconds = secondsSince(t0);
    for (const auto& ch : t.channels) b.raymapBytes += 4.0 * ch.size();
  }
  LsmParams lp;
  lp.resolution = light;
  IlsmParams ip;
  ip.resolution = light;
  ip.lsm = lp;
  const auto t0 = std::chrono::steady_clock::now();
  std::map<double, LsmRow> rows;
  const LsmTable l = buildLsm(lp, sigmaSamplesFor({sigma}, light), {threads, nullptr}, &rows);
  const IlsmTable i = buildIlsm(ip, sigmaSamplesFor({sigma}, light), {threads, nullptr}, &rows);
  b.lightSeconds = secondsSince(t0);
  for (const auto& it : l.iterates) b.lightBytes += 4.0 * it.size();
  b.lightBytes += 4.0 * l.total.size() + 4.0 * i.lnL.size();
  return b;
}

std::string list(const std::vector<int>& v) {
  std::string out;
  for (int x : v) out += (out.empty() ? "" : ", ") + std::to_string(x);
  return out;
}

}  // namespace

Section tableSizeSection(StudyContext& c) {
  const StudyOptions& o = c.options;
  Findings& f = c.findings;
  // The reference: the study's tables (by default the thesis's 512 / 256 / 256); the grids and
  // render sizes below are cut to stay under it and within 4 times the report's render size.
  TableResolutions thesis;
  thesis.raymap = o.tables.raymap, thesis.lsm = o.tables.lsm, thesis.ilsm = o.tables.ilsm;
  auto below = [](std::vector<int> v, int limit) {
    std::vector<int> out;
    for (int x : v)
      if (x < limit) out.push_back(x);
    if (out.empty()) out.push_back(std::max(4, limit / 2));
    return out;
  };
  auto upTo = [](std::vector<int> v, int limit) {
    std::vector<int> out;
    for (int x : v)
      if (x <= limit) out.push_back(x);
    if (out.empty()) out.push_back(limit);
    return out;
  };
  const int maxSize = 4 * c.size;
  // The rule's pick, never above the reference (a tiny test run's reference is smaller than it).
  auto pickOf = [&](const Scene& s) {
    TableResolutions t = resolvedTables(s);
    t.raymap = std::min(t.raymap, thesis.raymap), t.lsm = std::min(t.lsm, thesis.lsm),
    t.ilsm = std::min(t.ilsm, thesis.ilsm);
    return t;
  };
  std::vector<std::pair<std::string, Scene>> groups;
  for (const char* n : {"group1-sigma1", "group2-sigma1", "group3-sigma1"})
    if (const Scene* s = c.scene(n)) groups.emplace_back(n, *s);
  if (groups.empty())
    return {"## Tables sized to the scene\n\nNot run: groups 1-3 at sigma 1 are missing.\n", {}, {}};
  TableCache cache(c);
  int passes = 0, cases = 0, atReference = 0;
  std::ostringstream failures;
  auto check = [&](bool ok, const std::string& what) {
    ++cases;
    if (ok)
      ++passes;
    else
      failures << (failures.tellp() ? "; " : "") << what;
  };
  // 1. Ray-mapped textures: resolution x render size x noise, light models at the thesis's 256.
  struct Fog {
    double alpha, s0;
    std::vector<int> sizes, grid;
  };
  const std::vector<int> fullGrid = below({16, 24, 32, 48, 64, 96, 128, 192, 256, 384}, thesis.raymap);
  const std::vector<int> noiseGrid = below({32, 48, 64, 96, 128, 192, 256}, thesis.raymap);
  const std::vector<int> noiseSizes = upTo({32, 128}, maxSize);
  std::vector<Fog> fogs = {{1, 1,
                            upTo(o.full ? std::vector<int>{8, 16, 32, 64, 128, 256, 512, 1024, 2048}
                                        : std::vector<int>{8, 16, 32, 64, 128, 256, 512, 1024},
                                 2 * maxSize),
                            fullGrid},
                           {0, 1, noiseSizes, noiseGrid},
                           {1, 2, noiseSizes, noiseGrid},
                           {1, 4, noiseSizes, [&] {
                              std::vector<int> g = noiseGrid;
                              if (384 < thesis.raymap) g.push_back(384);
                              return g;
                            }()}};
  if (o.full) fogs.push_back({0.5, 1, noiseSizes, noiseGrid});
  std::ostringstream raymapCsv;
  raymapCsv << "alpha,s0,size,scene,resolution,sse_tau,sse_L,rel_tau,rel_L,rule_resolution\n";
  for (const Fog& fog : fogs) {
    for (const auto& [name, base] : groups)
      for (int size : fog.sizes) {
        Scene s = base;
        s.width = s.height = size;
        s.fog.alpha = float(fog.alpha), s.fog.s0 = float(fog.s0);
        s.tables.automatic = true;
        const int pick = pickOf(s).raymap;
        if (pick >= thesis.raymap) check(true, ""), ++atReference;  // the reference itself: no difference
        const ImageF ref =
            renderWith(c, s, cache.get(s.fog, thesis.raymap, thesis.lsm, s.sigma), Method::Folar);
        for (int n : fog.grid) {
          const Errors e =
              errors(ref, renderWith(c, s, cache.get(s.fog, n, thesis.lsm, s.sigma), Method::Folar));
          raymapCsv << fmt(fog.alpha, "%g") << "," << fmt(fog.s0, "%g") << "," << size << "," << name << ","
                    << n << "," << num(e.sseTau, "%.3g") << "," << num(e.sseL, "%.3g") << ","
                    << num(e.relTau, "%.3g") << "," << num(e.relL, "%.3g") << "," << pick << "\n";
          if (n == pick)
            check(e.within(), name + " " + std::to_string(size) + "^2 alpha " + fmt(fog.alpha, "%g") +
                                  " s0 " + fmt(fog.s0, "%g") + ": raymap " + std::to_string(n) +
                                  " gives max rel tau " + num(e.relTau, "%.3g"));
        }
      }
    cache.clear();
    c.log << "table sizes: raymap, noise alpha " << fog.alpha << " s0 " << fog.s0 << " ("
          << fmt(c.elapsed(), "%.1f") << " s)\n";
  }
  // 2. Light models: resolution x density x render size (FOLAR; the ray-march at 64^2), ray-mapped
  // textures at the thesis's 512.
  std::ostringstream lightCsv;
  lightCsv << "method,sigma,size,scene,resolution,sse_tau,sse_L,rel_tau,rel_L,rule_resolution\n";
  const std::vector<int> lightGrid = below({32, 48, 64, 96, 128, 192}, thesis.lsm);
  const std::vector<int> lightSizes = upTo({32, 512}, maxSize);
  const int marchSize = std::min(64, c.size);
  for (double sigma : {0.2, 1.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    for (const auto& [name, base] : groups)
      for (const auto& [m, size] : [&] {
             std::vector<std::pair<Method, int>> v;
             for (int sz : lightSizes) v.emplace_back(Method::Folar, sz);
             v.emplace_back(Method::Raymarch, marchSize);
             return v;
           }()) {
        Scene s = base;
        s.width = s.height = size;
        s.sigma = sigma;
        s.tables.automatic = true;
        const int pick = pickOf(s).lsm;
        if (pick >= thesis.lsm) check(true, ""), ++atReference;
        {
          const ImageF ref = renderWith(c, s, cache.get(s.fog, thesis.raymap, thesis.lsm, sigma), m);
          for (int n : lightGrid) {
            const Errors e = errors(ref, renderWith(c, s, cache.get(s.fog, thesis.raymap, n, sigma), m));
            lightCsv << (m == Method::Folar ? "FOLAR" : "ray-march") << "," << fmt(sigma, "%g") << "," << size
                     << "," << name << "," << n << "," << num(e.sseTau, "%.3g") << "," << num(e.sseL, "%.3g")
                     << "," << num(e.relTau, "%.3g") << "," << num(e.relL, "%.3g") << "," << pick << "\n";
            if (n == pick)
              check(e.within(), std::string(m == Method::Folar ? "FOLAR " : "ray-march ") + name + " " +
                                    std::to_string(size) + "^2 sigma " + fmt(sigma, "%g") +
                                    ": light models " + std::to_string(n) + " give max rel L " +
                                    num(e.relL, "%.3g"));
          }
        }
      }
    cache.clear();
  }
  c.log << "table sizes: light models (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  f.rulePasses = passes, f.ruleCases = cases, f.ruleFailures = failures.str();
  // 3. The shipped scenes at their own size: the rule's tables against the thesis's, build time
  // and memory (each table set built once in memory, timed; a scene's time is its ray-mapped
  // textures plus its density's light models).
  std::vector<std::pair<std::string, Scene>> shipped;
  for (const auto& e : fs::directory_iterator(o.scenesDir))
    if (e.path().extension() == ".json") {
      Scene s = loadScene(e.path().string());
      if (!s.tables.automatic) continue;  // the file sets its tables
      shipped.emplace_back(e.path().stem().string(), s);
    }
  std::sort(shipped.begin(), shipped.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::map<std::tuple<float, float, int>, Built> raymapBuilt;
  std::map<std::pair<double, int>, Built> lightBuilt;
  auto built = [&](const FogParams& fog, int raymap, int light, double sigma) {
    const auto rk = std::make_tuple(fog.alpha, fog.s0, raymap);
    if (!raymapBuilt.count(rk)) raymapBuilt[rk] = buildTimed(fog, raymap, 4, 1.0, o.threads, true);
    if (!lightBuilt.count({sigma, light}))
      lightBuilt[{sigma, light}] = buildTimed(fog, 4, light, sigma, o.threads, false);
    Built b = lightBuilt[{sigma, light}];
    b.raymapSeconds = raymapBuilt[rk].raymapSeconds, b.raymapBytes = raymapBuilt[rk].raymapBytes;
    return b;
  };
  std::ostringstream sceneCsv, sceneTable;
  sceneCsv << "scene,size,footprint_px,raymap,light,sse_tau,sse_L,rel_tau,rel_L,within_bound,build_s_auto,"
              "build_s_thesis,"
              "memory_mb_auto,memory_mb_thesis\n";
  sceneTable << "| scene | size | largest particle (px) | tables (raymap / LSM and ILSM) | SSE tau | SSE L | "
                "max rel tau | "
                "max rel L | within the bound | build s: auto / thesis | memory MB: auto / thesis |\n"
             << "| --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | --- | ---: | ---: |\n";
  double worstTau = 0, worstL = 0, sumAutoS = 0, sumFullS = 0, sumAutoB = 0, sumFullB = 0;
  int scenesWithin = 0, scenesRendered = 0;
  for (const auto& [name, s] : shipped) {
    const TableResolutions t = pickOf(s);
    const TableNeeds needs = tableNeeds(s);
    Errors e;
    Scene shown = s;
    shown.width = std::min(s.width, maxSize), shown.height = std::min(s.height, maxSize);
    if (!s.stereo) {
      const ImageF ref =
          renderWith(c, shown, cache.get(s.fog, thesis.raymap, thesis.lsm, s.sigma), Method::Folar);
      e = errors(ref, renderWith(c, shown, cache.get(s.fog, t.raymap, t.lsm, s.sigma), Method::Folar));
      worstTau = std::max(worstTau, e.relTau), worstL = std::max(worstL, e.relL);
      scenesWithin += e.within();
      ++scenesRendered;
    }
    cache.clear();
    const Built a = built(s.fog, t.raymap, t.lsm, s.sigma),
                full = built(s.fog, thesis.raymap, thesis.lsm, s.sigma);
    const double as = a.raymapSeconds + a.lightSeconds, fs_ = full.raymapSeconds + full.lightSeconds;
    const double ab = (a.raymapBytes + a.lightBytes) / 1e6, fb = (full.raymapBytes + full.lightBytes) / 1e6;
    sumAutoS += as, sumFullS += fs_, sumAutoB += ab, sumFullB += fb;
    const std::string within = s.stereo ? "(stereo: not rendered)" : e.within() ? "yes" : "**no**";
    sceneCsv << name << "," << shown.width << "," << fmt(needs.footprintPx, "%.0f") << "," << t.raymap << ","
             << t.lsm << "," << num(e.sseTau, "%.3g") << "," << num(e.sseL, "%.3g") << ","
             << num(e.relTau, "%.3g") << "," << num(e.relL, "%.3g") << ","
             << (s.stereo     ? ""
                 : e.within() ? "1"
                              : "0")
             << "," << fmt(as, "%.3f") << "," << fmt(fs_, "%.3f") << "," << fmt(ab, "%.3f") << ","
             << fmt(fb, "%.3f") << "\n";
    sceneTable << "| " << name << " | " << shown.width << " | " << fmt(needs.footprintPx, "%.0f") << " | "
               << t.raymap << " / " << t.lsm << " | " << num(e.sseTau, "%.2g") << " | " << num(e.sseL, "%.2g")
               << " | " << num(e.relTau, "%.3f") << " | " << num(e.relL, "%.3f") << " | " << within << " | "
               << fmt(as, "%.2f") << " / " << fmt(fs_, "%.2f") << " | " << fmt(ab, "%.2f") << " / "
               << fmt(fb, "%.1f") << " |\n";
  }
  c.log << "table sizes: shipped scenes (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  if (!shipped.empty()) {
    const TableResolutions t = pickOf(shipped.front().second);
    f.autoRaymap = t.raymap, f.autoLight = t.lsm;
  }
  f.autoWorstRelTau = worstTau, f.autoWorstRelL = worstL;
  const Built fullOne = built(groups.front().second.fog, thesis.raymap, thesis.lsm, 1.0);
  const TableResolutions g1 = pickOf([&] {
    Scene s = groups.front().second;
    s.tables.automatic = true;
    return s;
  }());
  const Built autoOne = built(groups.front().second.fog, g1.raymap, g1.lsm, 1.0);
  f.buildFullSeconds = fullOne.raymapSeconds + fullOne.lightSeconds;
  f.buildAutoSeconds = autoOne.raymapSeconds + autoOne.lightSeconds;
  f.memoryFullBytes = fullOne.raymapBytes + fullOne.lightBytes;
  f.memoryAutoBytes = autoOne.raymapBytes + autoOne.lightBytes;
  std::ostringstream md;
  md << "## Tables sized to the scene\n\nA scene file without a `tables` section (or with `\"tables\": "
        "\"auto\"`) gets "
     << "the resolutions of precompute/table_sizing.h: ray-mapped textures min(64 (1 + alpha s0), 8 P) "
        "rounded up on the "
     << "grid 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512 (P: the largest particle's diameter on screen "
        "in pixels), "
     << "light models (LSM and ILSM) 128 for sigma <= 5, 192 for sigma <= 50, else 256. The bound: against "
        "the same "
     << "render with the thesis's tables (512^2, 256^2, 256^3), SSE(tau) and SSE(L) below "
     << fmt(kBoundSse, "%g") << " and the largest per-pixel difference of tau and of L below "
     << fmt(100 * kBoundRel, "%g")
     << "% of that image's largest value.\n\nMeasured here: each table varied alone (the others at the "
        "thesis's "
     << "resolution), FOLAR on groups 1-3; the ray-mapped textures at render sizes "
     << list(fogs.front().sizes) << " with the thesis's noise and at " << list(noiseSizes)
     << " with other noise amplitudes and frequencies; the light "
     << "models at densities 0.2-100 for FOLAR (" << list(lightSizes) << ") and the ray-march (" << marchSize
     << "). **The rule's pick is within the bound in " << passes << " of " << cases << " measured cases**"
     << (atReference ? " (" + std::to_string(atReference) + " of them pick the reference tables themselves)"
                     : std::string())
     << (failures.tellp() ? " (outside: " + failures.str() + ")" : "") << ". Numbers: "
     << "`table_raymap.csv`, `table_light.csv`, `table_scenes.csv`.\n\n![error against table "
        "resolution](tables.png)\n\n"
     << "The shipped scenes at their own size, FOLAR with the rule's tables against the thesis's ("
     << scenesWithin << " of the " << scenesRendered
     << " rendered within the bound; the stereo scenes are not rendered here). Build time: each table "
     << "built once in memory with " << o.threads
     << " thread(s), a scene's being its ray-mapped textures plus its "
     << "density's light models; memory: the tables as held (the light models only at the two density "
        "samples the scene "
     << "reads).\n\n"
     << sceneTable.str() << "\nOver these " << shipped.size() << " scenes: build " << fmt(sumAutoS, "%.1f")
     << " s against " << fmt(sumFullS, "%.1f") << " s, memory " << fmt(sumAutoB, "%.1f") << " MB against "
     << fmt(sumFullB, "%.1f") << " MB (each scene counted with its own ray-mapped textures).\n";
  Section sec{md.str(),
              {{"table_raymap.csv", raymapCsv.str()},
               {"table_light.csv", lightCsv.str()},
               {"table_scenes.csv", sceneCsv.str()}},
              {}};
  sec.charts.push_back({"tables", {"table_raymap.csv", "table_light.csv"}, "tables.png", {}});
  return sec;
}

}  // namespace folar::study
