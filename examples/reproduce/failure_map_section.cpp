// Report section: where each method fails. FOLAR (both attenuations, both midpoints, and its plus
// variant) and the step-0.01 ray-march against the converged march, over view directions on a Fibonacci
// sphere around Group 1's particle and over the laser's angle to the view and offset from the particle's
// centre; which pixels carry the error (beam core, off the chord) and the thesis attenuation's
// exponent, per case; the plus variant's per-view SSE beside the thesis variant's and the march's,
// with their statistics; the worst cases' images; overlapping particles; the reference's own
// convergence. Every case's converged march is rendered once and scores every method.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "icosahedron.h"
#include "image_compare.h"
#include "image_preview.h"
#include "plus_targets.h"
#include "study_context.h"
#include "study_util.h"

namespace folar::study {

namespace {

struct MethodSpec {
  std::string label, file;  // report label, file-name stem
  Method method;
  FolarSettings folar;  // FOLAR's variant and the thesis variant's two choices (the plus variant has neither)
  Scene applied(Scene s) const {
    s.folar = folar;
    return s;
  }
};
const std::vector<MethodSpec>& methods() {
  using M = MidpointMode;
  using A = AttenuationMode;
  static const std::vector<MethodSpec> m = {
      {kFolarLabel, "folar", Method::Folar, {M::Fragment, A::Scaled, FolarVariant::Thesis}},
      {kPlusLabel, "folar-plus", Method::Folar, {M::Fragment, A::Scaled, FolarVariant::Plus}},
      {"FOLAR midpoint exact", "folar-exact", Method::Folar, {M::Exact, A::Scaled, FolarVariant::Thesis}},
      {"FOLAR thesis attenuation",
       "folar-thesis",
       Method::Folar,
       {M::Fragment, A::Thesis, FolarVariant::Thesis}},
      {"FOLAR thesis attenuation + midpoint exact",
       "folar-thesis-exact",
       Method::Folar,
       {M::Exact, A::Thesis, FolarVariant::Thesis}},
      {"ray-march step 0.01", "raymarch", Method::Raymarch, {}}};
  return m;
}
// The methods of the plus variant's comparison: the thesis variant, the plus variant, the march.
const char* const kCompared[] = {kFolarLabel, kPlusLabel, "ray-march step 0.01"};
size_t methodIndex(const std::string& label) {
  for (size_t m = 0; m < methods().size(); ++m)
    if (methods()[m].label == label) return m;
  throw std::logic_error("failure map: no method " + label);
}

// One case (a view or a laser placement) scored for one method.
struct Score {
  double sseTau = NAN, sseL = NAN, sseLnL = NAN, shareCore = NAN, shareOff = NAN;
};
struct Case {
  std::string id;  // "view 12" or "laser 30 deg, offset 0.45"
  Scene scene;     // at the map size
  double angleLaser = NAN, angleGroup = NAN, offset = NAN;
  // Of the pixels with a chord: beam core, off the chord, and where the thesis attenuation differs
  // from the default by more than a factor e (|sigma lambda_max (1 - s)| > 1).
  double coreFraction = NAN, offFraction = NAN, attenuationFraction = NAN;
  std::vector<Score> scores;  // per method
};

double degrees(double radians) { return radians * 180 / std::numbers::pi; }

Score score(const ImageF& reference, const ImageF& image, const std::vector<uint8_t>& core,
            const std::vector<uint8_t>& off) {
  const Comparison cmp = compareImages(reference, image, {"R", "G", "B"}, 1e30);
  Score s;
  s.sseTau = cmp.channels[0].sse.defined ? cmp.channels[0].sse.value : NAN;
  s.sseL = cmp.channels[1].sse.defined ? cmp.channels[1].sse.value : NAN;
  s.sseLnL = cmp.channels[2].sse.defined ? cmp.channels[2].sse.value : NAN;
  s.shareCore = sseShare(reference, image, 1, core);
  s.shareOff = sseShare(reference, image, 1, off);
  return s;
}

// Scores every method on the case (its scene at the map size) against the converged march.
void scoreCase(StudyContext& c, Case& k) {
  const PixelGeometry g = pixelGeometry(k.scene);
  std::vector<uint8_t> core(g.distance.size()), off(g.distance.size());
  int64_t chord = 0, nCore = 0, nOff = 0, nAtt = 0;
  for (size_t i = 0; i < g.distance.size(); ++i) {
    if (!std::isfinite(g.distance[i])) continue;
    ++chord;
    core[i] = g.distance[i] < kBeamCore;
    off[i] = !g.inside[i];
    nCore += core[i], nOff += off[i];
    nAtt += std::fabs(g.attenuationExp[i] * (1 - g.sine[i])) > 1;
  }
  k.coreFraction = chord ? double(nCore) / chord : NAN;
  k.offFraction = chord ? double(nOff) / chord : NAN;
  k.attenuationFraction = chord ? double(nAtt) / chord : NAN;
  const ImageF reference = c.render(k.scene, Method::Raymarch, c.options.convergedStep);
  for (const MethodSpec& m : methods())
    k.scores.push_back(score(reference, c.render(m.applied(k.scene), m.method, 0.01), core, off));
}

// Group 1's scene seen along dir from 1.73 away.
Scene viewAlong(const Scene& base, const Vec3d& dir, int size) {
  Scene sc = base;
  sc.width = sc.height = size;
  sc.camera = makeCameraBasis(dir * -1.73, dir, std::fabs(dir.y) > 0.99 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0});
  return sc;
}

// Group 1's camera; the laser at `angle` degrees to the view direction (pointing back towards the
// eye at 0, as in Group 3), passing `offset` (units of R) from the particle's centre along the
// camera's right, starting 3 units before the particle so that it crosses the whole fog.
Scene laserPlaced(const Scene& base, double angle, double offset, int size) {
  Scene sc = base;
  sc.width = sc.height = size;
  const double a = angle * std::numbers::pi / 180;
  const Vec3d f(sc.camera.forward), u(sc.camera.up), r(sc.camera.right);
  const Vec3d dir = f * -std::cos(a) + u * std::sin(a);
  const Vec3d through = Vec3d(sc.particles.front().center) + r * offset;
  sc.laser = makeLaserFrame(through - dir * 3.0, dir);
  return sc;
}

// Summary of one method over cases: failing cases, medians, and the angles where it fails.
MapSummary summarise(const std::vector<Case>& cases, size_t m) {
  MapSummary s;
  std::vector<double> tau, L, lnL;
  for (const Case& k : cases) {
    const Score& sc = k.scores[m];
    if (std::isfinite(sc.sseTau)) tau.push_back(sc.sseTau);
    if (std::isfinite(sc.sseLnL)) lnL.push_back(sc.sseLnL);
    if (!std::isfinite(sc.sseL)) continue;
    ++s.cases;
    L.push_back(sc.sseL);
    if (sc.sseL >= kFailSse) {
      ++s.failing;
      s.maxAngleFailing =
          std::isfinite(s.maxAngleFailing) ? std::max(s.maxAngleFailing, k.angleLaser) : k.angleLaser;
    } else {
      s.minAngleOk = std::isfinite(s.minAngleOk) ? std::min(s.minAngleOk, k.angleLaser) : k.angleLaser;
    }
  }
  s.medianTau = median(tau), s.medianL = median(L);
  s.p90L = percentile(L, 0.9), s.maxL = percentile(L, 1.0);
  s.medianLnL = median(lnL), s.p90LnL = percentile(lnL, 0.9);
  return s;
}

// Where a method breaks and what the pixels say, from its cases (both maps).
std::string whyLine(const std::vector<Case>& all, size_t m) {
  // Its failing cases, or (if none fail) its worst tenth, against the rest.
  std::vector<const Case*> ranked;
  for (const Case& k : all)
    if (std::isfinite(k.scores[m].sseL)) ranked.push_back(&k);
  if (ranked.empty()) return "no case had a defined SSE(L).";
  std::sort(ranked.begin(), ranked.end(),
            [m](const Case* a, const Case* b) { return a->scores[m].sseL > b->scores[m].sseL; });
  size_t bad = 0;
  while (bad < ranked.size() && ranked[bad]->scores[m].sseL >= kFailSse) ++bad;
  const bool failing = bad > 0;
  if (!failing) bad = std::max<size_t>(1, ranked.size() / 10);
  auto meanOf = [&](size_t from, size_t to, const std::function<double(const Case&)>& get) {
    double s = 0;
    int n = 0;
    for (size_t i = from; i < to; ++i)
      if (std::isfinite(get(*ranked[i]))) s += get(*ranked[i]), ++n;
    return n ? s / n : NAN;
  };
  const size_t n = ranked.size();
  std::ostringstream out;
  out << (failing ? "in its " + std::to_string(bad) + " failing cases"
                  : "in its worst " + std::to_string(bad) + " cases (none fails)")
      << " (SSE(L) " << num(ranked[bad - 1]->scores[m].sseL, "%.2f") << " - "
      << num(ranked[0]->scores[m].sseL, "%.2f") << ") against the other " << (n - bad)
      << ": share of the SSE(L) from beam-core pixels (chord within " << fmt(kBeamCore, "%g")
      << " of the laser) "
      << num(meanOf(0, bad, [m](const Case& k) { return k.scores[m].shareCore; }), "%.2f") << " vs "
      << num(meanOf(bad, n, [m](const Case& k) { return k.scores[m].shareCore; }), "%.2f") << " (they are "
      << num(meanOf(0, bad, [](const Case& k) { return k.coreFraction; }), "%.3f") << " vs "
      << num(meanOf(bad, n, [](const Case& k) { return k.coreFraction; }), "%.3f")
      << " of the pixels); from pixels "
      << "whose point nearest the laser is off the chord "
      << num(meanOf(0, bad, [m](const Case& k) { return k.scores[m].shareOff; }), "%.2f") << " vs "
      << num(meanOf(bad, n, [m](const Case& k) { return k.scores[m].shareOff; }), "%.2f") << " (they are "
      << num(meanOf(0, bad, [](const Case& k) { return k.offFraction; }), "%.2f") << " vs "
      << num(meanOf(bad, n, [](const Case& k) { return k.offFraction; }), "%.2f")
      << " of the pixels); pixels where the thesis attenuation differs from the default by more than a "
         "factor e "
      << num(meanOf(0, bad, [](const Case& k) { return k.attenuationFraction; }), "%.3f") << " vs "
      << num(meanOf(bad, n, [](const Case& k) { return k.attenuationFraction; }), "%.3f")
      << "; view-laser angle " << num(meanOf(0, bad, [](const Case& k) { return k.angleLaser; }), "%.0f")
      << " vs " << num(meanOf(bad, n, [](const Case& k) { return k.angleLaser; }), "%.0f")
      << " degrees on average.";
  return out.str();
}

}  // namespace

