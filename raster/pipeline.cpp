#include "pipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "parallel.h"
#include "folar_shader.h"
#include "particle_shader.h"

namespace folar {

namespace {

// Guard band: clip x and y to |x|, |y| <= kGuard w, so that fixed-point coordinates stay small.
constexpr double kGuard = 1024.0;

using Int128 = __int128;

}  // namespace

Billboard billboardQuad(const Particle& particle, const CameraBasis& facing) {
  const Vec3d c = Vec3d(particle.center);
  const double radius = 0.5 * particle.size;
  Vec3d n = Vec3d(facing.position) - c;
  const double len = length(n);
  n = len > 0 ? n / len : -Vec3d(facing.forward);
  Vec3d right = cross(Vec3d(facing.up), n);
  if (length(right) < 1e-9) right = Vec3d(facing.right);  // eye straight above or below the centre
  right = normalize(right);
  const Vec3d up = cross(n, right);
  return {{c - right * radius - up * radius, c + right * radius - up * radius, c + right * radius + up * radius,
           c - right * radius + up * radius},
          right,
          up};
}

namespace {

// One clipping plane: keep where dist(v) >= 0.
template <class Dist> std::vector<ClipVertex> clipPlane(const std::vector<ClipVertex>& in, Dist dist) {
  std::vector<ClipVertex> out;
  for (size_t i = 0; i < in.size(); ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % in.size()];
    const double da = dist(a), db = dist(b);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.w + (b.w - a.w) * t,
                     a.world + (b.world - a.world) * t});
    }
  }
  return out;
}

}  // namespace

std::vector<ClipVertex> clipNear(const std::array<ClipVertex, 3>& triangle, double nearPlane) {
  std::vector<ClipVertex> poly(triangle.begin(), triangle.end());
  poly = clipPlane(poly, [&](const ClipVertex& v) { return v.w - nearPlane; });
  if (poly.size() < 3) return {};
  return poly;
}

namespace {

std::vector<ClipVertex> clipGuardBand(std::vector<ClipVertex> poly) {
  poly = clipPlane(poly, [](const ClipVertex& v) { return kGuard * v.w - v.x; });
  if (poly.size() >= 3) poly = clipPlane(poly, [](const ClipVertex& v) { return kGuard * v.w + v.x; });
  if (poly.size() >= 3) poly = clipPlane(poly, [](const ClipVertex& v) { return kGuard * v.w - v.y; });
  if (poly.size() >= 3) poly = clipPlane(poly, [](const ClipVertex& v) { return kGuard * v.w + v.y; });
  if (poly.size() < 3) return {};
  return poly;
}

}  // namespace

bool setupTriangle(const ClipVertex (&v)[3], int width, int height, SetupTriangle& t) {
  const double scale = double(1 << kSubPixelBits);
  for (int i = 0; i < 3; ++i) {
    t.v[i] = v[i];
    const double sx = (v[i].x / v[i].w * 0.5 + 0.5) * width, sy = (0.5 - v[i].y / v[i].w * 0.5) * height;
    t.x[i] = std::llround(sx * scale);
    t.y[i] = std::llround(sy * scale);
  }
  auto areaOf = [&] {
    return Int128(t.x[2] - t.x[1]) * (t.y[0] - t.y[1]) - Int128(t.y[2] - t.y[1]) * (t.x[0] - t.x[1]);
  };
  Int128 area = areaOf();
  if (area == 0) return false;
  if (area < 0) {
    std::swap(t.x[1], t.x[2]);
    std::swap(t.y[1], t.y[2]);
    std::swap(t.v[1], t.v[2]);
    area = -area;
  }
  t.area = static_cast<int64_t>(area);
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const int64_t dx = t.x[b] - t.x[a], dy = t.y[b] - t.y[a];
    t.includeZero[i] = dy > 0 || (dy == 0 && dx < 0);
  }
  const int64_t half = int64_t(1) << (kSubPixelBits - 1), one = int64_t(1) << kSubPixelBits;
  auto firstPixel = [&](int64_t fixedMin) { return static_cast<int>((fixedMin - half + one - 1) >> kSubPixelBits); };
  auto lastPixel = [&](int64_t fixedMax) { return static_cast<int>((fixedMax - half) >> kSubPixelBits); };
  t.minX = std::max(0, firstPixel(std::min({t.x[0], t.x[1], t.x[2]})));
  t.maxX = std::min(width - 1, lastPixel(std::max({t.x[0], t.x[1], t.x[2]})));
  t.minY = std::max(0, firstPixel(std::min({t.y[0], t.y[1], t.y[2]})));
  t.maxY = std::min(height - 1, lastPixel(std::max({t.y[0], t.y[1], t.y[2]})));
  return t.minX <= t.maxX && t.minY <= t.maxY;
}

