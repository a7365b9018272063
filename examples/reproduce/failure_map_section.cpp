// Report section: where FOLAR fails. Its error against the ray-march over view directions on a
// Fibonacci sphere around Group 1's particle, by angle to the nearest icosahedron group and to
// the laser, with the worst views' images.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "icosahedron.h"
#include "image_compare.h"
#include "image_preview.h"
#include "study_context.h"
#include "study_util.h"

namespace folar::study {

namespace {

struct MapRow {
  Vec3d dir;
  double angleGroup, angleLaser, sseTau, sseL, sseLThesis;
  bool tauDefined, lDefined, lThesisDefined;
};

// Group 1's scene seen along dir from 1.73 away.
Scene viewAlong(const Scene& base, const Vec3d& dir, int size) {
  Scene sc = base;
  sc.width = sc.height = size;
  sc.camera = makeCameraBasis(dir * -1.73, dir, std::fabs(dir.y) > 0.99 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0});
  return sc;
}

double degrees(double radians) { return radians * 180 / std::numbers::pi; }

}  // namespace

Section failureMapSection(StudyContext& c) {
  const StudyOptions& o = c.options;
  std::vector<MapRow> map;
  const Scene* mapBase = c.scene("group1-sigma1");
  if (mapBase && o.mapDirections > 0) {
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    const Vec3d laserDir(mapBase->laser.ez);
    for (int k = 0; k < o.mapDirections; ++k) {
      const double y = 1.0 - 2.0 * (k + 0.5) / o.mapDirections, rad = std::sqrt(std::max(0.0, 1 - y * y));
      const Vec3d dir{std::cos(golden * k) * rad, y, std::sin(golden * k) * rad};
      const Scene sc = viewAlong(*mapBase, dir, o.mapSize);
      const ImageF march = c.render(sc, Method::Raymarch, 0.01);
      const ImageF folar = c.render(sc, Method::Folar);
      Scene thesis = sc;
      thesis.folar.attenuation = AttenuationMode::Thesis;
      const ImageF folarThesis = c.render(thesis, Method::Folar);
      const Comparison cmp = compareImages(march, folar, {"R", "G"}, 1e30);
      const Comparison ct = compareImages(march, folarThesis, {"G"}, 1e30);
      double angleGroup = 180;
      for (const Vec3f& n : icosahedronVertices())
        angleGroup = std::min(angleGroup, degrees(std::acos(std::clamp(dot(dir, Vec3d(n)), -1.0, 1.0))));
      const double angleLaser = degrees(std::acos(std::clamp(std::fabs(dot(dir, laserDir)), 0.0, 1.0)));
      map.push_back({dir, angleGroup, angleLaser, cmp.channels[0].sse.value, cmp.channels[1].sse.value,
                     ct.channels[0].sse.value, cmp.channels[0].sse.defined, cmp.channels[1].sse.defined,
                     ct.channels[0].sse.defined});
    }
    c.log << "failure map: " << map.size() << " directions (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  }
  std::ostringstream mapCsv;
  mapCsv << "x,y,z,angle_group_deg,angle_laser_deg,sse_tau,sse_L,sse_L_thesis\n";
  for (const MapRow& r : map)
    mapCsv << fmt(r.dir.x) << "," << fmt(r.dir.y) << "," << fmt(r.dir.z) << "," << fmt(r.angleGroup, "%.2f") << ","
           << fmt(r.angleLaser, "%.2f") << "," << (r.tauDefined ? fmt(r.sseTau) : "undefined") << ","
           << (r.lDefined ? fmt(r.sseL) : "undefined") << "," << (r.lThesisDefined ? fmt(r.sseLThesis) : "undefined")
           << "\n";
  // The worst directions (default settings) with their images, and a summary by angle bands.
  std::vector<const MapRow*> ranked;
  for (const MapRow& r : map)
    if (r.lDefined) ranked.push_back(&r);
  std::sort(ranked.begin(), ranked.end(), [](const MapRow* a, const MapRow* b) { return a->sseL > b->sseL; });
  std::ostringstream worst, bands;
  worst << "| view direction | angle to group | angle to laser | SSE tau | SSE L | SSE L (thesis attenuation) | FOLAR | "
           "ray-march |\n| --- | ---: | ---: | ---: | ---: | ---: | --- | --- |\n";
  for (size_t i = 0; i < std::min<size_t>(3, ranked.size()); ++i) {
    const MapRow& r = *ranked[i];
    const Scene sc = viewAlong(*mapBase, r.dir, std::max(o.mapSize, 64));
    const std::string stem = "worst" + std::to_string(i + 1);
    const std::string base = c.imagePath(stem);
    writePng(base + "-folar.png", sc.width, sc.height, 3, previewRgb(c.render(sc, Method::Folar), false));
    writePng(base + "-raymarch.png", sc.width, sc.height, 3, previewRgb(c.render(sc, Method::Raymarch, 0.01), false));
    worst << "| (" << fmt(r.dir.x, "%.3f") << ", " << fmt(r.dir.y, "%.3f") << ", " << fmt(r.dir.z, "%.3f") << ") | "
          << fmt(r.angleGroup, "%.1f") << " | " << fmt(r.angleLaser, "%.1f") << " | " << fmt(r.sseTau) << " | "
          << fmt(r.sseL) << " | " << (r.lThesisDefined ? fmt(r.sseLThesis) : "undefined") << " | ![](images/" << stem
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
    bands << "| " << fmt(lo, "%.0f") << "-" << fmt(std::min(hi, 90.0), "%.0f") << " deg | " << a.size() << " | "
          << median(a) << " | " << median(t) << " |\n";
  }
  std::ostringstream md;
  md << "## Where FOLAR fails: view directions\n\n" << map.size() << " view directions on a Fibonacci sphere "
     << "around Group 1's particle (camera 1.73 from the centre, " << o.mapSize << "^2, sigma 1): SSE of FOLAR "
     << "against the step-0.01 ray-march of the same view. Numbers: `failure_map.csv`.\n\n"
     << (map.empty() ? "No directions were mapped.\n" : "![failure map](failure_map.png)\n") << "\n"
     << bands.str() << "\nThe worst directions (default settings):\n\n" << worst.str();
  Section s{md.str(), {{"failure_map.csv", mapCsv.str()}}, {}};
  if (!map.empty()) s.charts.push_back({"failure", "failure_map.csv", "failure_map.png"});
  return s;
}

}  // namespace folar::study
