// What a port must reproduce to reach the exact tier (docs/method.md section 9), each statement
// pinned: an independent transcription of the statement as the page words it gives the
// reference's bits, and the reading a porter could take instead does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "binning.h"
#include "elementary.h"
#include "lut_sampling.h"
#include "rasterize.h"
#include "raymarch.h"
#include "setup.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

using test::bitsOf;

const test::TestTables& tables() {
  static const test::TestTables t = test::buildTestTables(64, 64, 1.0f, 2.5);
  return t;
}

float lerpF(float a, float b, float f) { return (1.0f - f) * a + f * b; }

// --- set-up: NDC to fixed point, rounding, the tie rule ------------------------------------------

// A clip vertex at screen position (sx, sy) pixels (y down) of a W x H image, at depth w.
ClipVertex atScreen(double sx, double sy, double w, int width, int height) {
  return {(sx / width - 0.5) * 2 * w, (0.5 - sy / height) * 2 * w, w, {sx, sy, w}};
}

// Screen position s = (x / w * 0.5 + 0.5) W, (0.5 - y / w * 0.5) H in double, times 256, rounded to
// the nearest integer with halves away from zero (llround), not to even.
TEST(Exactness, VerticesSnapToTheNearest256thOfAPixelWithHalvesAwayFromZero) {
  const int W = 64, H = 48;
  // x at 10 + 1.5/256 and 20 + 2.5/256 pixels: halves; y at an exact 1/256 and a third.
  const ClipVertex v[3] = {atScreen(10 + 1.5 / 256, 5 + 3.0 / 256, 1.5, W, H),
                           atScreen(20 + 2.5 / 256, 30.0 + 1.0 / 3, 2.0, W, H), atScreen(3, 40, 1.0, W, H)};
  SetupTriangle t;
  ASSERT_TRUE(setupTriangle(v, W, H, t));
  std::vector<int64_t> xs(t.x, t.x + 3), ys(t.y, t.y + 3);
  auto has = [](const std::vector<int64_t>& s, int64_t value) {
    return std::count(s.begin(), s.end(), value) == 1;
  };
  EXPECT_TRUE(has(xs, 10 * 256 + 2)) << "1.5 rounds away from zero to 2 (to even would be 2 too)";
  EXPECT_TRUE(has(xs, 20 * 256 + 3)) << "2.5 rounds to 3, not to the even 2";
  EXPECT_TRUE(has(ys, 5 * 256 + 3));
  EXPECT_TRUE(has(ys, std::llround((30.0 + 1.0 / 3) * 256)));
  EXPECT_TRUE(has(xs, 3 * 256) && has(ys, 40 * 256));
}

// The documented rule, transcribed: after the vertices are ordered so that twice the signed area
// (x2 - x1)(y0 - y1) - (y2 - y1)(x0 - x1) is positive, edge i runs from vertex a = i + 1 to b = i + 2
// (mod 3), E_i(p) = (xb - xa)(py - ya) - (yb - ya)(px - xa) at the pixel centre p = (256 px + 128,
// 256 py + 128); a pixel is covered when every E_i > 0, or E_i = 0 on an edge with dy > 0, or
// dy = 0 and dx < 0.
bool documentedCoverage(const int64_t (&x)[3], const int64_t (&y)[3], int px, int py,
                        bool bottomRight = false) {
  int64_t X[3] = {x[0], x[1], x[2]}, Y[3] = {y[0], y[1], y[2]};
  if ((X[2] - X[1]) * (Y[0] - Y[1]) - (Y[2] - Y[1]) * (X[0] - X[1]) < 0)
    std::swap(X[1], X[2]), std::swap(Y[1], Y[2]);
  const int64_t cx = 256 * int64_t(px) + 128, cy = 256 * int64_t(py) + 128;
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a], e = dx * (cy - Y[a]) - dy * (cx - X[a]);
    const bool tie = bottomRight ? (dy < 0 || (dy == 0 && dx > 0)) : (dy > 0 || (dy == 0 && dx < 0));
    if (e < 0 || (e == 0 && !tie)) return false;
  }
  return true;
}

