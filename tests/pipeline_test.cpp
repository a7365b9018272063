// The rasterizer: coverage, perspective-correct varyings, clipping, determinism, golden images.
#include "pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <glm/glm.hpp>
#include <utility>

#include "binning.h"
#include "ilsm.h"
#include "lsm.h"
#include "raymap.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

Scene baseScene(int size = 64) { return test::group1Scene(size); }

glm::dvec3 g(const Vec3d& v) { return {v.x, v.y, v.z}; }
glm::dvec3 g(const Vec3f& v) { return {v.x, v.y, v.z}; }

// The pixel centre's ray, written out here independently of Projection::pixelDirection.
glm::dvec3 pixelRay(const Scene& s, int px, int py) {
  const double f = 1.0 / std::tan(s.fovYDeg * M_PI / 360.0), aspect = double(s.width) / s.height;
  const double nx = (px + 0.5) / s.width * 2 - 1, ny = 1 - (py + 0.5) / s.height * 2;
  return glm::normalize(g(s.camera.forward) + g(s.camera.right) * (nx * aspect / f) +
                        g(s.camera.up) * (ny / f));
}

// Where the pixel ray meets the quad (corners counter-clockwise), or no hit; margin > 0 demands
// the hit be that far inside every edge (in units of the quad's half-width).
bool rayHitsQuad(const glm::dvec3& eye, const glm::dvec3& dir, const std::array<Vec3d, 4>& q, double margin,
                 glm::dvec3* hit = nullptr) {
  const glm::dvec3 a = g(q[0]), b = g(q[1]), d = g(q[3]);
  const glm::dvec3 u = b - a, v = d - a, n = glm::cross(u, v);
  const double denom = glm::dot(dir, n);
  if (denom == 0) return false;
  const double t = glm::dot(a - eye, n) / denom;
  if (t <= 0) return false;
  const glm::dvec3 p = eye + dir * t;
  const double su = glm::dot(p - a, u) / glm::dot(u, u), sv = glm::dot(p - a, v) / glm::dot(v, v);
  if (hit) *hit = p;
  const double m = margin / 2;
  return su > m && su < 1 - m && sv > m && sv < 1 - m;
}

// The rasterizer's own triangles for one particle.
struct Raster {
  std::vector<SetupTriangle> triangles;
};
Raster rasterParticle(const Scene& s, const Particle& p) {
  return {billboardTriangles(p, makeProjection(s), s.nearPlane)};
}

TEST(Billboard, FacesTheEyeWithHalfWidthR) {
  const Scene s = baseScene();
  const Particle p{{0.3f, -0.2f, 0.1f}, 1.5f};
  const auto q = billboardCorners(p, s.camera);
  const glm::dvec3 c = g(p.center), toEye = glm::normalize(g(s.camera.position) - c);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(glm::dot(g(q[i]) - c, toEye), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(g(q[i]), c), 0.75 * std::sqrt(2.0), 1e-12);
  }
  // Counter-clockwise seen from the eye: the normal points at the eye.
  EXPECT_GT(glm::dot(glm::cross(g(q[1]) - g(q[0]), g(q[3]) - g(q[0])), toEye), 0);
}