Coverage coverage(const SetupTriangle& t, int px, int py) {
  const int64_t cx = (int64_t(px) << kSubPixelBits) + (int64_t(1) << (kSubPixelBits - 1));
  const int64_t cy = (int64_t(py) << kSubPixelBits) + (int64_t(1) << (kSubPixelBits - 1));
  Coverage c{true, {}};
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const Int128 e = Int128(t.x[b] - t.x[a]) * (cy - t.y[a]) - Int128(t.y[b] - t.y[a]) * (cx - t.x[a]);
    c.e[i] = static_cast<int64_t>(e);
    if (e < 0 || (e == 0 && !t.includeZero[i])) c.covered = false;
  }
  return c;
}

Vec3d interpolateWorld(const SetupTriangle& t, const Coverage& c) {
  // Barycentrics b_i = e_i / area; perspective-correct: sum b_i P_i / w_i over sum b_i / w_i.
  Vec3d num{0, 0, 0};
  double den = 0;
  for (int i = 0; i < 3; ++i) {
    const double b = double(c.e[i]) / double(t.area) / t.v[i].w;
    num = num + t.v[i].world * b;
    den += b;
  }
  return num / den;
}

std::vector<SetupTriangle> billboardTriangles(const Particle& particle, const Projection& proj, double nearPlane) {
  return quadTriangles(billboardCorners(particle, proj.camera), proj, nearPlane);
}

std::vector<SetupTriangle> quadTriangles(const std::array<Vec3d, 4>& corners, const Projection& proj, double nearPlane) {
  ClipVertex cv[4];
  for (int i = 0; i < 4; ++i) cv[i] = proj.toClip(corners[i]);
  std::vector<SetupTriangle> triangles;
  for (const std::array<ClipVertex, 3>& tri :
       {std::array<ClipVertex, 3>{cv[0], cv[1], cv[2]}, std::array<ClipVertex, 3>{cv[0], cv[2], cv[3]}}) {
    std::vector<ClipVertex> poly = clipNear(tri, nearPlane);
    if (poly.empty()) continue;
    poly = clipGuardBand(poly);
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
      const ClipVertex fan[3] = {poly[0], poly[k], poly[k + 1]};
      SetupTriangle st;
      if (setupTriangle(fan, proj.width, proj.height, st)) triangles.push_back(st);
    }
  }
  return triangles;
}

namespace {

// A particle's triangles after clipping and setup, and what its fragments share.
struct PreparedParticle {
  Vec3f center;
  float radius;
  Vec3f right, up;  // the quad's axes
  std::vector<SetupTriangle> triangles;
};

struct Batch {
  int count = 0;
  int pixel[kFragmentBatch];
  float x[kFragmentBatch], y[kFragmentBatch], z[kFragmentBatch], bg[kFragmentBatch];
};

// One view's particles, back to front as seen from the point the billboards face (stable for
// equal distances; engines sort once for the centre eye in stereo), through the vertex stage,
// clipping and setup.
std::vector<PreparedParticle> prepareParticles(const Scene& scene, const View& view) {
  const Vec3d from = Vec3d(view.facing.position);
  std::vector<size_t> order(scene.particles.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return length(Vec3d(scene.particles[a].center) - from) > length(Vec3d(scene.particles[b].center) - from);
  });
  std::vector<PreparedParticle> prepared;
  for (size_t index : order) {
    const Particle& p = scene.particles[index];
    const Billboard quad = billboardQuad(p, view.facing);
    prepared.push_back({p.center, 0.5f * p.size, Vec3f(quad.right), Vec3f(quad.up),
                        quadTriangles(quad.corners, view.projection, scene.nearPlane)});
  }
  return prepared;
}