// Pixel centres exactly on the shared edges of a fan of triangles: the documented rule decides every
// pixel as coverage() does, and each shared pixel belongs to exactly one triangle; the mirrored
// (bottom-right) rule gives some of those pixels to the other triangle.
TEST(Exactness, TheTieRuleGivesEachPixelCentreOnASharedEdgeToTheDocumentedTriangle) {
  const int W = 40, H = 40;
  // A centre vertex at a pixel centre, and a ring of vertices whose edges to it cross pixel centres.
  const double c = 20.5;
  const double ring[][2] = {{c, 0.5},  {36.5, 4.5}, {39.5, c}, {36.5, 36.5},
                            {c, 39.5}, {4.5, 36.5}, {0.5, c},  {4.5, 4.5}};
  std::vector<SetupTriangle> fan;
  for (int k = 0; k < 8; ++k) {
    const double* a = ring[k];
    const double* b = ring[(k + 1) % 8];
    const ClipVertex v[3] = {atScreen(c, c, 1, W, H), atScreen(a[0], a[1], 1, W, H),
                             atScreen(b[0], b[1], 1, W, H)};
    SetupTriangle t;
    ASSERT_TRUE(setupTriangle(v, W, H, t));
    fan.push_back(t);
  }
  int64_t onEdges = 0, mirroredDiffers = 0;
  for (int py = 0; py < H; ++py)
    for (int px = 0; px < W; ++px) {
      int owners = 0;
      for (const SetupTriangle& t : fan) {
        const Coverage cov = coverage(t, px, py);
        ASSERT_EQ(cov.covered, documentedCoverage(t.x, t.y, px, py)) << px << "," << py;
        owners += cov.covered;
        bool tie = false;
        for (int i = 0; i < 3; ++i) tie |= cov.e[i] == 0;
        onEdges += tie && cov.covered;
        mirroredDiffers += documentedCoverage(t.x, t.y, px, py, true) != cov.covered;
      }
      ASSERT_LE(owners, 1) << px << "," << py;
    }
  EXPECT_GT(onEdges, 20);
  EXPECT_GT(mirroredDiffers, 20);
}

// The world position at a covered pixel: b_i = (double(E_i) / double(area)) / w_i, P = sum_i b_i P_i
// over sum_i b_i in double (i = 0, 1, 2), the fragment float(P); not float interpolation.
TEST(Exactness, TheWorldPositionIsInterpolatedInDoubleThenRoundedToFloat) {
  test::Random rng(21);
  int64_t pixels = 0, floatDiffers = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Scene s = test::group1Scene(48);
    const Vec3f dir = rng.direction();
    s.camera = makeCameraBasis(Vec3d(dir) * -2.5, Vec3d(dir), {0.3, 1, 0.2});
    const Particle p{rng.vec3(-0.4f, 0.4f), rng.uniform(0.5f, 2.0f)};
    for (const SetupTriangle& t : billboardTriangles(p, makeProjection(s), s.nearPlane))
      for (int py = t.minY; py <= t.maxY; ++py)
        for (int px = t.minX; px <= t.maxX; ++px) {
          const Coverage c = coverage(t, px, py);
          if (!c.covered) continue;
          Vec3d num{0, 0, 0};
          double den = 0;
          Vec3f numF{0, 0, 0};
          float denF = 0;
          for (int i = 0; i < 3; ++i) {
            const double b = double(c.e[i]) / double(t.area) / t.v[i].w;
            num = num + t.v[i].world * b, den += b;
            const float bf = float(c.e[i]) / float(t.area) / float(t.v[i].w);
            numF = numF + Vec3f(t.v[i].world) * bf, denF += bf;
          }
          const Vec3f documented(num / den), reference(interpolateWorld(t, c)), inFloat = numF / denF;
          ASSERT_EQ(bitsOf(documented.x), bitsOf(reference.x));
          ASSERT_EQ(bitsOf(documented.y), bitsOf(reference.y));
          ASSERT_EQ(bitsOf(documented.z), bitsOf(reference.z));
          floatDiffers += bitsOf(inFloat.x) != bitsOf(reference.x) ||
                          bitsOf(inFloat.y) != bitsOf(reference.y) ||
                          bitsOf(inFloat.z) != bitsOf(reference.z);
          ++pixels;
        }
  }
  std::printf("[ exactness ] %lld fragments; float interpolation differs at %.1f%%\n", (long long)pixels,
              100.0 * floatDiffers / pixels);
  EXPECT_GT(pixels, 5000);
  EXPECT_GT(floatDiffers, pixels / 10);
}