// The two triangles of a billboard cover each pixel centre inside the quad exactly once (the
// shared diagonal included), and none outside.
TEST(Coverage, TwoTrianglesShadeEveryCoveredPixelExactlyOnce) {
  test::Random rng(11);
  int64_t insideChecked = 0, diagonalPixels = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Scene s = baseScene(96);
    const Vec3f dir = rng.direction();
    s.camera =
        makeCameraBasis({-dir.x * 3.0, -dir.y * 3.0, -dir.z * 3.0}, {dir.x, dir.y, dir.z}, {0.3, 1, 0.2});
    const Particle p{rng.vec3(-0.5f, 0.5f), rng.uniform(0.3f, 1.5f)};
    const Raster r = rasterParticle(s, p);
    const auto quad = billboardCorners(p, s.camera);
    for (int py = 0; py < s.height; ++py)
      for (int px = 0; px < s.width; ++px) {
        int count = 0;
        for (const SetupTriangle& t : r.triangles) count += coverage(t, px, py).covered;
        ASSERT_LE(count, 1) << "pixel " << px << "," << py << " shaded twice";
        const glm::dvec3 eye = g(s.camera.position), ray = pixelRay(s, px, py);
        if (rayHitsQuad(eye, ray, quad, 1e-3)) {
          ASSERT_EQ(count, 1) << "pixel " << px << "," << py << " inside the quad but not shaded";
          ++insideChecked;
          // Within half a pixel of the shared diagonal (corners 0 and 2 on the screen)?
          const Projection proj = makeProjection(s);
          const ClipVertex d0 = proj.toClip(quad[0]), d2 = proj.toClip(quad[2]);
          const glm::dvec2 a((d0.x / d0.w * 0.5 + 0.5) * s.width, (0.5 - d0.y / d0.w * 0.5) * s.height);
          const glm::dvec2 b((d2.x / d2.w * 0.5 + 0.5) * s.width, (0.5 - d2.y / d2.w * 0.5) * s.height);
          const glm::dvec2 pc(px + 0.5, py + 0.5), ab = b - a;
          const double dist = std::fabs(ab.x * (pc.y - a.y) - ab.y * (pc.x - a.x)) / glm::length(ab);
          diagonalPixels += dist < 0.5;
        } else if (!rayHitsQuad(eye, ray, quad, -1e-3)) {
          ASSERT_EQ(count, 0) << "pixel " << px << "," << py << " outside the quad but shaded";
        }
      }
  }
  std::printf(
      "[ coverage ] %lld inside pixels checked, %lld of them within half a pixel of the shared diagonal\n",
      static_cast<long long>(insideChecked), static_cast<long long>(diagonalPixels));
  EXPECT_GT(insideChecked, 20000);
  EXPECT_GT(diagonalPixels, 50);
}

// The rasterizer steps each edge plane from the bounding box's corner; the decision at every pixel
// equals evaluating the edge function there directly (both exact integers), including the
// triangles that near-plane and guard-band clipping produce.
TEST(Setup, SteppedEdgePlanesEqualTheEdgeFunctionAtEveryPixel) {
  test::Random rng(12);
  int64_t pixels = 0, covered = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Scene s = baseScene(80);
    const Vec3f dir = rng.direction();
    const float distance = trial < 20 ? 0.2f : 3.0f;  // near the eye: clipped quads
    s.camera = makeCameraBasis(Vec3d(dir) * -double(distance), Vec3d(dir), {0.3, 1, 0.2});
    const Particle p{rng.vec3(-0.5f, 0.5f), rng.uniform(0.3f, 2.5f)};
    for (const SetupTriangle& t : rasterParticle(s, p).triangles) {
      Int128 row[3] = {t.edgeOrigin[0], t.edgeOrigin[1], t.edgeOrigin[2]};
      for (int py = t.minY; py <= t.maxY; ++py) {
        Int128 e[3] = {row[0], row[1], row[2]};
        for (int px = t.minX; px <= t.maxX; ++px) {
          const Coverage c = coverage(t, px, py);
          for (int i = 0; i < 3; ++i)
            ASSERT_EQ(static_cast<int64_t>(e[i]), c.e[i]) << px << "," << py << " edge " << i;
          ASSERT_EQ(covers(t, e), c.covered);
          ++pixels, covered += c.covered;
          for (int i = 0; i < 3; ++i) e[i] += t.edgeStepX[i];
        }
        for (int i = 0; i < 3; ++i) row[i] += t.edgeStepY[i];
      }
    }
  }
  EXPECT_GT(pixels, 50000);
  EXPECT_GT(covered, 10000);
}

