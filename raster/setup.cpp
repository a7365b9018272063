#include "setup.h"

#include <algorithm>
#include <cmath>

#include "vertex_stage.h"

namespace folar {

namespace {
constexpr int64_t kHalfPixel = int64_t(1) << (kSubPixelBits - 1), kOnePixel = int64_t(1) << kSubPixelBits;
}  // namespace

bool setupTriangle(const ClipVertex (&v)[3], int width, int height, SetupTriangle& t) {
  const double scale = double(kOnePixel);
  for (int i = 0; i < 3; ++i) {
    t.v[i] = v[i];
    const double sx = (v[i].x / v[i].w * 0.5 + 0.5) * width, sy = (0.5 - v[i].y / v[i].w * 0.5) * height;
    t.x[i] = std::llround(sx * scale);
    t.y[i] = std::llround(sy * scale);
  }
  Int128 area = Int128(t.x[2] - t.x[1]) * (t.y[0] - t.y[1]) - Int128(t.y[2] - t.y[1]) * (t.x[0] - t.x[1]);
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
  auto firstPixel = [](int64_t fixedMin) {
    return static_cast<int>((fixedMin - kHalfPixel + kOnePixel - 1) >> kSubPixelBits);
  };
  auto lastPixel = [](int64_t fixedMax) {
    return static_cast<int>((fixedMax - kHalfPixel) >> kSubPixelBits);
  };
  t.minX = std::max(0, firstPixel(std::min({t.x[0], t.x[1], t.x[2]})));
  t.maxX = std::min(width - 1, lastPixel(std::max({t.x[0], t.x[1], t.x[2]})));
  t.minY = std::max(0, firstPixel(std::min({t.y[0], t.y[1], t.y[2]})));
  t.maxY = std::min(height - 1, lastPixel(std::max({t.y[0], t.y[1], t.y[2]})));
  if (!(t.minX <= t.maxX && t.minY <= t.maxY)) return false;
  // Edge planes: E_i(c) = dx_i (cy - ya) - dy_i (cx - xa) at pixel centres c one pixel apart.
  const int64_t cx = (int64_t(t.minX) << kSubPixelBits) + kHalfPixel,
                cy = (int64_t(t.minY) << kSubPixelBits) + kHalfPixel;
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const int64_t dx = t.x[b] - t.x[a], dy = t.y[b] - t.y[a];
    t.edgeOrigin[i] = Int128(dx) * (cy - t.y[a]) - Int128(dy) * (cx - t.x[a]);
    t.edgeStepX[i] = -dy * kOnePixel;
    t.edgeStepY[i] = dx * kOnePixel;
  }
  return true;
}

Coverage coverage(const SetupTriangle& t, int px, int py) {
  const int64_t cx = (int64_t(px) << kSubPixelBits) + kHalfPixel,
                cy = (int64_t(py) << kSubPixelBits) + kHalfPixel;
  Coverage c{true, {}};
  Int128 e[3];
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    e[i] = Int128(t.x[b] - t.x[a]) * (cy - t.y[a]) - Int128(t.y[b] - t.y[a]) * (cx - t.x[a]);
    c.e[i] = static_cast<int64_t>(e[i]);
  }
  c.covered = covers(t, e);
  return c;
}

Vec3d interpolateWorld(const SetupTriangle& t, const int64_t (&e)[3]) {
  Vec3d num{0, 0, 0};
  double den = 0;
  for (int i = 0; i < 3; ++i) {
    const double b = double(e[i]) / double(t.area) / t.v[i].w;
    num = num + t.v[i].world * b;
    den += b;
  }
  return num / den;
}

namespace {

// A quad's corners through the vertex stage, clipping and setup; emit(triangle) per triangle.
template <class Emit>
void setupQuad(const std::array<Vec3d, 4>& corners, const Projection& proj, double nearPlane, Emit emit) {
  const ClippedTriangles clipped = clipQuad(quadClipVertices(corners, proj), nearPlane);
  for (int k = 0; k < clipped.count; ++k) {
    const ClipVertex fan[3] = {clipped.t[k][0], clipped.t[k][1], clipped.t[k][2]};
    SetupTriangle st;
    if (setupTriangle(fan, proj.width, proj.height, st)) emit(st);
  }
}

}  // namespace

std::vector<SetupTriangle> quadTriangles(const std::array<Vec3d, 4>& corners, const Projection& proj,
                                         double nearPlane) {
  std::vector<SetupTriangle> triangles;
  setupQuad(corners, proj, nearPlane, [&](const SetupTriangle& t) { triangles.push_back(t); });
  return triangles;
}

std::vector<SetupTriangle> billboardTriangles(const Particle& particle, const Projection& proj,
                                              double nearPlane) {
  return quadTriangles(billboardCorners(particle, proj.camera), proj, nearPlane);
}

bool enclosesEye(const Particle& particle, const Vec3f& eye) {
  return length(Vec3d(eye) - Vec3d(particle.center)) < 0.5 * double(particle.size);
}

Billboard enclosingQuad(const Projection& proj, double nearPlane) {
  const double depth = 2 * nearPlane, margin = 1.25;
  const Vec3d eye(proj.camera.position), forward(proj.camera.forward), right(proj.camera.right),
      up(proj.camera.up);
  // The inverse of Projection::toClip at NDC (nx, ny) and this depth.
  auto corner = [&](double nx, double ny) {
    return eye + forward * depth + right * (depth * (nx * proj.aspect + proj.shiftX) / proj.focal) +
           up * (depth * (ny + proj.shiftY) / proj.focal);
  };
  return {
      {corner(-margin, -margin), corner(margin, -margin), corner(margin, margin), corner(-margin, margin)},
      right,
      up};
}

ViewGeometry setupView(const Scene& scene, const View& view) {
  const Vec3d from(view.facing.position);
  const size_t n = scene.particles.size();
  std::vector<double> distance(n);
  for (size_t i = 0; i < n; ++i) distance[i] = length(Vec3d(scene.particles[i].center) - from);
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return distance[a] > distance[b]; });
  ViewGeometry g;
  g.particles.reserve(n);
  for (size_t index : order) {
    const Particle& p = scene.particles[index];
    const bool encloses = enclosesEye(p, view.projection.camera.position);
    const Billboard quad =
        encloses ? enclosingQuad(view.projection, scene.nearPlane) : billboardQuad(p, view.facing);
    const int32_t id = static_cast<int32_t>(g.particles.size());
    g.particles.push_back({p.center, 0.5f * p.size, Vec3f(quad.right), Vec3f(quad.up), encloses});
    setupQuad(quad.corners, view.projection, scene.nearPlane, [&](const SetupTriangle& t) {
      g.triangles.push_back(t);
      g.triangleParticle.push_back(id);
    });
  }
  return g;
}

}  // namespace folar