// The depth test and t_bg use the double position P (before its rounding to float): distance = |P - E|,
// t_bg = the plane's distance along (P - E) / distance, the fragment kept when distance <= t_bg, and
// the shader given float(t_bg). Taken from the float fragment instead, t_bg differs.
TEST(Exactness, TheBackgroundDistanceAndDepthTestUseTheDoublePosition) {
  Scene s = test::group1Scene(64);
  s.background = Background{{0, -0.2, 0}, {-0.408, 0.908, 0.092}, {0.1f, 0.2f, 0.3f}};
  const View view = monoView(s);
  const ViewGeometry g = setupView(s, view);
  const TileGrid grid(64, 64);
  const TileBins bins = binTriangles(g.triangles, grid);
  const Vec3d eye(view.projection.camera.position);
  int64_t fragments = 0, fromFloatDiffers = 0, hiddenExpected = 0;
  for (int64_t tile = 0; tile < grid.count(); ++tile)
    rasterizeTile<kFragmentBatch>(g, bins, tile, grid.rect(tile), view.projection, s.background,
                                  [&](const FragmentBatch<kFragmentBatch>& b) {
                                    for (int k = 0; k < b.count; ++k) {
                                      const Vec3f f{b.x[k], b.y[k], b.z[k]};
                                      const Vec3d d = Vec3d(f) - eye;
                                      const float fromFloat =
                                          float(backgroundDistance(s.background, eye, d / length(d)));
                                      fromFloatDiffers += bitsOf(fromFloat) != bitsOf(b.bg[k]);
                                      ++fragments;
                                    }
                                  });
  // The documented computation, pixel by pixel, from the triangles.
  int64_t kept = 0;
  for (const SetupTriangle& t : g.triangles)
    for (int py = t.minY; py <= t.maxY; ++py)
      for (int px = t.minX; px <= t.maxX; ++px) {
        const Coverage c = coverage(t, px, py);
        if (!c.covered) continue;
        const Vec3d toFrag = interpolateWorld(t, c) - eye;
        const double distance = length(toFrag);
        const bool visible = distance <= backgroundDistance(s.background, eye, toFrag / distance);
        kept += visible, hiddenExpected += !visible;
      }
  std::printf(
      "[ exactness ] %lld fragments kept, %lld hidden; t_bg from the float fragment differs at %lld\n",
      (long long)kept, (long long)hiddenExpected, (long long)fromFloatDiffers);
  EXPECT_EQ(fragments, kept);
  EXPECT_GT(hiddenExpected, 100);
  EXPECT_GT(fromFloatDiffers, 0);
}

// --- inputs rounded to float before the vertex stage ---------------------------------------------