// Binning: a tile's list holds every triangle that covers one of its pixels, in submission order
// (ascending), and nothing whose bounding box misses the tile.
TEST(Binning, EachTileListsEveryTriangleThatCoversItsPixelsInSubmissionOrder) {
  test::Random rng(13);
  Scene s = baseScene(200);  // 4 x 4 tiles, the last row and column partial
  s.camera = makeCameraBasis({0, 0, 4}, {0, 0, -1}, {0, 1, 0});
  for (int i = 0; i < 60; ++i)
    s.particles.push_back(Particle{rng.vec3(-1.5f, 1.5f), rng.uniform(0.05f, 1.2f)});
  const ViewGeometry geometry = setupView(s, monoView(s));
  const TileGrid grid(s.width, s.height);
  const TileBins bins = binTriangles(geometry.triangles, grid);
  ASSERT_EQ(grid.count(), 16);
  int64_t checked = 0;
  for (int64_t tile = 0; tile < grid.count(); ++tile) {
    const TileRect r = grid.rect(tile);
    for (size_t i = 0; i < geometry.triangles.size(); ++i) {
      const SetupTriangle& t = geometry.triangles[i];
      bool coversTile = false;
      for (int py = r.y0; py <= r.y1 && !coversTile; ++py)
        for (int px = r.x0; px <= r.x1 && !coversTile; ++px) coversTile = coverage(t, px, py).covered;
      const bool boxMeets = t.minX <= r.x1 && t.maxX >= r.x0 && t.minY <= r.y1 && t.maxY >= r.y0;
      const std::vector<int32_t> list(bins.indices.begin() + bins.offsets[tile],
                                      bins.indices.begin() + bins.offsets[tile + 1]);
      const bool listed = std::find(list.begin(), list.end(), int32_t(i)) != list.end();
      if (coversTile) {
        EXPECT_TRUE(listed) << "triangle " << i << " covers tile " << tile << " but is not in its bin";
      }
      if (!boxMeets) {
        EXPECT_FALSE(listed) << "triangle " << i << " misses tile " << tile << " but is in its bin";
      }
      checked += coversTile;
    }
    EXPECT_TRUE(std::is_sorted(bins.indices.begin() + bins.offsets[tile],
                               bins.indices.begin() + bins.offsets[tile + 1]));
  }
  EXPECT_GT(checked, 100);
  // Particles are back to front from the eye.
  for (size_t i = 1; i < geometry.particles.size(); ++i)
    EXPECT_GE(length(Vec3d(geometry.particles[i - 1].center) - Vec3d(s.camera.position)),
              length(Vec3d(geometry.particles[i].center) - Vec3d(s.camera.position)));
}

// Perspective-correct interpolation of the world position (an attribute affine in world space)
// equals the exact ray-plane intersection; affine screen-space interpolation would not.
TEST(Varyings, PerspectiveCorrectWorldPositionIsExact) {
  Scene s = baseScene(128);
  s.camera = makeCameraBasis({2.5, 0.3, 0.4}, {-1, -0.1, -0.2}, {0, 1, 0});
  const Particle p{{0.4f, 0.1f, -0.6f}, 1.8f};
  const Raster r = rasterParticle(s, p);
  const auto quad = billboardCorners(p, s.camera);
  double worst = 0, worstAffine = 0;
  for (const SetupTriangle& t : r.triangles)
    for (int py = t.minY; py <= t.maxY; ++py)
      for (int px = t.minX; px <= t.maxX; ++px) {
        const Coverage c = coverage(t, px, py);
        if (!c.covered) continue;
        glm::dvec3 exact(0);
        rayHitsQuad(g(s.camera.position), pixelRay(s, px, py), quad, -1, &exact);
        worst = std::max(worst, glm::distance(g(interpolateWorld(t, c)), exact));
        glm::dvec3 affine(0);
        for (int i = 0; i < 3; ++i) affine += g(t.v[i].world) * (double(c.e[i]) / double(t.area));
        worstAffine = std::max(worstAffine, glm::distance(affine, exact));
      }
  std::printf("[ varyings ] max error perspective-correct %.3g, affine %.3g (world units)\n", worst,
              worstAffine);
  EXPECT_LT(worst, 1e-4);  // limited by 1/256-pixel vertex snapping
  EXPECT_GT(worstAffine, 100 * worst);
}

