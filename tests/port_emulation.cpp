#include "port_emulation.h"

#include <xmmintrin.h>

#include <algorithm>
#include <stdexcept>

#include "blend.h"
#include "emulated_lanes.h"
#include "folar_plus_shader.h"
#include "port_tier.h"

namespace folar::test {

namespace {

// FTZ (bit 15) and DAZ (bit 6) of MXCSR, set for a scope on this thread.
class FlushDenormals {
 public:
  explicit FlushDenormals(bool on) : saved_(_mm_getcsr()) {
    if (on) _mm_setcsr(saved_ | 0x8040u);
  }
  ~FlushDenormals() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
};

// A triangle with its vertices snapped to 1/16 pixel instead of 1/256: its clip positions moved
// so that the screen positions lie on the coarser grid (setupTriangle's 1/256 snap then changes
// nothing), its world positions kept.
bool resnapToSixteenth(const SetupTriangle& t, int width, int height, SetupTriangle& out) {
  ClipVertex v[3];
  for (int i = 0; i < 3; ++i) {
    v[i] = t.v[i];
    const double sx = (v[i].x / v[i].w * 0.5 + 0.5) * width, sy = (0.5 - v[i].y / v[i].w * 0.5) * height;
    const double qx = std::nearbyint(sx * 16) / 16, qy = std::nearbyint(sy * 16) / 16;
    v[i].x = (qx / width - 0.5) * 2 * v[i].w;
    v[i].y = (0.5 - qy / height) * 2 * v[i].w;
  }
  return setupTriangle(v, width, height, out);
}

// The view's geometry as the port draws it.
ViewGeometry portGeometry(const Scene& scene, const View& view, const EmulatedPort& port) {
  ViewGeometry g = setupView(scene, view);
  const size_t n = g.particles.size();
  std::vector<std::vector<SetupTriangle>> triangles(n);
  for (size_t i = 0; i < g.triangles.size(); ++i) triangles[g.triangleParticle[i]].push_back(g.triangles[i]);
  for (size_t k = 0; k < n; ++k) {
    PreparedParticle& p = g.particles[k];
    if (port.noEnclosingForm && p.enclosesEye) {
      const Billboard quad = billboardQuad(Particle{p.center, 2 * p.radius}, view.facing);
      triangles[k] = quadTriangles(quad.corners, view.projection, scene.nearPlane);
      p.enclosesEye = false, p.right = Vec3f(quad.right), p.up = Vec3f(quad.up);
    }
    if (port.positions == Positions::SubPixelBits4) {
      std::vector<SetupTriangle> snapped;
      for (const SetupTriangle& t : triangles[k]) {
        SetupTriangle s;
        if (resnapToSixteenth(t, view.projection.width, view.projection.height, s)) snapped.push_back(s);
      }
      triangles[k] = snapped;
    }
  }
  ViewGeometry out;
  for (size_t j = 0; j < n; ++j) {
    const size_t k = port.frontToBack ? n - 1 - j : j;
    out.particles.push_back(g.particles[k]);
    for (const SetupTriangle& t : triangles[k]) {
      out.triangles.push_back(t);
      out.triangleParticle.push_back(static_cast<int32_t>(j));
    }
  }
  return out;
}

// The world position a port interpolates at a covered pixel.
Vec3d fragmentPosition(Positions positions, const SetupTriangle& t, const Coverage& c, const Projection& proj,
                       int px, int py) {
  switch (positions) {
    case Positions::Reference:
    case Positions::SubPixelBits4:
      return interpolateWorld(t, c);
    case Positions::BillboardPlane: {
      const Vec3d eye(proj.camera.position), dir = proj.pixelDirection(px, py);
      const Vec3d normal = cross(t.v[1].world - t.v[0].world, t.v[2].world - t.v[0].world);
      return eye + dir * (dot(t.v[0].world - eye, normal) / dot(dir, normal));
    }
    case Positions::FloatVaryings: {
      Vec3f num{0, 0, 0};
      float den = 0;
      for (int i = 0; i < 3; ++i) {
        const float b = float(c.e[i]) / float(t.area) / float(t.v[i].w);
        num = num + Vec3f(t.v[i].world) * b;
        den += b;
      }
      return Vec3d(num / den);
    }
  }
  throw std::logic_error("unknown positions");
}

ImageF renderView(const Scene& scene, const View& view, const FrameTables& tables, const EmulatedPort& port) {
  const Projection& proj = view.projection;
  const ViewGeometry g = portGeometry(scene, view, port);
  FolarScene fs;
  fs.sigma = static_cast<float>(scene.sigma);
  fs.fog = scene.fog;
  fs.laser = scene.laser;
  fs.settings = scene.folar;
  fs.raymap = tables.raymap, fs.lsm = tables.lsm, fs.ilsm = tables.ilsm;
  const bool realistic = scene.coloring == ColoringMode::Realistic;
  ImageF image(proj.width, proj.height, {"R", "G", "B", "A"});
  if (realistic) clearTile(image, TileRect{0, 0, proj.width - 1, proj.height - 1}, proj, scene.background);
  const Vec3d eye(proj.camera.position);
  for (size_t i = 0; i < g.triangles.size(); ++i) {
    const SetupTriangle& t = g.triangles[i];
    const PreparedParticle& p = g.particles[g.triangleParticle[i]];
    for (int py = t.minY; py <= t.maxY; ++py)
      for (int px = t.minX; px <= t.maxX; ++px) {
        const Coverage c = coverage(t, px, py);
        if (!c.covered) continue;
        const Vec3d world = fragmentPosition(port.positions, t, c, proj, px, py);
        double bg = INFINITY;
        if (scene.background) {
          const Vec3d toFrag = world - eye;
          const double distance = length(toFrag);
          bg = backgroundDistance(scene.background, eye, toFrag / distance);
          if (distance > bg && !port.skipDepthTest) continue;
        }
        const Vec3f fragment(world);
        const RawFragment<float> raw =
            port.shade
                ? port.shade(fs, proj.camera.position, fragment, p.center, p.radius, float(bg), p.enclosesEye)
                : folarVariantFragment(fs, proj.camera.position, fragment, p.center, p.radius, float(bg),
                                       p.enclosesEye);
        if (!realistic) {
          image.at(0, px, py) += raw.tau;
          image.at(1, px, py) += raw.L;
          continue;
        }
        const Rgba<float> color = port.color ? port.color(scene.realistic, raw.tau, raw.L)
                                             : realisticColor(scene.realistic, raw.tau, raw.L);
        const Rgba<float> dst{image.at(0, px, py), image.at(1, px, py), image.at(2, px, py),
                              image.at(3, px, py)};
        const Rgba<float> out = blendOver(color, dst);
        image.at(0, px, py) = out.r, image.at(1, px, py) = out.g, image.at(2, px, py) = out.b,
                        image.at(3, px, py) = out.a;
      }
  }
  if (!realistic)
    for (size_t k = 0; k < image.channels[1].size(); ++k) {
      image.channels[2][k] = folar::logLane(image.channels[1][k]);
      image.channels[3][k] = 1.0f;
    }
  return image;
}

template <class Tag>
RawFragment<float> shadeOn(const FolarScene& s, const Vec3f& eye, const Vec3f& f, const Vec3f& c, float r,
                           float bg, bool enclosing) {
  using E = EmuFloat<Tag>;
  const RawFragment<E> out =
      folarVariantFragment(s, Vec3T<E>(eye), Vec3T<E>(f), Vec3T<E>(c), E(r), E(bg), enclosing);
  return {out.tau.v, out.L.v};
}
template <class Tag>
Rgba<float> colorOn(const RealisticParams& p, float tau, float L) {
  using E = EmuFloat<Tag>;
  const Rgba<E> c = realisticColor(p, E(tau), E(L));
  return {c.r.v, c.g.v, c.b.v, c.a.v};
}

}  // namespace

ImageF renderEmulated(const Scene& scene, const FrameTables& tables, const EmulatedPort& port) {
  const FlushDenormals flush(port.flushDenormals);
  auto place = [&](const View& v) { return shiftedView(v, port.offsetX, port.offsetY); };
  if (!scene.stereo) return renderView(scene, place(monoView(scene)), tables, port);
  std::array<View, 2> eyes = stereoViews(scene);
  if (port.rightEyeWithLeftFrustum && scene.stereo->fovLeft) {
    const Projection& p = eyes[1].projection;
    eyes[1].projection = makeFovProjection(p.camera, *scene.stereo->fovLeft, p.width, p.height);
  }
  return sideBySide(renderView(scene, place(eyes[0]), tables, port),
                    renderView(scene, place(eyes[1]), tables, port));
}

EmulatedLanes emulatedLanes(const std::string& name) {
  struct Entry {
    const char* name;
    EmulatedLanes lanes;
  };
  const Entry entries[] = {
      {"reference", {shadeOn<ReferenceMath>, colorOn<ReferenceMath>}},
      {"glibc-math", {shadeOn<GlibcMath>, colorOn<GlibcMath>}},
      {"spec-bound-math", {shadeOn<SpecBoundMath>, colorOn<SpecBoundMath>}},
      {"spec-bound-absolute-log", {shadeOn<SpecBoundAbsoluteLog>, colorOn<SpecBoundAbsoluteLog>}},
      {"8-bit-filter", {shadeOn<EightBitFilter>, colorOn<EightBitFilter>}},
      {"4-bit-filter", {shadeOn<FourBitFilter>, colorOn<FourBitFilter>}},
      {"naive-expm1", {shadeOn<NaiveExpm1>, colorOn<NaiveExpm1>}},
  };
  for (const Entry& e : entries)
    if (name == e.name) return e.lanes;
  throw std::invalid_argument("no emulated lanes called " + name);
}

bool contractionAvailable() { return __builtin_cpu_supports("fma"); }

}  // namespace folar::test