using FL = FloatLanes<kFragmentBatch>;

// The rasterizer and blending for any fragment stage: shade(view index, particle, world position
// lanes, background distance lanes) returns tau and L, colored as the scene says.
template <class Shade>
std::vector<ImageF> renderBillboards(const Scene& scene, const std::vector<View>& views, int threads, RenderStats* stats,
                                     const Shade& shade) {
  struct ViewJob {
    const View* view;
    std::vector<PreparedParticle> particles;
    int tilesX;
    int64_t firstTile;
  };
  std::vector<ViewJob> jobs;
  std::vector<ImageF> images;
  int64_t tiles = 0;
  for (const View& v : views) {
    const int w = v.projection.width, h = v.projection.height;
    const int tilesX = (w + kTileSize - 1) / kTileSize, tilesY = (h + kTileSize - 1) / kTileSize;
    jobs.push_back({&v, prepareParticles(scene, v), tilesX, tiles});
    tiles += int64_t(tilesX) * tilesY;
    images.emplace_back(w, h, std::vector<std::string>{"R", "G", "B", "A"});
  }
  const bool realistic = scene.coloring == ColoringMode::Realistic;
  std::atomic<int64_t> fragments{0};

  parallelFor(tiles, 1, threads, [&](int64_t begin, int64_t end) {
    for (int64_t job = begin; job < end; ++job) {
      size_t vi = jobs.size() - 1;
      while (jobs[vi].firstTile > job) --vi;
      const ViewJob& vj = jobs[vi];
      const Projection& proj = vj.view->projection;
      ImageF& image = images[vi];
      const int width = proj.width, height = proj.height;
      const Vec3d eye = Vec3d(proj.camera.position);
      const int64_t tile = job - vj.firstTile;
      const int x0 = int(tile % vj.tilesX) * kTileSize, y0 = int(tile / vj.tilesX) * kTileSize;
      const int x1 = std::min(width, x0 + kTileSize) - 1, y1 = std::min(height, y0 + kTileSize) - 1;
      int64_t tileFragments = 0;
      // Realistic coloring blends over the background plane's colour where the pixel ray meets it.
      if (realistic && scene.background) {
        for (int py = y0; py <= y1; ++py)
          for (int px = x0; px <= x1; ++px) {
            if (std::isfinite(backgroundDistance(scene.background, eye, proj.pixelDirection(px, py)))) {
              image.at(0, px, py) = scene.background->color.x;
              image.at(1, px, py) = scene.background->color.y;
              image.at(2, px, py) = scene.background->color.z;
              image.at(3, px, py) = 1.0f;
            }
          }
      }
      for (const PreparedParticle& particle : vj.particles) {
        Batch batch;
        auto flush = [&] {
          if (batch.count == 0) return;
          float bx[kFragmentBatch], by[kFragmentBatch], bz[kFragmentBatch], bb[kFragmentBatch];
          for (int k = 0; k < kFragmentBatch; ++k) {
            const int src = k < batch.count ? k : batch.count - 1;  // pad with the last fragment
            bx[k] = batch.x[src], by[k] = batch.y[src], bz[k] = batch.z[src], bb[k] = batch.bg[src];
          }
          const RawFragment<FL> raw =
              shade(vi, particle, Vec3T<FL>{FL::load(bx), FL::load(by), FL::load(bz)}, FL::load(bb));
          const Rgba<FL> color = realistic ? realisticColor(scene.realistic, raw.tau, raw.L) : Rgba<FL>{};
          for (int k = 0; k < batch.count; ++k) {
            const int px = batch.pixel[k] % width, py = batch.pixel[k] / width;
            if (!realistic) {
              image.at(0, px, py) += raw.tau[k];
              image.at(1, px, py) += raw.L[k];
            } else {
              const Rgba<float> dst{image.at(0, px, py), image.at(1, px, py), image.at(2, px, py), image.at(3, px, py)};
              const Rgba<float> out = blendOver(Rgba<float>{color.r[k], color.g[k], color.b[k], color.a[k]}, dst);
              image.at(0, px, py) = out.r, image.at(1, px, py) = out.g, image.at(2, px, py) = out.b;
              image.at(3, px, py) = out.a;
            }
          }
          tileFragments += batch.count;
          batch.count = 0;
        };
        for (const SetupTriangle& t : particle.triangles) {
          const int ax = std::max(t.minX, x0), bx = std::min(t.maxX, x1);
          const int ay = std::max(t.minY, y0), by = std::min(t.maxY, y1);
          for (int py = ay; py <= by; ++py)
            for (int px = ax; px <= bx; ++px) {
              const Coverage c = coverage(t, px, py);
              if (!c.covered) continue;
              const Vec3d world = interpolateWorld(t, c);
              const Vec3d toFrag = world - eye;
              const double distance = length(toFrag);
              const double bg = backgroundDistance(scene.background, eye, toFrag / distance);
              if (distance > bg) continue;  // depth test: behind the opaque background
              const int k = batch.count++;
              batch.pixel[k] = py * width + px;
              batch.x[k] = float(world.x), batch.y[k] = float(world.y), batch.z[k] = float(world.z);
              batch.bg[k] = float(bg);
              if (batch.count == kFragmentBatch) flush();
            }
        }
        flush();
      }
      if (!realistic) {
        for (int py = y0; py <= y1; ++py)
          for (int px = x0; px <= x1; ++px) {
            image.at(2, px, py) = logLane(image.at(1, px, py));  // ln L; -inf where L = 0
            image.at(3, px, py) = 1.0f;
          }
      }
      fragments += tileFragments;
    }
  });
  if (stats) stats->fragments = fragments.load();
  return images;
}

}  // namespace