// The eye inside a particle, a billboard straddling the near plane, and one behind the eye.
TEST(Clipping, NearPlaneWithTheEyeInsideOrBehindABillboard) {
  Scene s = baseScene(64);
  s.camera = makeCameraBasis({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  auto covered = [&](const Particle& p) {
    const Raster r = rasterParticle(s, p);
    int64_t n = 0, mismatches = 0;
    const auto quad = billboardCorners(p, s.camera);
    for (int py = 0; py < s.height; ++py)
      for (int px = 0; px < s.width; ++px) {
        int count = 0;
        for (const SetupTriangle& t : r.triangles) count += coverage(t, px, py).covered;
        EXPECT_LE(count, 1);
        n += count;
        glm::dvec3 hit(0);
        const glm::dvec3 ray = pixelRay(s, px, py);
        const bool in = rayHitsQuad(glm::dvec3(0), ray, quad, 1e-3, &hit) &&
                        glm::dot(hit, glm::dvec3(0, 0, -1)) > s.nearPlane * 1.01;
        const bool out = !rayHitsQuad(glm::dvec3(0), ray, quad, -1e-3, &hit) ||
                         glm::dot(hit, glm::dvec3(0, 0, -1)) < s.nearPlane * 0.99;
        if ((in && count != 1) || (out && count != 0)) ++mismatches;
      }
    EXPECT_EQ(mismatches, 0);
    return n;
  };
  // Eye inside the spheroid: the billboard, 0.3 in front, covers the whole view.
  EXPECT_EQ(covered(Particle{{0, 0, -0.3f}, 2.0f}), 64 * 64);
  // Beside the eye: the billboard faces it edge-on to the view and crosses the near plane.
  const int64_t side = covered(Particle{{0.6f, 0, -0.05f}, 2.0f});
  EXPECT_GT(side, 0);
  EXPECT_LT(side, 64 * 64);
  // Behind the eye: nothing.
  EXPECT_EQ(covered(Particle{{0, 0, 1.0f}, 2.0f}), 0);
}

// Tables at small resolutions for whole-frame tests.
const test::TestTables& frame() {
  static const test::TestTables t = test::buildTestTables(64, 64);
  return t;
}

ImageF render(const Scene& s, int threads, RenderStats* stats = nullptr) {
  const RaymapSampler raymap(frame().raymap);
  const LsmSampler lsm(frame().lsm, s.sigma);
  const IlsmSampler ilsm(frame().ilsm, s.sigma);
  return renderFolar(s, {&raymap, &lsm, &ilsm}, threads, stats);
}

// Past a cap on the bins' size every tile scans every triangle instead (bounded memory for huge
// triangles over many tiles): the same fragments in the same order, so the same bits.
TEST(Binning, TheUnbinnedFallbackGivesTheBinnedBits) {
  const RaymapSampler raymap(frame().raymap);
  const LsmSampler lsm(frame().lsm, 1.0);
  const IlsmSampler ilsm(frame().ilsm, 1.0);
  Scene s = baseScene(150);
  s.particles = {Particle{{0, 0, 0}, 2.0f}, Particle{{0.3f, 0.1f, -0.2f}, 1.2f},
                 Particle{{-0.4f, 0, 0.3f}, 0.8f}};
  RasterSettings capped;
  capped.maxBinEntries = 1;
  const TileGrid grid(s.width, s.height);
  EXPECT_TRUE(binTriangles(setupView(s, monoView(s)).triangles, grid, 1).all);
  for (ColoringMode mode : {ColoringMode::Raw, ColoringMode::Realistic}) {
    s.coloring = mode;
    const ImageF binned = renderFolar(s, {&raymap, &lsm, &ilsm}, 2),
                 scanned = renderFolar(s, {&raymap, &lsm, &ilsm}, 2, nullptr, capped);
    for (size_t c = 0; c < 4; ++c)
      ASSERT_EQ(0, std::memcmp(binned.channels[c].data(), scanned.channels[c].data(),
                               binned.channels[c].size() * 4))
          << c;
  }
}

// The fragment estimate is an upper bound of what a frame shades and not far above it, and a
// work limit below it refuses the frame before anything is shaded.
TEST(Render, FragmentEstimateBoundsTheFragmentsShadedAndTheLimitRefuses) {
  const RaymapSampler raymap(frame().raymap);
  const LsmSampler lsm(frame().lsm, 1.0);
  const IlsmSampler ilsm(frame().ilsm, 1.0);
  test::Random rng(21);
  for (int trial = 0; trial < 6; ++trial) {
    Scene s = baseScene(100);
    for (int i = 0; i < 20 * trial; ++i)
      s.particles.push_back(Particle{rng.vec3(-1, 1), rng.uniform(0.05f, 1.0f)});
    RenderStats stats;
    renderFolar(s, {&raymap, &lsm, &ilsm}, 2, &stats);
    const int64_t estimate = estimateFragments(setupView(s, monoView(s)));
    EXPECT_GE(estimate, stats.fragments) << trial;
    EXPECT_LE(double(estimate), 1.5 * double(stats.fragments))
        << trial;  // off-screen parts of triangles count
    RasterSettings limited;
    limited.workLimit = stats.fragments / 2;
    EXPECT_THROW(renderFolar(s, {&raymap, &lsm, &ilsm}, 2, nullptr, limited), InputError);
  }
}

// Raw coloring adds the particles' tau and L in submission order (back to front) and writes
// B = ln of the summed G at resolve: B is exactly logLane(G) at every pixel, and G is the two
// single-particle images added back then front. Summing per-particle ln L (or blending B) fails.
TEST(Render, RawResolveWritesTheLogOfTheSummedRadiance) {
  const RaymapSampler raymap(frame().raymap);
  const LsmSampler lsm(frame().lsm, 1.0);
  const IlsmSampler ilsm(frame().ilsm, 1.0);
  Scene both = baseScene(64), back = both, front = both;
  const Particle near{{0.2f, 0.4f, 0.2f}, 1.4f}, far{{0, 0, 0}, 2.0f};  // near is closer to the eye
  both.particles = {near, far};
  back.particles = {far};
  front.particles = {near};
  const ImageF b = renderFolar(both, {&raymap, &lsm, &ilsm}, 2),
               f = renderFolar(front, {&raymap, &lsm, &ilsm}, 2),
               k = renderFolar(back, {&raymap, &lsm, &ilsm}, 2);
  int overlapping = 0;
  for (size_t i = 0; i < b.channels[1].size(); ++i) {
    ASSERT_EQ(test::bitsOf(b.channels[1][i]), test::bitsOf(k.channels[1][i] + f.channels[1][i])) << i;
    ASSERT_EQ(test::bitsOf(b.channels[2][i]), test::bitsOf(logLane(b.channels[1][i]))) << i;
    if (k.channels[1][i] > 0 && f.channels[1][i] > 0) {
      ++overlapping;
      EXPECT_NE(b.channels[2][i], k.channels[2][i] + f.channels[2][i]);
    }
  }
  EXPECT_GT(overlapping, 50);
}

TEST(Render, IdenticalBitsForOneTwoThreeAndEightThreads) {
  Scene s = baseScene(150);  // not a multiple of the tile size
  s.particles = {Particle{{0, 0, 0}, 2.0f}, Particle{{0.3f, 0.1f, -0.2f}, 1.2f},
                 Particle{{-0.4f, 0, 0.3f}, 0.8f}};
  for (FolarVariant variant : {FolarVariant::Thesis, FolarVariant::Plus})
    for (ColoringMode mode : {ColoringMode::Raw, ColoringMode::Realistic}) {
      s.folar.variant = variant;
      s.coloring = mode;
      const ImageF one = render(s, 1);
      for (int threads : {2, 3, 8}) {
        const ImageF many = render(s, threads);
        for (size_t c = 0; c < 4; ++c)
          ASSERT_EQ(0,
                    std::memcmp(one.channels[c].data(), many.channels[c].data(), one.channels[c].size() * 4))
              << "channel " << c << " with " << threads << " threads"
              << (variant == FolarVariant::Plus ? ", plus" : "");
      }
    }
}

TEST(Render, EveryPixelIsAFragmentInTheThesisViewAndOnlyLnLMayBeInfinite) {
  Scene s = baseScene(64);
  RenderStats stats;
  const ImageF img = render(s, 2, &stats);
  EXPECT_EQ(stats.fragments, 64 * 64);  // the quad slightly overfills the 60-degree view
  int64_t lit = 0;
  for (size_t i = 0; i < img.channels[0].size(); ++i) {
    ASSERT_TRUE(std::isfinite(img.channels[0][i]) && std::isfinite(img.channels[1][i]) &&
                img.channels[3][i] == 1.0f);
    ASSERT_TRUE(std::isfinite(img.channels[2][i]) ||
                (img.channels[1][i] == 0 && img.channels[2][i] == -INFINITY));
    lit += img.channels[1][i] > 0;
  }
  EXPECT_GT(lit, 500);
}

TEST(Render, BackgroundHidesFragmentsBehindItAndEndsTheRays) {
  Scene s = baseScene(64);
  const ImageF open = render(s, 2);
  // A wall 0.2 behind the particle's centre, facing the camera: the far part of each chord is cut.
  s.background = Background{{0, -0.2 * 0.851, -0.2 * 0.526}, {0, 0.851, 0.526}, {0.1f, 0.2f, 0.3f}};
  RenderStats stats;
  const ImageF walled = render(s, 2, &stats);
  EXPECT_EQ(stats.fragments, 64 * 64);  // the billboard lies in front of the wall
  double openL = 0, walledL = 0;
  for (size_t i = 0; i < open.channels[1].size(); ++i)
    openL += open.channels[1][i], walledL += walled.channels[1][i];
  EXPECT_LT(walledL, openL);
  // A wall in front of the billboard hides every fragment.
  s.background = Background{{0, 0.5, 0.3}, {0, 0.851, 0.526}, {0, 0, 0}};
  render(s, 2, &stats);
  EXPECT_EQ(stats.fragments, 0);
}

// Golden images (64 x 64, raw): tests/golden/<name>.exr, written by `folar golden --out
// tests/golden --no-tables` (tables: raymap 64, LSM 64, ILSM 64; tests/golden/README.md and
// HISTORY.md). The scenes here are built in code from the same numbers as the set's scene files.
// A mismatch names the channels and pixels that moved.
void checkGoldenImage(const std::string& name, const ImageF& img) {
  const std::string path = std::string(FOLAR_GOLDEN_DIR) + "/" + name + ".exr";
  const ImageF golden = readExr(path);
  ASSERT_EQ(golden.width, img.width);
  for (size_t c = 0; c < golden.channels.size(); ++c) {
    const size_t src = std::find(img.channelNames.begin(), img.channelNames.end(), golden.channelNames[c]) -
                       img.channelNames.begin();
    int moved = 0;
    std::string first;
    for (size_t i = 0; i < golden.channels[c].size(); ++i)
      if (test::bitsOf(golden.channels[c][i]) != test::bitsOf(img.channels[src][i])) {
        if (moved++ < 3)
          first += " (" + std::to_string(i % img.width) + "," + std::to_string(i / img.width) +
                   "): " + std::to_string(golden.channels[c][i]) + " -> " +
                   std::to_string(img.channels[src][i]);
      }
    EXPECT_EQ(moved, 0) << name << " channel " << golden.channelNames[c] << ": " << moved << " pixels moved;"
                        << first;
  }
}

void checkGolden(const std::string& name, const Scene& s) { checkGoldenImage(name, render(s, 2)); }

Scene thesisScene(const Vec3d& view, const Vec3d& up) {
  Scene s = baseScene(64);
  const Vec3d d = normalize(view);
  s.camera = makeCameraBasis(d * -1.73, view, up);
  return s;
}

TEST(Golden, Group1) {
  checkGolden("group1-sigma1-64", thesisScene({0, -0.851, -0.526}, {0, -0.526, -0.851}));
}
// Stereo for ports of the VR path: Group 1 through the headset preset's asymmetric frusta (left
// eye's angles, right eye mirrored), ipd 0.064, billboards facing each eye; the two eyes side by
// side (left | right), 64 x 64 each.
TEST(Golden, Group1StereoHeadsetEyeFacing) {
  Scene s = thesisScene({0, -0.851, -0.526}, {0, -0.526, -0.851});
  StereoParams st;
  st.fovLeft = kHeadsetFovLeftEye;
  st.fovRight = mirrored(kHeadsetFovLeftEye);
  st.width = st.height = 64;
  st.facing = BillboardFacing::Eye;
  s.stereo = st;
  const RaymapSampler raymap(frame().raymap);
  const LsmSampler lsm(frame().lsm, s.sigma);
  const IlsmSampler ilsm(frame().ilsm, s.sigma);
  const auto eyes = stereoViews(s);
  const std::vector<ImageF> img = renderFolarViews(s, {eyes[0], eyes[1]}, {&raymap, &lsm, &ilsm}, 2);
  checkGoldenImage("group1-sigma1-stereo-headset-64", sideBySide(img[0], img[1]));
}
// The fast path off (llvmpipe's check): every fragment through the scalar float shader, one at a
// time, gives every vector instruction set's bits for the golden scenes, both colorings and both
// shaders (FOLAR in both variants), with particles overlapping.
TEST(Render, TheScalarPathGivesEveryInstructionSetsBitsOnTheGoldenScenes) {
  const RaymapSampler raymap(frame().raymap);
  const LsmSampler lsm(frame().lsm, 1.0);
  const IlsmSampler ilsm(frame().ilsm, 1.0);
  const FrameTables tables{&raymap, &lsm, &ilsm};
  const std::pair<Vec3d, Vec3d> groups[] = {{{0, -0.851, -0.526}, {0, -0.526, -0.851}},
                                            {{0.577, -0.577, 0.577}, {0.408, 0.816, 0.408}},
                                            {{0, 0, -1}, {0, 1, 0}}};
  int compared = 0;
  for (const auto& [view, up] : groups)
    for (ColoringMode mode : {ColoringMode::Raw, ColoringMode::Realistic}) {
      Scene s = thesisScene(view, up);
      s.coloring = mode;
      s.particles.push_back(Particle{{0.3f, 0.1f, -0.2f}, 1.2f});  // overlapping fragments blend in order
      for (int shader = 0; shader < 3; ++shader) {  // FOLAR's thesis and plus variants, the classic fog
        const bool classic = shader == 2;
        s.folar.variant = shader == 1 ? FolarVariant::Plus : FolarVariant::Thesis;
        auto renderWith = [&](Isa isa) {
          RasterSettings settings;
          settings.isa = isa;
          return classic ? renderParticleViews(s, {monoView(s)}, lsm, 2, nullptr, settings).front()
                         : renderFolar(s, tables, 2, nullptr, settings);
        };
        const ImageF scalar = renderWith(Isa::Scalar);
        for (Isa isa : supportedIsas()) {
          if (isa == Isa::Scalar) continue;
          const ImageF lanes = renderWith(isa);
          for (size_t c = 0; c < 4; ++c)
            ASSERT_EQ(0, std::memcmp(scalar.channels[c].data(), lanes.channels[c].data(),
                                     scalar.channels[c].size() * 4))
                << "channel " << c
                << (classic       ? " classic "
                    : shader == 1 ? " FOLAR plus "
                                  : " FOLAR ")
                << isaName(isa);
          ++compared;
        }
      }
    }
  EXPECT_EQ(compared, 18 * int(supportedIsas().size() - 1));
  if (supportedIsas().size() < 4)
    std::printf("[ isa ] this CPU lacks some vector sets; compared %d frames\n", compared);
}

TEST(Golden, Group2) {
  checkGolden("group2-sigma1-64", thesisScene({0.577, -0.577, 0.577}, {0.408, 0.816, 0.408}));
}
TEST(Golden, Group3) { checkGolden("group3-sigma1-64", thesisScene({0, 0, -1}, {0, 1, 0})); }

// The plus variant's golden images (docs/method.md section 8): the same three views.
Scene plusScene(const Vec3d& view, const Vec3d& up) {
  Scene s = thesisScene(view, up);
  s.folar.variant = FolarVariant::Plus;
  return s;
}
TEST(Golden, Group1Plus) {
  checkGolden("group1-sigma1-plus-64", plusScene({0, -0.851, -0.526}, {0, -0.526, -0.851}));
}
TEST(Golden, Group2Plus) {
  checkGolden("group2-sigma1-plus-64", plusScene({0.577, -0.577, 0.577}, {0.408, 0.816, 0.408}));
}
TEST(Golden, Group3Plus) { checkGolden("group3-sigma1-plus-64", plusScene({0, 0, -1}, {0, 1, 0})); }

}  // namespace
}  // namespace folar