// The camera, particle centres and sizes are read as float (a scene file's double values rounded
// once), and the vertex stage works in double from those floats: the billboard's corners, which the
// world position is interpolated from, are those of the floats; from the unrounded doubles they are
// other numbers.
TEST(Exactness, CameraCentresAndSizesAreRoundedToFloatBeforeTheVertexStage) {
  const Scene s = parseScene(R"({"camera": {"position": [0.1, 1.3, 0.7], "direction": [-0.1, -1, -0.6],
    "up": [0, 1, 0], "width": 64, "height": 64}, "fog": {"sigma": 1},
    "laser": {"origin": [0, 0, 0], "direction": [0, 0, 1]},
    "particles": [{"center": [0.1, 0.2, 0.3], "size": 1.7}]})",
                             "scene.json");
  EXPECT_EQ(bitsOf(s.particles[0].center.x), bitsOf(0.1f));
  EXPECT_EQ(bitsOf(s.particles[0].size), bitsOf(1.7f));
  EXPECT_EQ(bitsOf(s.camera.position.y), bitsOf(1.3f));
  const Projection proj = makeProjection(s);
  const ViewGeometry g = setupView(s, monoView(s));
  // The same quad from the float values, in double (billboardQuad's steps written out).
  const Vec3d c(s.particles[0].center), eye(s.camera.position);
  const double radius = 0.5 * double(s.particles[0].size);
  auto quadFrom = [&](const Vec3d& centre, const Vec3d& from, double r) {
    const Vec3d n = normalize(from - centre), right = normalize(cross(Vec3d(s.camera.up), n)),
                up = cross(n, right);
    return std::array<Vec3d, 4>{centre - right * r - up * r, centre + right * r - up * r,
                                centre + right * r + up * r, centre - right * r + up * r};
  };
  const std::vector<SetupTriangle> fromFloats = quadTriangles(quadFrom(c, eye, radius), proj, s.nearPlane);
  const std::vector<SetupTriangle> fromDoubles =
      quadTriangles(quadFrom({0.1, 0.2, 0.3}, {0.1, 1.3, 0.7}, 0.85), proj, s.nearPlane);
  ASSERT_EQ(fromFloats.size(), g.triangles.size());
  bool doublesDiffer = false;
  for (size_t i = 0; i < fromFloats.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(fromFloats[i].x[k], g.triangles[i].x[k]);
      EXPECT_EQ(fromFloats[i].y[k], g.triangles[i].y[k]);
      const Vec3d &w = g.triangles[i].v[k].world, &f = fromFloats[i].v[k].world,
                  &d = fromDoubles[i].v[k].world;
      EXPECT_TRUE(w.x == f.x && w.y == f.y && w.z == f.z) << "triangle " << i << " vertex " << k;
      // The corners (the varyings' values) from the unrounded inputs are other numbers.
      doublesDiffer |= w.x != d.x || w.y != d.y || w.z != d.z;
    }
  EXPECT_TRUE(doublesDiffer);
}

// --- the tables' lookups -------------------------------------------------------------------------

// The density's two samples and the weight of the upper one, per frame in double:
// t = (log10 sigma + 2) / 4, lo = floor(t (N - 1)), weight float(clamp(t, 0, 1) (N - 1) - lo).
struct Density {
  int lo, hi;
  float w;
};
Density densityOf(double sigma, int n) {
  const double t = lut::coordOfSigma(sigma);
  const lut::Bracket b = lut::bracket(n, t);
  return {b.lo, b.hi, float(std::clamp(t, 0.0, 1.0) * (n - 1) - b.lo)};
}
// A continuous index of t in [0, 1] on n samples: i0 = floor(t (N - 1)), i1 = min(i0 + 1, N - 1), f.
struct Index {
  int i0, i1;
  float f;
};
Index indexOf(float t, int n) {
  const float c = std::clamp(t, 0.0f, 1.0f) * float(n - 1), i0f = std::floor(c);
  return {int(i0f), std::min(int(i0f) + 1, n - 1), c - i0f};
}