std::vector<ImageF> renderFolarViews(const Scene& scene, const std::vector<View>& views, const FrameTables& tables,
                                     int threads, RenderStats* stats) {
  FolarScene fs;
  fs.sigma = static_cast<float>(scene.sigma);
  fs.fog = scene.fog;
  fs.laser = scene.laser;
  fs.settings = scene.folar;
  fs.raymap = tables.raymap;
  fs.lsm = tables.lsm;
  fs.ilsm = tables.ilsm;
  return renderBillboards(scene, views, threads, stats,
                          [&](size_t view, const PreparedParticle& particle, const Vec3T<FL>& world, FL bg) {
                            const Vec3T<FL> eye(views[view].projection.camera.position);
                            return folarFragment(fs, eye, world, Vec3T<FL>(particle.center), FL(particle.radius), bg);
                          });
}

ImageF renderFolar(const Scene& scene, const FrameTables& tables, int threads, RenderStats* stats) {
  std::vector<ImageF> images = renderFolarViews(scene, {monoView(scene)}, tables, threads, stats);
  return std::move(images.front());  // a move: copying a frame costs as much as a tenth of rendering it
}

std::vector<ImageF> renderParticleViews(const Scene& scene, const std::vector<View>& views, const LsmSampler& lsm,
                                        int threads, RenderStats* stats) {
  ParticleScene ps;
  ps.sigma = static_cast<float>(scene.sigma);
  ps.fog = scene.fog;
  ps.laser = scene.laser;
  ps.lsm = &lsm;
  return renderBillboards(scene, views, threads, stats,
                          [&](size_t, const PreparedParticle& particle, const Vec3T<FL>& world, FL) {
                            return particleFragment(ps, world, Vec3T<FL>(particle.center), FL(particle.radius),
                                                    Vec3T<FL>(particle.right), Vec3T<FL>(particle.up));
                          });
}

}  // namespace folar
