#include "table_sizing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "view.h"

namespace folar {

namespace {

// The smallest grid resolution >= need, within [16, 512].
int onGrid(double need) {
  for (int n : kResolutionGrid)
    if (n >= need) return n;
  return kResolutionGrid.back();
}

// Diameter in pixels of a sphere of radius R whose centre is d away from the eye, for a
// projection with `pixelsPerTangent` pixels per unit of tan(angle) (H focal / 2): the silhouette
// spans tan(asin(R / d)) = R / sqrt(d^2 - R^2) either side of its centre direction.
double footprint(double pixelsPerTangent, double radius, double d) {
  if (!(d > radius)) return std::numeric_limits<double>::infinity();
  return 2.0 * pixelsPerTangent * radius / std::sqrt(d * d - radius * radius);
}

}  // namespace

TableNeeds tableNeeds(const Scene& scene) {
  TableNeeds needs;
  needs.alpha = scene.fog.alpha;
  needs.s0 = scene.fog.s0;
  needs.sigmaMax = scene.sigma;
  std::vector<View> views;
  if (scene.stereo) {
    const auto eyes = stereoViews(scene);
    views = {eyes[0], eyes[1]};
  } else {
    views = {monoView(scene)};
  }
  for (const View& v : views) {
    const Projection& p = v.projection;
    const double pixelsPerTangent = 0.5 * p.height * p.focal;
    const Vec3d eye(p.camera.position);
    for (const Particle& particle : scene.particles)
      needs.footprintPx = std::max(needs.footprintPx, footprint(pixelsPerTangent, 0.5 * particle.size,
                                                                length(Vec3d(particle.center) - eye)));
  }
  return needs;
}

TableResolutions sizeTables(const TableNeeds& needs) {
  const double noise = 64.0 * (1.0 + std::max(0.0, needs.alpha) * std::max(0.0, needs.s0));
  const double view = 8.0 * needs.footprintPx;  // +inf stays +inf
  TableResolutions t;
  t.automatic = true;
  t.raymap = onGrid(std::min(noise, view));
  t.lsm = t.ilsm = needs.sigmaMax <= 5 ? 128 : needs.sigmaMax <= 50 ? 192 : 256;
  return t;
}

TableResolutions resolvedTables(const Scene& scene) {
  return scene.tables.automatic ? sizeTables(tableNeeds(scene)) : scene.tables;
}

std::string describeTables(const Scene& scene) {
  const TableResolutions t = resolvedTables(scene);
  char buf[256];
  std::snprintf(buf, sizeof buf, "raymap %d^2, LSM %d^2, ILSM %d^3", t.raymap, t.lsm, t.ilsm);
  std::string text = buf;
  if (!scene.tables.automatic) return text + " (from the scene file)";
  const TableNeeds n = tableNeeds(scene);
  if (std::isfinite(n.footprintPx))
    std::snprintf(buf, sizeof buf,
                  " (auto: largest particle %.0f px on screen, noise alpha %g s0 %g, sigma %g)",
                  n.footprintPx, n.alpha, n.s0, n.sigmaMax);
  else
    std::snprintf(buf, sizeof buf, " (auto: an eye inside a particle, noise alpha %g s0 %g, sigma %g)",
                  n.alpha, n.s0, n.sigmaMax);
  return text + buf;
}

}  // namespace folar