// The ILSM: ln L interpolated along x first, then lambda, then density, with lerp(a, b, f) =
// (1 - f) a + f b, and exponentiated; u = (ln x + 10) / 20 in float, lambda's coordinate the same
// of max(|mu|, X(0)). The other orders give other bits.
TEST(Exactness, TheIlsmInterpolatesXThenLambdaThenDensity) {
  const double sigma = 2.5;
  const IlsmTable& t = tables().ilsm;
  const IlsmSampler sampler(t, sigma);
  const int n = t.resolution();
  const Density d = densityOf(sigma, n);
  const float* slice[2] = {&t.lnL[size_t(t.slotOf(d.lo)) * n * n], &t.lnL[size_t(t.slotOf(d.hi)) * n * n]};
  test::Random rng(22);
  int64_t checked = 0, otherOrder[2] = {0, 0};
  for (int k = 0; k < 20000; ++k) {
    const float x = std::exp(rng.uniform(-9.5f, 9.5f)), mu = std::exp(rng.uniform(-9.5f, 9.5f));
    const Index ix = indexOf((logLane(x) + 10.0f) / 20.0f, n), iw = indexOf((logLane(mu) + 10.0f) / 20.0f, n);
    auto T = [&](int s, int w, int u) { return slice[s][size_t(w) * n + u]; };
    float lnL[2], lambdaFirst[2];
    for (int s = 0; s < 2; ++s) {
      const float near = lerpF(T(s, iw.i0, ix.i0), T(s, iw.i0, ix.i1), ix.f);
      const float far = lerpF(T(s, iw.i1, ix.i0), T(s, iw.i1, ix.i1), ix.f);
      lnL[s] = lerpF(near, far, iw.f);
      const float left = lerpF(T(s, iw.i0, ix.i0), T(s, iw.i1, ix.i0), iw.f);
      const float right = lerpF(T(s, iw.i0, ix.i1), T(s, iw.i1, ix.i1), iw.f);
      lambdaFirst[s] = lerpF(left, right, ix.f);
    }
    const float documented = expLane(lerpF(lnL[0], lnL[1], d.w));
    ASSERT_EQ(bitsOf(documented), bitsOf(sampler.integrated(x, mu))) << x << " " << mu;
    otherOrder[0] += bitsOf(expLane(lerpF(lambdaFirst[0], lambdaFirst[1], d.w))) != bitsOf(documented);
    // Density first: both slices blended at each of the eight corners.
    auto D = [&](int w, int u) { return lerpF(T(0, w, u), T(1, w, u), d.w); };
    const float densityFirst = expLane(lerpF(lerpF(D(iw.i0, ix.i0), D(iw.i0, ix.i1), ix.f),
                                             lerpF(D(iw.i1, ix.i0), D(iw.i1, ix.i1), ix.f), iw.f));
    otherOrder[1] += bitsOf(densityFirst) != bitsOf(documented);
    ++checked;
  }
  std::printf("[ exactness ] ILSM lookups: lambda before x differs at %.1f%%, density first at %.1f%%\n",
              100.0 * otherOrder[0] / checked, 100.0 * otherOrder[1] / checked);
  EXPECT_GT(otherOrder[0], checked / 20);
  EXPECT_GT(otherOrder[1], checked / 20);
}

