#include "raymarch.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "coloring.h"
#include "density.h"
#include "errors.h"
#include "kernels.h"
#include "parallel.h"
#include "view.h"

namespace folar {

namespace {

struct SampleRange {
  int64_t first, last;
};

// Sample indices whose position may lie inside some particle, merged and sorted. Conservative by
// one step and a relative margin, so every sample outside them has density exactly 0.
std::vector<SampleRange> occupiedSamples(const Scene& scene, const Vec3d& eye, const Vec3d& dir, double step,
                                         int64_t lastSample) {
  std::vector<SampleRange> ranges;
  for (const Particle& p : scene.particles) {
    const Vec3d c = Vec3d(p.center) - eye;
    const double radius = 0.5 * p.size;
    const double b = dot(c, dir), c2 = dot(c, c) - b * b;
    const double r2 = radius * radius * (1 + 1e-6);
    if (c2 >= r2) continue;
    const double h = std::sqrt(r2 - c2);
    const int64_t first = std::max<int64_t>(0, static_cast<int64_t>(std::floor((b - h) / step)) - 1);
    const int64_t last = std::min(lastSample, static_cast<int64_t>(std::ceil((b + h) / step)) + 1);
    if (first <= last) ranges.push_back({first, last});
  }
  std::sort(ranges.begin(), ranges.end(),
            [](const SampleRange& a, const SampleRange& b) { return a.first < b.first; });
  std::vector<SampleRange> merged;
  for (const SampleRange& r : ranges) {
    if (!merged.empty() && r.first <= merged.back().last + 1)
      merged.back().last = std::max(merged.back().last, r.last);
    else
      merged.push_back(r);
  }
  return merged;
}

}  // namespace

MarchResult marchRay(const Scene& scene, const LsmSampler& lsm, const Vec3d& eye, const Vec3d& dir,
                     double maxDistance, const RaymarchSettings& settings) {
  const double step = settings.step;
  const int64_t lastSample = static_cast<int64_t>(std::floor(maxDistance / step));
  const std::vector<SampleRange> ranges = settings.skipEmptySpace
                                              ? occupiedSamples(scene, eye, dir, step, lastSample)
                                              : std::vector<SampleRange>{{0, lastSample}};
  const float sigma = static_cast<float>(scene.sigma), stepF = static_cast<float>(step);
  // The particles as the kernels read them: centres and R = size / 2.
  thread_local std::vector<float> cx, cy, cz, radius;
  cx.clear(), cy.clear(), cz.clear(), radius.clear();
  for (const Particle& p : scene.particles)
    cx.push_back(p.center.x), cy.push_back(p.center.y), cz.push_back(p.center.z),
        radius.push_back(0.5f * p.size);
  const ParticleList particles{static_cast<int>(cx.size()), cx.data(), cy.data(), cz.data(), radius.data()};
  const CoreKernels& kernels = coreKernels();
  // Samples go through the kernels a chunk at a time (the density sum, the sample's laser-space z
  // and L_sigma, then exp(-tau)); tau and L are accumulated in sample order afterwards, so the
  // bits are those of the sample-by-sample march.
  constexpr int kChunk = 128;
  float x[kChunk], y[kChunk], z[kChunk], sigmaI[kChunk], laserZ[kChunk], radiance[kChunk], negTau[kChunk],
      transmittance[kChunk];
  float tau = 0.0f, L = 0.0f, sigmaPrev = 0.0f;
  int64_t evaluated = 0;
  for (const SampleRange& r : ranges) {
    // Every skipped sample has density 0: it adds (0 + 0)/2 * step = +0 to tau and nothing to L.
    for (int64_t first = r.first; first <= r.last; first += kChunk) {
      const int n = static_cast<int>(std::min<int64_t>(kChunk, r.last - first + 1));
      for (int k = 0; k < n; ++k) {
        const double t = static_cast<double>(first + k) * step;
        x[k] = float(eye.x + dir.x * t), y[k] = float(eye.y + dir.y * t), z[k] = float(eye.z + dir.z * t);
      }
      kernels.marchSamples(scene.fog, sigma, particles, scene.laser, lsm, n, x, y, z, sigmaI, laserZ,
                           radiance);
      for (int k = 0; k < n; ++k) {
        tau += 0.5f * (sigmaPrev + sigmaI[k]) * stepF;
        negTau[k] = -tau;
        sigmaPrev = sigmaI[k];
      }
      kernels.unary(UnaryOp::Exp, n, negTau, transmittance);
      for (int k = 0; k < n; ++k)
        if (sigmaI[k] > 0.0f && laserZ[k] >= 0.0f) L += sigmaI[k] * radiance[k] * transmittance[k] * stepF;
    }
    evaluated += r.last - r.first + 1;
  }
  return {tau, L, evaluated};
}

int64_t estimateRaymarchWork(const Scene& scene, const std::vector<View>& views,
                             const RaymarchSettings& settings) {
  double total = 0;
  const double particles = double(scene.particles.size());
  for (const View& v : views) {
    const Projection& proj = v.projection;
    const Vec3d eye(proj.camera.position);
    // Up to 64 x 64 rays, fewer with many particles (each ray costs a pass over them).
    const int side = std::clamp(static_cast<int>(std::sqrt(1e7 / std::max(1.0, particles))), 4, 64);
    const int sx = std::max(1, proj.width / side), sy = std::max(1, proj.height / side);
    double samples = 0, rays = 0;
    for (int py = sy / 2; py < proj.height; py += sy)
      for (int px = sx / 2; px < proj.width; px += sx) {
        const Vec3d dir = proj.pixelDirection(px, py);
        const double maxDistance =
            std::min(settings.renderDistance, backgroundDistance(scene.background, eye, dir));
        const int64_t last = static_cast<int64_t>(std::floor(maxDistance / settings.step));
        for (const SampleRange& r : settings.skipEmptySpace
                                        ? occupiedSamples(scene, eye, dir, settings.step, last)
                                        : std::vector<SampleRange>{{0, last}})
          samples += double(r.last - r.first + 1);
        rays += 1;
      }
    total += samples / rays * double(proj.width) * double(proj.height) * particles;
  }
  return static_cast<int64_t>(std::min(total, 9e18));
}

std::vector<ImageF> renderRaymarchViews(const Scene& scene, const std::vector<View>& views,
                                        const LsmSampler& lsm, const RaymarchSettings& settings, int threads,
                                        RaymarchStats* stats) {
  if (settings.workLimit > 0) {
    const int64_t estimate = estimateRaymarchWork(scene, views, settings);
    if (estimate > settings.workLimit)
      throw InputError(scene.path + ": this ray-march would evaluate the density about " +
                       std::to_string(estimate) +
                       " times (samples times particles), more than the work limit of " +
                       std::to_string(settings.workLimit) +
                       " (docs/reliability.md); raise it with --work-limit N, or 0 "
                       "for none");
  }
  std::vector<ImageF> images;
  std::vector<int64_t> firstRow;
  int64_t rows = 0;
  for (const View& v : views) {
    images.emplace_back(v.projection.width, v.projection.height,
                        std::vector<std::string>{"R", "G", "B", "A"});
    firstRow.push_back(rows);
    rows += v.projection.height;
  }
  const bool realistic = scene.coloring == ColoringMode::Realistic;
  std::atomic<int64_t> samples{0};
  parallelFor(rows, 1, threads, [&](int64_t begin, int64_t end) {
    int64_t local = 0;
    for (int64_t row = begin; row < end; ++row) {
      size_t vi = views.size() - 1;
      while (firstRow[vi] > row) --vi;
      const Projection& proj = views[vi].projection;
      ImageF& image = images[vi];
      const Vec3d eye = Vec3d(proj.camera.position);
      const int y = static_cast<int>(row - firstRow[vi]);
      for (int px = 0; px < proj.width; ++px) {
        const Vec3d dir = proj.pixelDirection(px, y);
        const double tb = backgroundDistance(scene.background, eye, dir);
        const bool hitsBackground = std::isfinite(tb);
        const double maxDistance = std::min(settings.renderDistance, tb);
        const MarchResult m = marchRay(scene, lsm, eye, dir, maxDistance, settings);
        local += m.evaluated;
        if (realistic) {
          const Rgba<float> bg = hitsBackground
                                     ? Rgba<float>{scene.background->color.x, scene.background->color.y,
                                                   scene.background->color.z, 1.0f}
                                     : Rgba<float>{0, 0, 0, 0};
          const Rgba<float> c = blendOver(realisticColor(scene.realistic, m.tau, m.L), bg);
          image.at(0, px, y) = c.r, image.at(1, px, y) = c.g, image.at(2, px, y) = c.b,
                          image.at(3, px, y) = c.a;
        } else {
          image.at(0, px, y) = m.tau;
          image.at(1, px, y) = m.L;
          image.at(2, px, y) = logLane(m.L);
          image.at(3, px, y) = 1.0f;
        }
      }
      if (settings.progress) settings.progress->advance(1);
    }
    samples += local;
  });
  if (stats) stats->samples = samples.load();
  return images;
}

ImageF renderRaymarch(const Scene& scene, const LsmSampler& lsm, const RaymarchSettings& settings,
                      int threads, RaymarchStats* stats) {
  std::vector<ImageF> images = renderRaymarchViews(scene, {monoView(scene)}, lsm, settings, threads, stats);
  return std::move(images.front());
}

}  // namespace folar
