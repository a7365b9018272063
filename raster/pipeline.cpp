#include "pipeline.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "binning.h"
#include "blend.h"
#include "errors.h"
#include "folar_shader.h"
#include "parallel.h"
#include "particle_shader.h"
#include "rasterize.h"
#include "shade.h"

namespace folar {

namespace {

// One view's part of a frame: its geometry, bins and image, and where its tiles start in the
// frame's list of tiles.
struct ViewJob {
  const View* view;
  ViewGeometry geometry;
  TileGrid grid;
  TileBins bins;
  int64_t firstTile;
};

// The whole pipeline for any fragment stage: shade(view index, particle, batch, tau, L) fills the
// batch's tau and L; they are colored as the scene says and blended.
template <class Shade>
std::vector<ImageF> renderBillboards(const Scene& scene, const std::vector<View>& views, int threads,
                                     RenderStats* stats, const RasterSettings& settings, const Shade& shade) {
  constexpr int B = kFragmentBatch;
  const ShadeKernels& kernels = settings.isa == Isa::Auto ? shadeKernels() : shadeKernels(settings.isa);
  const CoreKernels& core = coreKernels(kernels.isa);
  // Vertex stage, clipping and setup per view; the work estimate before anything else.
  std::vector<ViewGeometry> geometries;
  int64_t estimate = 0;
  for (const View& v : views) {
    geometries.push_back(setupView(scene, v));
    estimate += estimateFragments(geometries.back());
  }
  if (settings.workLimit > 0 && estimate > settings.workLimit)
    throw InputError(scene.path + ": this frame would shade about " + std::to_string(estimate) +
                     " fragments, more than the work limit of " + std::to_string(settings.workLimit) +
                     " (docs/reliability.md); raise it with --work-limit N, or 0 for none");
  // Binning per view.
  std::vector<ViewJob> jobs;
  std::vector<ImageF> images;
  int64_t tiles = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    const View& v = views[i];
    const TileGrid grid(v.projection.width, v.projection.height);
    TileBins bins = binTriangles(geometries[i].triangles, grid, settings.maxBinEntries);
    jobs.push_back({&v, std::move(geometries[i]), grid, std::move(bins), tiles});
    tiles += grid.count();
    images.emplace_back(grid.width, grid.height, std::vector<std::string>{"R", "G", "B", "A"});
  }
  const bool realistic = scene.coloring == ColoringMode::Realistic;
  std::atomic<int64_t> fragments{0};
  // Rasterize, shade, blend and resolve, one tile per job.
  parallelFor(tiles, 1, threads, [&](int64_t begin, int64_t end) {
    float tau[B], L[B], r[B], g[B], b[B], a[B];
    for (int64_t job = begin; job < end; ++job) {
      size_t vi = jobs.size() - 1;
      while (jobs[vi].firstTile > job) --vi;
      const ViewJob& vj = jobs[vi];
      const Projection& proj = vj.view->projection;
      ImageF& image = images[vi];
      const int64_t tile = job - vj.firstTile;
      const TileRect rect = vj.grid.rect(tile);
      if (realistic) clearTile(image, rect, proj, scene.background);
      fragments += rasterizeTile<B>(
          vj.geometry, vj.bins, tile, rect, proj, scene.background, [&](const FragmentBatch<B>& batch) {
            shade(kernels, vi, vj.geometry.particles[batch.particle], batch, tau, L);
            if (!realistic) {
              blendRaw(image, batch, tau, L);
            } else {
              kernels.realistic(scene.realistic, batch.count, tau, L, r, g, b, a);
              blendRealistic(image, batch, r, g, b, a);
            }
          });
      if (!realistic) resolveTile(image, rect, core);
      if (settings.progress) settings.progress->advance(1);
    }
  });
  if (stats) stats->fragments = fragments.load();
  return images;
}

}  // namespace

int64_t frameTiles(const std::vector<View>& views) {
  int64_t tiles = 0;
  for (const View& v : views) tiles += TileGrid(v.projection.width, v.projection.height).count();
  return tiles;
}

int64_t estimateFragments(const ViewGeometry& geometry) {
  double total = 0;
  const double subPixelArea = double(int64_t(1) << (2 * kSubPixelBits));
  for (const SetupTriangle& t : geometry.triangles) {
    const double box = double(t.maxX - t.minX + 1) * double(t.maxY - t.minY + 1);
    total += std::min(
        box, double(t.area) / 2 / subPixelArea + 0.5 * double(t.maxX - t.minX + t.maxY - t.minY + 2));
  }
  return static_cast<int64_t>(std::min(total, 9e18));
}

std::vector<ImageF> renderFolarViews(const Scene& scene, const std::vector<View>& views,
                                     const FrameTables& tables, int threads, RenderStats* stats,
                                     const RasterSettings& settings) {
  FolarScene fs;
  fs.sigma = static_cast<float>(scene.sigma);
  fs.fog = scene.fog;
  fs.laser = scene.laser;
  fs.settings = scene.folar;
  fs.raymap = tables.raymap;
  fs.lsm = tables.lsm;
  fs.ilsm = tables.ilsm;
  return renderBillboards(scene, views, threads, stats, settings,
                          [&](const ShadeKernels& k, size_t view, const PreparedParticle& p,
                              const FragmentBatch<kFragmentBatch>& f, float* tau, float* L) {
                            (p.enclosesEye ? k.folarEnclosing : k.folar)(
                                fs, views[view].projection.camera.position, p.center, p.radius, f.count, f.x,
                                f.y, f.z, f.bg, tau, L);
                          });
}

ImageF renderFolar(const Scene& scene, const FrameTables& tables, int threads, RenderStats* stats,
                   const RasterSettings& settings) {
  std::vector<ImageF> images = renderFolarViews(scene, {monoView(scene)}, tables, threads, stats, settings);
  return std::move(images.front());  // a move: copying a frame costs as much as a tenth of rendering it
}

std::vector<ImageF> renderParticleViews(const Scene& scene, const std::vector<View>& views,
                                        const LsmSampler& lsm, int threads, RenderStats* stats,
                                        const RasterSettings& settings) {
  ParticleScene ps;
  ps.sigma = static_cast<float>(scene.sigma);
  ps.fog = scene.fog;
  ps.laser = scene.laser;
  ps.lsm = &lsm;
  return renderBillboards(scene, views, threads, stats, settings,
                          [&](const ShadeKernels& k, size_t view, const PreparedParticle& p,
                              const FragmentBatch<kFragmentBatch>& f, float* tau, float* L) {
                            if (p.enclosesEye)
                              k.particleEnclosing(ps, views[view].projection.camera.position, p.center,
                                                  p.radius, p.right, p.up, f.count, f.x, f.y, f.z, tau, L);
                            else
                              k.particle(ps, p.center, p.radius, p.right, p.up, f.count, f.x, f.y, f.z, tau,
                                         L);
                          });
}

}  // namespace folar