// The ray-mapped textures: c = (a / 2.5 + 0.5) N - 0.5, r = (0.5 - b / 2.5) N - 0.5 in float, each
// clamped to [0, N - 1]; bilinear along the row (x) first, then between the rows.
TEST(Exactness, TheRaymapReadsTexelCoordinatesAndInterpolatesAlongRowsFirst) {
  const RaymapTable& t = tables().raymap;
  const RaymapSampler sampler(t);
  const int n = t.resolution();
  test::Random rng(23);
  int64_t checked = 0, columnsFirst = 0;
  for (int k = 0; k < 20000; ++k) {
    const int group = int(rng.bits() % 12);
    const float a = rng.uniform(-1.3f, 1.3f), b = rng.uniform(-1.3f, 1.3f);
    const float cx = std::clamp((a / 2.5f + 0.5f) * float(n) - 0.5f, 0.0f, float(n - 1));
    const float cy = std::clamp((0.5f - b / 2.5f) * float(n) - 0.5f, 0.0f, float(n - 1));
    const int x0 = int(std::floor(cx)), y0 = int(std::floor(cy));
    const int x1 = std::min(x0 + 1, n - 1), y1 = std::min(y0 + 1, n - 1);
    const float fx = cx - std::floor(cx), fy = cy - std::floor(cy);
    const std::vector<float>& tau = t.channels[2 * group];
    auto T = [&](int x, int y) { return tau[size_t(y) * n + x]; };
    const float documented = lerpF(lerpF(T(x0, y0), T(x1, y0), fx), lerpF(T(x0, y1), T(x1, y1), fx), fy);
    ASSERT_EQ(bitsOf(documented), bitsOf(sampler.sample<float>(group, a, b).tau));
    columnsFirst += bitsOf(lerpF(lerpF(T(x0, y0), T(x0, y1), fy), lerpF(T(x1, y0), T(x1, y1), fy), fx)) !=
                    bitsOf(documented);
    ++checked;
  }
  std::printf("[ exactness ] ray-mapped lookups: columns first differs at %.1f%%\n",
              100.0 * columnsFirst / checked);
  EXPECT_GT(columnsFirst, checked / 20);
}

// The LSM: linear in L along u within each density row, then between the two rows.
TEST(Exactness, TheLsmInterpolatesAlongXThenBetweenTheDensityRows) {
  const double sigma = 2.5;
  const LsmTable& t = tables().lsm;
  const LsmSampler sampler(t, sigma);
  const int n = t.resolution();
  const Density d = densityOf(sigma, n);
  const float* row[2] = {&t.total[size_t(t.slotOf(d.lo)) * n], &t.total[size_t(t.slotOf(d.hi)) * n]};
  test::Random rng(24);
  int64_t checked = 0, densityFirst = 0;
  for (int k = 0; k < 20000; ++k) {
    const float x = std::exp(rng.uniform(-9.5f, 9.5f));
    const Index i = indexOf((logLane(x) + 10.0f) / 20.0f, n);
    const float documented =
        lerpF(lerpF(row[0][i.i0], row[0][i.i1], i.f), lerpF(row[1][i.i0], row[1][i.i1], i.f), d.w);
    ASSERT_EQ(bitsOf(documented), bitsOf(sampler.radiance(x)));
    densityFirst += bitsOf(lerpF(lerpF(row[0][i.i0], row[1][i.i0], d.w),
                                 lerpF(row[0][i.i1], row[1][i.i1], d.w), i.f)) != bitsOf(documented);
    ++checked;
  }
  std::printf("[ exactness ] LSM lookups: density first differs at %.1f%%\n", 100.0 * densityFirst / checked);
  EXPECT_GT(densityFirst, checked / 20);
}

// --- the elementary functions --------------------------------------------------------------------

float pow2(int k) { return std::bit_cast<float>((k + 127) << 23); }
float horner(float x, std::initializer_list<double> c) {
  float p = float(*c.begin());
  for (auto it = c.begin() + 1; it != c.end(); ++it) p = p * x + float(*it);
  return p;
}
// exp as docs/method.md section 9 writes it.
float documentedExp(float x) {
  if (x != x) return x;
  const float xc = std::fmin(std::fmax(x, -104.0f), 89.0f);
  const float k = std::floor(xc * float(1.44269504088896341) + 0.5f);
  float r = xc - k * 0.693359375f;
  r = r - k * float(-2.12194440e-4);
  const float p = horner(r, {1.9875691500e-4, 1.3981999507e-3, 8.3334519073e-3, 4.1665795894e-2,
                             1.6666665459e-1, 5.0000001201e-1}) *
                      (r * r) +
                  r + 1.0f;
  const int ki = int(k), k1 = ki >> 1;
  return p * pow2(k1) * pow2(ki - k1);
}
// log as docs/method.md section 9 writes it (finite x > 0).
float documentedLog(float x) {
  const bool subnormal = x < float(1.17549435e-38);
  const float xs = subnormal ? x * 8388608.0f : x;
  const int32_t bits = std::bit_cast<int32_t>(xs);
  int e = (bits >> 23) - 127 - (subnormal ? 23 : 0);
  const float m = std::bit_cast<float>((bits & 0x007fffff) | 0x3f800000);
  const bool high = m > 1.41421353816986083984375f;
  const float f = high ? m * 0.5f - 1.0f : m - 1.0f;
  e += high;
  const float ef = float(e), z = f * f;
  float y = horner(f, {7.0376836292e-2, -1.1514610310e-1, 1.1676998740e-1, -1.2420140846e-1, 1.4249322787e-1,
                       -1.6668057665e-1, 2.0000714765e-1, -2.4999993993e-1, 3.3333331174e-1}) *
            f * z;
  y = y + ef * float(-2.12194440e-4);
  y = y - 0.5f * z;
  float r = f + y;
  r = r + ef * 0.693359375f;
  return r;
}

