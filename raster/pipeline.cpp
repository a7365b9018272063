#include "pipeline.h"

#include <atomic>
#include <stdexcept>

#include "binning.h"
#include "blend.h"
#include "errors.h"
#include "folar_shader.h"
#include "parallel.h"
#include "particle_shader.h"
#include "rasterize.h"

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

// The whole pipeline for any fragment stage: shade(view index, particle, world position lanes,
// background distance lanes) returns the fragments' RawFragment, colored as the scene says.
template <int W, class Shade>
std::vector<ImageF> renderBillboards(const Scene& scene, const std::vector<View>& views, int threads, RenderStats* stats,
                                     const Shade& shade) {
  using F = Lanes<W>;
  // Vertex stage, clipping, setup and binning, per view.
  std::vector<ViewJob> jobs;
  std::vector<ImageF> images;
  int64_t tiles = 0;
  for (const View& v : views) {
    const TileGrid grid(v.projection.width, v.projection.height);
    ViewGeometry geometry = setupView(scene, v);
    TileBins bins = binTriangles(geometry.triangles, grid);
    jobs.push_back({&v, std::move(geometry), grid, std::move(bins), tiles});
    tiles += grid.count();
    images.emplace_back(grid.width, grid.height, std::vector<std::string>{"R", "G", "B", "A"});
  }
  const bool realistic = scene.coloring == ColoringMode::Realistic;
  std::atomic<int64_t> fragments{0};
  // Rasterize, shade, blend and resolve, one tile per job.
  parallelFor(tiles, 1, threads, [&](int64_t begin, int64_t end) {
    for (int64_t job = begin; job < end; ++job) {
      size_t vi = jobs.size() - 1;
      while (jobs[vi].firstTile > job) --vi;
      const ViewJob& vj = jobs[vi];
      const Projection& proj = vj.view->projection;
      ImageF& image = images[vi];
      const int64_t tile = job - vj.firstTile;
      const TileRect rect = vj.grid.rect(tile);
      if (realistic) clearTile(image, rect, proj, scene.background);
      fragments += rasterizeTile<W>(vj.geometry, vj.bins, tile, rect, proj, scene.background,
                                    [&](const FragmentBatch<W>& batch) {
        // Pad the batch's lanes with its last fragment.
        float x[W], y[W], z[W], bg[W];
        for (int k = 0; k < W; ++k) {
          const int src = k < batch.count ? k : batch.count - 1;
          x[k] = batch.x[src], y[k] = batch.y[src], z[k] = batch.z[src], bg[k] = batch.bg[src];
        }
        const Vec3T<F> world{loadLanes<F>(x), loadLanes<F>(y), loadLanes<F>(z)};
        const RawFragment<F> raw = shade(vi, vj.geometry.particles[batch.particle], world, loadLanes<F>(bg));
        blendBatch(image, batch, raw, scene.coloring, scene.realistic);
      });
      if (!realistic) resolveTile(image, rect);
    }
  });
  if (stats) stats->fragments = fragments.load();
  return images;
}

// The pipeline at the settings' batch width.
template <class Shade>
std::vector<ImageF> renderAtWidth(const Scene& scene, const std::vector<View>& views, int threads, RenderStats* stats,
                                  const RasterSettings& settings, const Shade& shade) {
  if (settings.batchWidth == 1) return renderBillboards<1>(scene, views, threads, stats, shade);
  if (settings.batchWidth == kFragmentBatch) return renderBillboards<kFragmentBatch>(scene, views, threads, stats, shade);
  throw InputError("raster batch width " + std::to_string(settings.batchWidth) + " is not one of 1, " +
                   std::to_string(kFragmentBatch));
}

}  // namespace

std::vector<ImageF> renderFolarViews(const Scene& scene, const std::vector<View>& views, const FrameTables& tables,
                                     int threads, RenderStats* stats, const RasterSettings& settings) {
  FolarScene fs;
  fs.sigma = static_cast<float>(scene.sigma);
  fs.fog = scene.fog;
  fs.laser = scene.laser;
  fs.settings = scene.folar;
  fs.raymap = tables.raymap;
  fs.lsm = tables.lsm;
  fs.ilsm = tables.ilsm;
  return renderAtWidth(scene, views, threads, stats, settings,
                       [&](size_t view, const PreparedParticle& particle, const auto& world, auto bg) {
                         using F = decltype(bg);
                         const Vec3T<F> eye(views[view].projection.camera.position);
                         return folarFragment(fs, eye, world, Vec3T<F>(particle.center), F(particle.radius), bg);
                       });
}

ImageF renderFolar(const Scene& scene, const FrameTables& tables, int threads, RenderStats* stats,
                   const RasterSettings& settings) {
  std::vector<ImageF> images = renderFolarViews(scene, {monoView(scene)}, tables, threads, stats, settings);
  return std::move(images.front());  // a move: copying a frame costs as much as a tenth of rendering it
}

std::vector<ImageF> renderParticleViews(const Scene& scene, const std::vector<View>& views, const LsmSampler& lsm,
                                        int threads, RenderStats* stats, const RasterSettings& settings) {
  ParticleScene ps;
  ps.sigma = static_cast<float>(scene.sigma);
  ps.fog = scene.fog;
  ps.laser = scene.laser;
  ps.lsm = &lsm;
  return renderAtWidth(scene, views, threads, stats, settings,
                       [&](size_t, const PreparedParticle& particle, const auto& world, auto) {
                         using F = decltype(world.x);
                         return particleFragment(ps, world, Vec3T<F>(particle.center), F(particle.radius),
                                                 Vec3T<F>(particle.right), Vec3T<F>(particle.up));
                       });
}

}  // namespace folar