Section failureMapSection(StudyContext& c) {
  const StudyOptions& o = c.options;
  Findings& f = c.findings;
  const Scene* base = c.scene("group1-sigma1");
  if (!base)
    return {"## Where each method fails\n\nNot run: group1-sigma1 is missing from " + o.scenesDir + ".\n",
            {},
            {}};
  const Vec3d laserDir(base->laser.ez);
  // Map 1: view directions.
  std::vector<Case> views;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < o.mapDirections; ++k) {
    const double y = 1.0 - 2.0 * (k + 0.5) / o.mapDirections, rad = std::sqrt(std::max(0.0, 1 - y * y));
    const Vec3d dir{std::cos(golden * k) * rad, y, std::sin(golden * k) * rad};
    Case cs;
    cs.id = "view " + std::to_string(k) + " (" + fmt(dir.x, "%.3f") + ", " + fmt(dir.y, "%.3f") + ", " +
            fmt(dir.z, "%.3f") + ")";
    cs.scene = viewAlong(*base, dir, o.mapSize);
    cs.angleGroup = 180;
    for (const Vec3f& n : icosahedronVertices())
      cs.angleGroup = std::min(cs.angleGroup, degrees(std::acos(std::clamp(dot(dir, Vec3d(n)), -1.0, 1.0))));
    cs.angleLaser = degrees(std::acos(std::clamp(std::fabs(dot(dir, laserDir)), 0.0, 1.0)));
    scoreCase(c, cs);
    views.push_back(std::move(cs));
  }
  c.log << "failure map, views: " << views.size() << " (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  // Map 2: the laser's angle to the view and offset from the centre.
  std::vector<Case> lasers;
  const std::vector<double> angles = {0, 5, 10, 20, 30, 45, 60, 75, 90},
                            offsets = {0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9};
  if (o.mapDirections > 0)
    for (double a : angles)
      for (double off : offsets) {
        Case cs;
        cs.id = "laser at " + fmt(a, "%g") + " deg, offset " + fmt(off, "%g");
        cs.scene = laserPlaced(*base, a, off, o.mapSize);
        cs.angleLaser = a, cs.offset = off;
        scoreCase(c, cs);
        lasers.push_back(std::move(cs));
      }
  c.log << "failure map, laser placements: " << lasers.size() << " (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  const std::vector<MethodSpec>& ms = methods();
  std::ostringstream viewCsv, laserCsv;
  viewCsv << "view,x,y,z,angle_group_deg,angle_laser_deg,method,sse_tau,sse_L,share_core,share_off_chord,"
             "share_attenuation_differs,sse_lnL\n";
  laserCsv << "angle_deg,offset,method,sse_tau,sse_L,share_core,share_off_chord,share_attenuation_differs,"
              "sse_lnL\n";
  for (size_t v = 0; v < views.size(); ++v) {
    const Case& k = views[v];
    const Vec3d d = Vec3d(k.scene.camera.forward);
    for (size_t m = 0; m < ms.size(); ++m)
      viewCsv << v << "," << fmt(d.x) << "," << fmt(d.y) << "," << fmt(d.z) << ","
              << fmt(k.angleGroup, "%.2f") << "," << fmt(k.angleLaser, "%.2f") << "," << ms[m].label << ","
              << num(k.scores[m].sseTau, "%.6g") << "," << num(k.scores[m].sseL, "%.6g") << ","
              << num(k.scores[m].shareCore) << "," << num(k.scores[m].shareOff) << ","
              << num(k.attenuationFraction) << "," << num(k.scores[m].sseLnL, "%.6g") << "\n";
  }
  for (const Case& k : lasers)
    for (size_t m = 0; m < ms.size(); ++m)
      laserCsv << fmt(k.angleLaser, "%g") << "," << fmt(k.offset, "%g") << "," << ms[m].label << ","
               << num(k.scores[m].sseTau, "%.6g") << "," << num(k.scores[m].sseL, "%.6g") << ","
               << num(k.scores[m].shareCore) << "," << num(k.scores[m].shareOff) << ","
               << num(k.attenuationFraction) << "," << num(k.scores[m].sseLnL, "%.6g") << "\n";
  // Summaries per method, the bands, and each method's worst cases with images.
  std::ostringstream summary, bands, groupBands, worst, why;
  summary << "| method | view directions failing (SSE(L) >= " << fmt(kFailSse, "%g")
          << ") | laser placements failing | "
             "median SSE tau (views) | median SSE L (views) | median SSE L (laser placements) | largest "
             "view-laser angle "
             "among failing views |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (size_t m = 0; m < ms.size(); ++m) {
    const MapSummary sv = summarise(views, m), sl = summarise(lasers, m);
    f.viewMap[ms[m].label] = sv, f.laserMap[ms[m].label] = sl;
    summary << "| " << ms[m].label << " | " << sv.failing << " of " << sv.cases << " | " << sl.failing
            << " of " << sl.cases << " | " << num(sv.medianTau) << " | " << num(sv.medianL) << " | "
            << num(sl.medianL) << " | " << (sv.failing ? fmt(sv.maxAngleFailing, "%.1f") : std::string("-"))
            << " |\n";
  }
  // The plus variant beside the thesis variant and the step-0.01 march: each map's statistics, and
  // the plus variant against the thesis variant case by case.
  std::ostringstream versus, perCase;
  versus << "| map | method | cases | failing | median SSE L | 90th percentile SSE L | max SSE L | median "
            "SSE ln L | "
            "90th percentile SSE ln L | median SSE tau |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | "
            "---: | ---: | ---: |\n";
  for (const auto& [mapName, map] :
       {std::pair<const char*, const std::map<std::string, MapSummary>*>{"view directions", &f.viewMap},
        {"laser placements", &f.laserMap}})
    for (const char* label : kCompared) {
      const MapSummary& sm = map->at(label);
      const char* g = "%.4g";  // the plus variant's errors reach below 1e-3
      versus << "| " << mapName << " | " << label << " | " << sm.cases << " | " << sm.failing << " | "
             << num(sm.medianL, g) << " | " << num(sm.p90L, g) << " | " << num(sm.maxL, g) << " | "
             << num(sm.medianLnL, g) << " | " << num(sm.p90LnL, g) << " | " << num(sm.medianTau, g) << " |\n";
    }
  {
    const size_t t = methodIndex(kFolarLabel), p = methodIndex(kPlusLabel);
    for (const auto& [mapName, cases] :
         {std::pair<const char*, const std::vector<Case>*>{"view directions", &views},
          {"laser placements", &lasers}}) {
      int lower = 0, higher = 0, equal = 0, halved = 0, both = 0;
      for (const Case& k : *cases) {
        const double a = k.scores[t].sseL, b = k.scores[p].sseL;
        if (!std::isfinite(a) || !std::isfinite(b)) continue;
        ++both;
        lower += b<a, higher += b> a, equal += b == a, halved += b <= 0.5 * a;
      }
      perCase << "- " << mapName << ": of the " << both
              << " cases where both have an SSE(L), the plus variant's is lower in " << lower
              << ", higher in " << higher << ", equal in " << equal
              << "; at most half the thesis variant's in " << halved << ".\n";
    }
  }
  if (f.viewMap.count("FOLAR thesis attenuation") && f.viewMap["FOLAR thesis attenuation"].cases)
    f.viewSphereFailFraction =
        double(f.viewMap["FOLAR thesis attenuation"].failing) / f.viewMap["FOLAR thesis attenuation"].cases;
  auto bandTable = [&](std::ostringstream& out, const std::vector<Case>& cases, const char* what,
                       const std::vector<double>& edges, const std::function<double(const Case&)>& key) {
    out << "| " << what << " | cases";
    for (const MethodSpec& m : ms) out << " | " << m.label;
    out << " |\n| --- | ---:";
    for (size_t m = 0; m < ms.size(); ++m) out << " | ---:";
    out << " |\n";
    for (size_t b = 0; b + 1 < edges.size(); ++b) {
      std::vector<const Case*> in;
      for (const Case& k : cases)
        if (key(k) >= edges[b] &&
            (key(k) < edges[b + 1] || (b + 2 == edges.size() && key(k) <= edges[b + 1])))
          in.push_back(&k);
      out << "| " << fmt(edges[b], "%g") << " - " << fmt(edges[b + 1], "%g") << " | " << in.size();
      for (size_t m = 0; m < ms.size(); ++m) {
        std::vector<double> v;
        int fail = 0;
        for (const Case* k : in)
          if (std::isfinite(k->scores[m].sseL))
            v.push_back(k->scores[m].sseL), fail += k->scores[m].sseL >= kFailSse;
        out << " | "
            << (v.empty() ? std::string("-") : fmt(median(v), "%.3f") + " (" + std::to_string(fail) + ")");
      }
      out << " |\n";
    }
  };
  bandTable(bands, views, "view-laser angle (deg)", {0, 10, 30, 60, 90},
            [](const Case& k) { return k.angleLaser; });
  bandTable(groupBands, views, "angle to the nearest group direction (deg)", {0, 10, 20, 30, 40},
            [](const Case& k) { return k.angleGroup; });
  std::ostringstream laserBands;
  bandTable(laserBands, lasers, "laser-view angle (deg)", {0, 10, 30, 60, 90},
            [](const Case& k) { return k.angleLaser; });
  std::ostringstream offsetBands;
  bandTable(offsetBands, lasers, "laser offset from the centre (R)", {0, 0.3, 0.6, 0.9},
            [](const Case& k) { return k.offset; });
  worst << "| method | worst case | SSE tau | SSE L | share of SSE(L): beam core / off the chord | the "
           "method | ray-march "
           "step 0.01 | converged march |\n| --- | --- | ---: | ---: | ---: | --- | --- | --- |\n";
  const int imageSize = std::max(o.mapSize, 64);
  // The marches of the worst cases' images, by case and step: methods whose worst case is the same
  // share its marches (each image is marched once).
  std::map<std::pair<std::string, double>, std::vector<unsigned char>> marchPreview;
  auto marched = [&](const Case& k, const Scene& s, double step) -> const std::vector<unsigned char>& {
    auto [it, fresh] = marchPreview.try_emplace({k.id, step});
    if (fresh) it->second = previewRgb(c.render(s, Method::Raymarch, step), false);
    return it->second;
  };
  for (size_t m = 0; m < ms.size(); ++m) {
    why << "- **" << ms[m].label << "**: fails in " << f.viewMap[ms[m].label].failing << " of "
        << f.viewMap[ms[m].label].cases << " view directions and " << f.laserMap[ms[m].label].failing
        << " of " << f.laserMap[ms[m].label].cases << " laser placements; ";
    std::vector<Case> both = views;
    both.insert(both.end(), lasers.begin(), lasers.end());
    why << whyLine(both, m) << "\n";
    for (const std::vector<Case>* cases : {&views, &lasers}) {
      const Case* w = nullptr;
      for (const Case& k : *cases)
        if (std::isfinite(k.scores[m].sseL) && (!w || k.scores[m].sseL > w->scores[m].sseL)) w = &k;
      if (!w) continue;
      Scene s = ms[m].applied(w->scene);
      s.width = s.height = imageSize;
      const std::string stem = "fail-" + ms[m].file + (cases == &views ? "-view" : "-laser");
      writePng(c.imagePath(stem + ".png"), imageSize, imageSize, 3,
               ms[m].method == Method::Raymarch ? marched(*w, s, 0.01)
                                                : previewRgb(c.render(s, ms[m].method, 0.01), false));
      writePng(c.imagePath(stem + "-raymarch.png"), imageSize, imageSize, 3, marched(*w, s, 0.01));
      writePng(c.imagePath(stem + "-converged.png"), imageSize, imageSize, 3,
               marched(*w, s, o.convergedStep));
      worst << "| " << ms[m].label << " | " << w->id << " | " << num(w->scores[m].sseTau) << " | "
            << num(w->scores[m].sseL) << " | " << num(w->scores[m].shareCore, "%.2f") << " / "
            << num(w->scores[m].shareOff, "%.2f") << " | ![](images/" << stem << ".png) | ![](images/" << stem
            << "-raymarch.png) | ![](images/" << stem << "-converged.png) |\n";
    }
  }
  for (size_t m = 0; m < ms.size(); ++m) {
    std::vector<double> v;
    for (const Case& k : lasers)
      if (k.angleLaser <= 10 && std::isfinite(k.scores[m].sseL)) v.push_back(k.scores[m].sseL);
    f.nearParallelMedianL[ms[m].label] = median(v);
  }
  {
    double sum = 0;
    int n = 0;
    for (const Case& k : views)
      if (std::isfinite(k.coreFraction)) sum += k.coreFraction, ++n;
    f.mapCoreFraction = n ? sum / n : NAN;
  }
  // Group 3 (the thesis's figure 21) at the report's size, both attenuations, against the converged march.
  if (const Scene* g3 = c.scene("group3-sigma1"); g3 && c.convergedOf.count("group3-sigma1")) {
    Scene t = *g3;
    t.folar.attenuation = AttenuationMode::Thesis;
    const ImageF& ref = c.convergedOf.at("group3-sigma1");
    const Comparison a = compareImages(ref, c.render(t, Method::Folar), {"G"}, 1e30);
    const Comparison b = compareImages(ref, c.render(*g3, Method::Folar), {"G"}, 1e30);
    if (a.channels[0].sse.defined) f.group3ThesisL = a.channels[0].sse.value;
    if (b.channels[0].sse.defined) f.group3DefaultL = b.channels[0].sse.value;
    writePng(c.imagePath("group3-sigma1-folar-thesis-attenuation.png"), t.width, t.height, 3,
             previewRgb(c.render(t, Method::Folar), false));
  }
  // Overlapping particles (the thesis's 3.1: "lousy approximation when the volumes of the particles
  // collide").
  std::ostringstream overlap;
  overlap << "| particles | SSE tau | SSE L | SSE ln L |\n| --- | ---: | ---: | ---: |\n";
  for (double sep : {0.0, 1.5, 1.0}) {
    Scene s = *base;
    s.width = s.height = imageSize;
    if (sep > 0) {
      s.particles = {Particle{{float(-sep / 2), 0, 0}, 2.0f}, Particle{{float(sep / 2), 0, 0}, 2.0f}};
    }
    const ImageF ref = c.render(s, Method::Raymarch, o.convergedStep);
    const Comparison cmp = compareImages(ref, c.render(s, Method::Folar), {"R", "G", "B"}, 1e30);
    Sse3 v;
    for (int k = 0; k < 3; ++k) v[k] = cmp.channels[k].sse.defined ? cmp.channels[k].sse.value : NAN;
    const std::string label = sep > 0 ? "two, centres " + fmt(sep, "%g") + " R apart" : "one";
    f.overlap[label] = v;
    overlap << "| " << label << " | " << num(v[0]) << " | " << num(v[1]) << " | " << num(v[2]) << " |\n";
  }
  // The reference's own convergence, the converged step against half of it: Group 1 at the map
  // size, and Groups 1-3 (sigma 1) at the report's size, where the SSE section's marches are reused.
  f.referenceHalfStep = o.convergedStep / 2;
  auto againstHalfStep = [&](const Scene& s, const ImageF* converged) {
    const ImageF half = c.render(s, Method::Raymarch, f.referenceHalfStep);
    ImageF rendered;
    const ImageF& conv = converged ? *converged : (rendered = c.render(s, Method::Raymarch, o.convergedStep));
    const Comparison cmp = compareImages(half, conv, {"R", "G", "B"}, 1e30);
    Sse3 v;
    for (int k = 0; k < 3; ++k) v[k] = cmp.channels[k].sse.defined ? cmp.channels[k].sse.value : NAN;
    return v;
  };
  {
    Scene s = *base;
    s.width = s.height = o.mapSize;
    f.referenceStep = againstHalfStep(s, nullptr);
  }
  for (const char* name : {"group1-sigma1", "group2-sigma1", "group3-sigma1"}) {
    const Scene* g = c.scene(name);
    if (!g) continue;
    const bool reuse = c.convergedOf.count(name) && g->width == c.size && g->height == c.size;
    Scene s = *g;
    s.width = s.height = c.size;
    f.referenceStepOf[name] = againstHalfStep(s, reuse ? &c.convergedOf.at(name) : nullptr);
  }
  if (f.referenceStepOf.count("group1-sigma1")) f.referenceStepLarge = f.referenceStepOf.at("group1-sigma1");
  std::ostringstream md;
  md << "## Where each method fails\n\nEvery method against the converged march (step " << o.convergedStep
     << ") of the "
     << "same case, " << o.mapSize
     << "^2, sigma 1, Group 1's particle and laser. A case **fails** when its SSE(L) is "
     << fmt(kFailSse, "%g") << " or more (correlation 0.5 or less). Two maps: " << views.size()
     << " view directions on a "
     << "Fibonacci sphere around the particle (camera 1.73 from the centre); and Group 1's camera with the "
        "laser placed at "
     << angles.size() << " angles to the view direction (0 = pointing back at the eye, as in Group 3) and "
     << offsets.size()
     << " offsets from the particle's centre (units of R), entering the fog from outside. Per case and pixel "
        "class: the "
     << "share of the SSE(L) on beam-core pixels (the ray's chord through the particle passes within "
     << fmt(kBeamCore, "%g")
     << " of the laser) and on pixels whose point nearest the laser lies off the chord (there FOLAR's "
        "Density(N_in) is "
     << "read at a chord end, docs/method.md section 4 step 10); and the share of pixels where the thesis "
        "attenuation "
     << "exp(-sigma lambda_max) differs from the default exp(-sigma s lambda_max) by more than a factor e, "
     << "|sigma lambda_max (1 - s)| > 1 with s the sine of the ray-laser angle (lambda_max from the ray's "
        "point nearest the "
     << "laser to the chord's eye-side end). Numbers: `failure_views.csv`, `failure_laser.csv`.\n\n"
     << summary.str() << "\n### The plus variant beside the thesis variant\n\nThe same cases with "
     << kPlusLabel << " (the plus variant, docs/method.md section 8), " << kFolarLabel
     << " (the thesis variant) and the step-0.01 "
     << "march, every one against the case's one converged march; percentiles interpolate linearly between "
        "the sorted "
     << "cases, SSE(ln L) over the cases where it is defined. Per case: `failure_views.csv`, "
        "`failure_laser.csv`; the chart "
     << "puts each view direction's plus SSE(L) against its thesis SSE(L), and each method's SSE(L) over the "
        "views in "
     << "increasing order.\n\n"
     << versus.str() << "\n"
     << perCase.str() << "\n"
     << (views.empty() ? std::string()
                       : "![the plus variant beside the thesis variant](failure-variants.png)\n\n")
     << "Median SSE(L) (failing cases in brackets) by view-laser angle, over the view directions:\n\n"
     << bands.str() << "\nBy angle to the nearest parallel-group direction, over the view directions:\n\n"
     << groupBands.str() << "\nOver the laser placements, by the laser's angle to the view:\n\n"
     << laserBands.str() << "\nand by its offset:\n\n"
     << offsetBands.str() << "\nWhere each breaks, from the pixels of its cases:\n\n"
     << why.str() << "\n";
  for (const MethodSpec& m : ms) md << "![failure map: " << m.label << "](failure-" << m.file << ".png)\n\n";
  md << "The worst case of each method on each map (" << imageSize << "^2):\n\n"
     << worst.str() << "\nGroup 3 (the view along the laser) at " << c.size
     << "^2 against the converged march: SSE(L) " << num(f.group3ThesisL) << " with the thesis attenuation, "
     << num(f.group3DefaultL) << " with the default; the "
     << "thesis attenuation's image:\n\n![group 3, thesis "
        "attenuation](images/group3-sigma1-folar-thesis-attenuation.png)\n"
     << "\n### Overlapping particles\n\nGroup 1's view, " << imageSize
     << "^2, FOLAR against the converged march: one "
     << "particle, and two of the same size side by side along x.\n\n"
     << overlap.str() << "\n";
  Section s{md.str(), {{"failure_views.csv", viewCsv.str()}, {"failure_laser.csv", laserCsv.str()}}, {}};
  if (!views.empty())
    for (const MethodSpec& m : ms)
      s.charts.push_back(
          {"failure", {"failure_views.csv", "failure_laser.csv"}, "failure-" + m.file + ".png", {m.label}});
  if (!views.empty())
    s.charts.push_back(
        {"variants", {"failure_views.csv"}, "failure-variants.png", {kFolarLabel, kPlusLabel, kCompared[2]}});
  return s;
}

}  // namespace folar::study