// exp, log and expm1 from their documented constants and steps give the project's bits on a
// million arguments (random bit patterns of finite floats in each function's domain); expm1's
// grouping (u - 1) (x / ln u) matters: ((u - 1) x) / ln u differs.
TEST(Exactness, TheElementaryFunctionsFromTheirDocumentedStepsGiveTheProjectsBits) {
  test::Random rng(25);
  int64_t otherGrouping = 0, nearZero = 0;
  for (int k = 0; k < 1000000; ++k) {
    const float e = std::bit_cast<float>(rng.bits());
    if (!std::isfinite(e)) continue;
    const float ex = std::fmod(e, 110.0f);
    ASSERT_EQ(bitsOf(documentedExp(ex)), bitsOf(expLane(ex))) << ex;
    const float lx = std::fabs(e);
    if (lx > 0) {
      ASSERT_EQ(bitsOf(documentedLog(lx)), bitsOf(logLane(lx))) << lx;
    }
    const float x = std::ldexp(rng.uniform(-1.0f, 1.0f), -int(rng.bits() % 30));
    if (std::fabs(x) >= 0.5f) continue;
    const float u = documentedExp(x);
    const float documented = u == 1.0f ? x : (u - 1.0f) * (x / documentedLog(u));
    ASSERT_EQ(bitsOf(documented), bitsOf(expm1Lane(x))) << x;
    if (u != 1.0f)
      otherGrouping += bitsOf(((u - 1.0f) * x) / documentedLog(u)) != bitsOf(documented), ++nearZero;
  }
  std::printf("[ exactness ] expm1: ((u - 1) x) / ln u differs at %.1f%% of %lld arguments\n",
              100.0 * otherGrouping / nearZero, (long long)nearZero);
  EXPECT_GT(otherGrouping, nearZero / 20);
}

// --- the ray-march --------------------------------------------------------------------------------

// t_i = i step and the sample position float(E + dir t_i) formed in double (dir the pixel's unit ray
// in double); tau += (0.5 (sigma_{i-1} + sigma_i)) step and L += sigma_i L_sigma T_i step in float,
// in order of i. Positions formed in float (E + dir t in float) give other bits.
TEST(Exactness, TheRayMarchFormsItsSamplePositionsInDouble) {
  Scene s = test::group1Scene(32);
  s.sigma = 2.5;
  const LsmSampler lsm(tables().lsm, s.sigma);
  const Projection proj = makeProjection(s);
  const Vec3d eye(s.camera.position);
  RaymarchSettings settings;
  settings.skipEmptySpace = false;
  auto march = [&](const Vec3d& dir, bool inDouble) {
    const float sigma = float(s.sigma), stepF = float(settings.step);
    const int64_t last = int64_t(std::floor(settings.renderDistance / settings.step));
    float tau = 0, L = 0, prev = 0;
    for (int64_t i = 0; i <= last; ++i) {
      const double t = double(i) * settings.step;
      const Vec3f x = inDouble ? Vec3f(eye + dir * t) : Vec3f(eye) + Vec3f(dir) * float(t);
      float si = 0;
      for (const Particle& p : s.particles)
        si = si + sigma * density(s.fog, (x - p.center) / (0.5f * p.size));
      tau += 0.5f * (prev + si) * stepF;
      prev = si;
      const Vec3f q = s.laser.pointToLaser(x);
      if (si > 0 && q.z >= 0) L += si * lsm.radiance(sqrtLane(q.x * q.x + q.y * q.y)) * expLane(-tau) * stepF;
    }
    return std::pair<float, float>{tau, L};
  };
  int rays = 0, floatDiffers = 0;
  for (int py = 2; py < 32; py += 5)
    for (int px = 3; px < 32; px += 5) {
      const Vec3d dir = proj.pixelDirection(px, py);
      const MarchResult m = marchRay(s, lsm, eye, dir, settings.renderDistance, settings);
      const auto [tau, L] = march(dir, true);
      ASSERT_EQ(bitsOf(tau), bitsOf(m.tau)) << px << "," << py;
      ASSERT_EQ(bitsOf(L), bitsOf(m.L)) << px << "," << py;
      const auto [tauF, LF] = march(dir, false);
      floatDiffers += bitsOf(tauF) != bitsOf(m.tau) || bitsOf(LF) != bitsOf(m.L);
      ++rays;
    }
  std::printf("[ exactness ] ray-march: positions in float differ on %d of %d rays\n", floatDiffers, rays);
  EXPECT_GT(floatDiffers, rays / 2);
}

// --- the eye inside the fog -----------------------------------------------------------------------

// The enclosing quad: at depth 2 near in front of the eye, corner (nx, ny) = E + F d + R (d (nx aspect
// + shiftX) / focal) + U (d (ny + shiftY) / focal) in double from the camera's float axes, corners
// (-1.25, -1.25), (1.25, -1.25), (1.25, 1.25), (-1.25, 1.25); they project to NDC +-1.25.
TEST(Exactness, TheEnclosingQuadsCornersAreTheFrustumAtTwiceTheNearPlane) {
  for (const bool stereo : {false, true}) {
    Scene s = test::group1Scene(40);
    s.camera = makeCameraBasis({0, 0.3, 0.2}, {0, -0.851, -0.526}, {0, -0.526, -0.851});
    if (stereo) {
      StereoParams st;
      st.fovLeft = kHeadsetFovLeftEye, st.fovRight = mirrored(kHeadsetFovLeftEye);
      s.stereo = st;
    }
    const Projection proj = stereo ? stereoViews(s)[0].projection : makeProjection(s);
    const Billboard q = enclosingQuad(proj, s.nearPlane);
    const double depth = 2 * s.nearPlane;
    const CameraBasis& c = proj.camera;
    const double corners[4][2] = {{-1.25, -1.25}, {1.25, -1.25}, {1.25, 1.25}, {-1.25, 1.25}};
    for (int k = 0; k < 4; ++k) {
      const double nx = corners[k][0], ny = corners[k][1];
      const Vec3d documented = Vec3d(c.position) + Vec3d(c.forward) * depth +
                               Vec3d(c.right) * (depth * (nx * proj.aspect + proj.shiftX) / proj.focal) +
                               Vec3d(c.up) * (depth * (ny + proj.shiftY) / proj.focal);
      EXPECT_EQ(documented.x, q.corners[k].x);
      EXPECT_EQ(documented.y, q.corners[k].y);
      EXPECT_EQ(documented.z, q.corners[k].z);
      const ClipVertex v = proj.toClip(q.corners[k]);
      EXPECT_NEAR(v.x / v.w, nx, 1e-6);
      EXPECT_NEAR(v.y / v.w, ny, 1e-6);
    }
  }
}

}  // namespace
}  // namespace folar
