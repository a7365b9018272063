// The port tier (docs/porting.md, "The port tier"): the judgement itself on made-up images; the
// set's ranges are what they say; every legitimate way a correct port differs from the reference,
// emulated on the CPU (tests/port_emulation.h), passes it on every FOLAR image of the golden set;
// every porting bug of the catalogue (tests/port_bugs.h) fails it on at least one, and each scene
// beyond the thesis's catches the port that lacks what it shows. The figures the tests print are
// the ones docs/porting.md reports.
#include "port_tier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "image_io.h"
#include "port_bugs.h"
#include "port_emulation.h"
#include "scene.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;

// The golden set's tables at one density: raymap, LSM and ILSM 64 (tests/golden/README.md).
struct Samplers {
  test::TestTables tables;
  RaymapSampler raymap;
  LsmSampler lsm;
  IlsmSampler ilsm;
  explicit Samplers(double sigma)
      : tables(test::buildTestTables(64, 64, 1.0f, sigma)),
        raymap(tables.raymap),
        lsm(tables.lsm, sigma),
        ilsm(tables.ilsm, sigma) {}
  FrameTables frame() const { return {&raymap, &lsm, &ilsm}; }
};
FrameTables tablesFor(double sigma) {
  static std::map<double, std::unique_ptr<Samplers>> cache;
  auto& slot = cache[sigma];
  if (!slot) slot = std::make_unique<Samplers>(sigma);
  return slot->frame();
}

// An OpenEXR file's channels in R, G, B, A order.
ImageF inRgbaOrder(const ImageF& img) {
  ImageF out(img.width, img.height, {"R", "G", "B", "A"});
  for (int c = 0; c < 4; ++c) out.channels[c] = img.channel(out.channelNames[c]);
  return out;
}
ImageF goldenFile(const std::string& name) {
  return inRgbaOrder(readExr((fs::path(FOLAR_GOLDEN_DIR) / name).string()));
}

// A golden FOLAR image: its scene (with the image's coloring), its pixels and its ranges.
struct GoldenImage {
  std::string name;  // file name without .exr
  Scene scene;
  ImageF image;
  PixelRanges ranges;
  bool raw() const { return scene.coloring == ColoringMode::Raw; }
};
const std::vector<GoldenImage>& goldens() {
  static const std::vector<GoldenImage> all = [] {
    std::vector<GoldenImage> out;
    std::vector<fs::path> scenes;
    for (const auto& e : fs::directory_iterator(FOLAR_GOLDEN_DIR))
      if (e.path().extension() == ".json" && e.path().filename() != "manifest.json")
        scenes.push_back(e.path());
    std::sort(scenes.begin(), scenes.end());
    for (const fs::path& p : scenes)
      for (const char* suffix : {"", "-realistic"}) {
        GoldenImage g;
        g.name = p.stem().string() + suffix;
        g.scene = loadScene(p.string());
        g.scene.coloring = *suffix ? ColoringMode::Realistic : ColoringMode::Raw;
        g.image = goldenFile(g.name + ".exr");
        g.ranges = unpackRanges(readExr((fs::path(FOLAR_GOLDEN_DIR) / (g.name + ".ranges.exr")).string()),
                                {"R", "G", "B", "A"});
        out.push_back(std::move(g));
      }
    return out;
  }();
  return all;
}

int64_t differingPixels(const ImageF& a, const ImageF& b) {
  int64_t n = 0;
  for (size_t i = 0; i < a.channels[0].size(); ++i) {
    bool same = true;
    for (size_t c = 0; c < a.channels.size(); ++c)
      same &= test::bitsOf(a.channels[c][i]) == test::bitsOf(b.channels[c][i]);
    n += !same;
  }
  return n;
}

std::vector<View> viewsOf(const Scene& s) {
  if (!s.stereo) return {monoView(s)};
  const auto e = stereoViews(s);
  return {e[0], e[1]};
}

// The image with every fragment moved by (dx, dy) pixels.
ImageF renderShifted(const GoldenImage& g, double dx, double dy) {
  test::EmulatedPort p;
  p.offsetX = dx, p.offsetY = dy;
  return test::renderEmulated(g.scene, tablesFor(g.scene.sigma), p);
}

TierResult judged(const GoldenImage& g, const ImageF& img) {
  return judgePort(g.image, g.ranges, img, kPortTierMargins, g.raw());
}

// The largest score of a result and where it is.
struct Worst {
  double score = 0;
  std::string where;
};
void note(Worst& w, const TierResult& r, const std::string& image) {
  for (const TierChannel& c : r.channels) {
    const double s = c.nonFinite ? INFINITY : c.worstScore;
    if (s > w.score) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %s (%d, %d)", image.c_str(), c.name.c_str(), c.worstPixel.x,
                    c.worstPixel.y);
      w.score = s, w.where = buf;
    }
  }
}
int64_t failingPixels(const TierResult& r) {
  int64_t n = 0;
  for (const TierChannel& c : r.channels) n = std::max(n, c.failing + c.nonFinite);
  return n;
}

// --- the judgement on made-up images -----------------------------------------------------------

ImageF flat(int w, int h, float r, float g, float b, float a) {
  ImageF img(w, h, {"R", "G", "B", "A"});
  const float v[4] = {r, g, b, a};
  for (int c = 0; c < 4; ++c) std::fill(img.channels[c].begin(), img.channels[c].end(), v[c]);
  return img;
}

// A pixel passes inside [lo, hi] widened by rangeMargin (hi - lo) + relative max(|lo|, |hi|) +
// absolute peak, and fails just beyond; its score is the distance outside [lo, hi] over that margin;
// allowedPixels failing pixels are tolerated, one more is not.
TEST(PortTier, APixelPassesWithinItsRangeAndMarginAndFailsJustBeyond) {
  const ImageF golden = flat(4, 1, 1.0f, 0.0f, 0.0f, 0.5f);
  PixelRanges r{flat(4, 1, 0.9f, 0.0f, 0.0f, 0.5f), flat(4, 1, 1.1f, 0.0f, 0.0f, 0.5f)};
  const PortTierMargins m{1.0, 0.1, 0.01, 0};  // R: 0.2 + 0.11 + 0.01 (peak 1) = 0.32 either side
  ImageF port = golden;
  port.channels[0] = {1.1f + 0.31f, 0.9f - 0.31f, 1.05f, 1.1f + 0.33f};
  const TierResult t = judgePort(golden, r, port, m, false);
  EXPECT_FALSE(t.pass);
  EXPECT_EQ(t.channels[0].failing, 1);
  EXPECT_NEAR(t.channels[0].worstScore, 0.33 / 0.32, 1e-5);
  EXPECT_EQ(t.channels[0].worstPixel.x, 3);
  ASSERT_EQ(t.worst.size(), 1u);
  EXPECT_EQ(t.worst[0].x, 3);
  EXPECT_NEAR(t.worst[0].allowedHi, 1.1 + 0.32, 1e-6);
  EXPECT_NE(t.stage.find("alpha"), std::string::npos) << "a realistic image's R: the colour" << t.stage;
  PortTierMargins tolerant = m;
  tolerant.allowedPixels = 1;
  EXPECT_TRUE(judgePort(golden, r, port, tolerant, false).pass);
  // A value the range spans exactly (here A, whose range is a point) passes with no margin at all.
  EXPECT_TRUE(judgePort(golden, r, golden, PortTierMargins{}, false).pass);
}

// In a raw image B is ln L: it is judged as the L it stands for (e^B against L's allowed interval),
// so where L may be 0 its logarithm may be -inf, and nowhere else; a NaN fails in any channel.
TEST(PortTier, LnLIsJudgedAsTheLItStandsForAndNaNNeverPasses) {
  const ImageF golden = flat(3, 1, 1.0f, 2.0f, std::log(2.0f), 1.0f);
  PixelRanges r{golden, golden};
  r.lo.channels[1][2] = 0.0f, r.lo.channels[2][2] = -INFINITY;  // pixel 2: L may be 0
  const PortTierMargins m{0, 0.01, 0, 0};
  ImageF port = golden;
  port.channels[2][0] = std::log(2.0f * 1.009f);  // L 0.9% above: within 1%
  port.channels[2][1] = std::log(2.0f * 1.011f);  // 1.1%: fails, though G itself is right
  port.channels[1][2] = 0.0f, port.channels[2][2] = -INFINITY;
  const TierResult t = judgePort(golden, r, port, m, true);
  EXPECT_EQ(t.channels[1].failing, 0);
  EXPECT_EQ(t.channels[2].failing, 1);
  EXPECT_EQ(t.worst[0].x, 1);
  EXPECT_NE(t.stage.find("tau agrees, L"), std::string::npos) << t.stage;
  port.channels[2][0] = -INFINITY;  // ln 0 where L is 2: not allowed
  EXPECT_EQ(judgePort(golden, r, port, m, true).channels[2].nonFinite, 1);
  port = golden;
  port.channels[0][1] = NAN;
  const TierResult n = judgePort(golden, r, port, m, true);
  EXPECT_EQ(n.channels[0].nonFinite, 1);
  EXPECT_NE(n.stage.find("tau (R) differs"), std::string::npos) << n.stage;
}

// A pixel whose range is unbounded (a laser crossing) passes any finite value; its neighbours'
// margins are untouched.
TEST(PortTier, AnUnboundedPixelPassesAnyFiniteValue) {
  const ImageF golden = flat(2, 1, 1.0f, 2.0f, std::log(2.0f), 1.0f);
  PixelRanges r{golden, golden};
  unboundLaserCrossings(r, {1, 0}, true);
  EXPECT_EQ(r.lo.channels[0][0], 1.0f) << "tau keeps its range";
  ImageF port = golden;
  port.channels[1][0] = 1e6f, port.channels[2][0] = std::log(1e6f);
  port.channels[1][1] = 2.1f;
  const TierResult t = judgePort(golden, r, port, PortTierMargins{0, 0.01, 0, 0}, true);
  EXPECT_EQ(t.channels[1].failing, 1);
  EXPECT_EQ(t.channels[1].worstPixel.x, 1);
}

// A shifted view's pixel (px, py) looks where (px + 0.5 + dx, py + 0.5 + dy) did, and the
// projection maps that direction back to the pixel's centre (the rasterizer's view of it; to 1e-4
// pixel, as the camera's float axes are orthonormal only to float precision).
TEST(PortTier, AShiftedViewSamplesEveryPixelAtTheOffset) {
  for (const GoldenImage& g : goldens()) {
    if (!g.raw()) continue;
    for (const View& v : viewsOf(g.scene)) {
      const Projection& p = v.projection;
      const View s = shiftedView(v, 0.3, -0.7);
      for (int px : {0, 17, p.width - 1})
        for (int py : {0, 40, p.height - 1}) {
          const double nx = 2 * (px + 0.5 + 0.3) / p.width - 1, ny = 1 - 2 * (py + 0.5 - 0.7) / p.height;
          const CameraBasis& c = p.camera;
          const Vec3d dir =
              normalize(Vec3d(c.forward) + Vec3d(c.right) * ((nx * p.aspect + p.shiftX) / p.focal) +
                        Vec3d(c.up) * ((ny + p.shiftY) / p.focal));
          const Vec3d got = s.projection.pixelDirection(px, py);
          EXPECT_LT(length(got - dir), 1e-12) << g.name << " " << px << "," << py;
          const ClipVertex clip = s.projection.toClip(Vec3d(c.position) + dir * 1.5);
          EXPECT_NEAR((clip.x / clip.w * 0.5 + 0.5) * p.width, px + 0.5, 1e-4);
          EXPECT_NEAR((0.5 - clip.y / clip.w * 0.5) * p.height, py + 0.5, 1e-4);
        }
    }
  }
}

// The laser-crossing pixels are the ones a dense sampling of each pixel's square finds rays on both
// sides of the laser's line (the side is the sign of a linear function of the ray, so the corners
// decide), and the brightest pixel of every raw golden image is one of them (but with the thesis's
// attenuation, whose growth near parallel rays outshines the beam).
TEST(PortTier, LaserCrossingsAreThePixelsWhoseSquareHasRaysOnBothSidesOfTheLaser) {
  for (const GoldenImage& g : goldens()) {
    if (!g.raw()) continue;
    const std::vector<View> views = viewsOf(g.scene);
    const std::vector<uint8_t> crossings = laserCrossings(views, g.scene.laser);
    int x0 = 0;
    int64_t marked = 0;
    for (const View& v : views) {
      const Projection& p = v.projection;
      std::vector<Projection> samples;
      for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
          samples.push_back(
              shiftedView(v, (i - 2) * kRangeJitter / 2, (j - 2) * kRangeJitter / 2).projection);
      const Vec3d along(g.scene.laser.ez), fromLaser = Vec3d(p.camera.position) - Vec3d(g.scene.laser.origin);
      for (int py = 0; py < p.height; ++py)
        for (int px = 0; px < p.width; ++px) {
          bool positive = false, negative = false;
          for (const Projection& s : samples) {
            const double side = dot(cross(s.pixelDirection(px, py), along), fromLaser);
            positive |= side > 0, negative |= side < 0;
          }
          const size_t i = size_t(py) * g.image.width + x0 + px;
          EXPECT_EQ(crossings[i] != 0, positive && negative)
              << g.name << " (" << x0 + px << ", " << py << ")";
          marked += crossings[i];
        }
      x0 += p.width;
    }
    const auto& L = g.image.channels[1];
    const size_t brightest = std::max_element(L.begin(), L.end()) - L.begin();
    if (g.scene.folar.attenuation == AttenuationMode::Scaled) {
      EXPECT_TRUE(crossings[brightest]) << g.name;
    }
    EXPECT_LT(marked, 3 * g.image.width) << g.name << ": a line of pixels, not an area";
  }
}

// --- the set's ranges --------------------------------------------------------------------------

// The emulation's renderer is a second implementation of the reference's frame: with nothing
// swapped, and with the fragment stage and coloring on the emulated lane type with the project's
// own math, it gives every golden FOLAR image bit for bit (so a variation's difference is the
// variation's alone, and no contracted or emulated code stood in for the reference at link time).
TEST(PortEmulation, TheDefaultEmulationGivesEveryGoldenImageBitForBit) {
  ASSERT_GE(goldens().size(), 30u);
  test::EmulatedPort onLanes;
  const test::EmulatedLanes reference = test::emulatedLanes("reference");
  onLanes.shade = reference.shade, onLanes.color = reference.color;
  for (const GoldenImage& g : goldens()) {
    const FrameTables t = tablesFor(g.scene.sigma);
    EXPECT_EQ(differingPixels(g.image, test::renderEmulated(g.scene, t, {})), 0) << g.name;
    EXPECT_EQ(differingPixels(g.image, test::renderEmulated(g.scene, t, onLanes)), 0) << g.name << " (lanes)";
  }
}

// NAME.ranges.exr is, bit for bit, the least and greatest value over the nine renders of
// kRangeOffsets (made here by the emulation's renderer, not the pipeline folar golden uses),
// unbounded at the laser crossings in the channels made from L.
TEST(PortTier, TheSetsRangesAreTheReferenceAtTheNineOffsetsUnboundedAtTheLaserCrossings) {
  for (const GoldenImage& g : goldens()) {
    std::vector<ImageF> samples;
    for (const PixelOffset& o : kRangeOffsets) samples.push_back(renderShifted(g, o.dx, o.dy));
    PixelRanges r = rangeOf(samples);
    unboundLaserCrossings(r, laserCrossings(viewsOf(g.scene), g.scene.laser), g.raw());
    EXPECT_EQ(differingPixels(r.lo, g.ranges.lo), 0) << g.name;
    EXPECT_EQ(differingPixels(r.hi, g.ranges.hi), 0) << g.name;
  }
}

// How well nine samples bound every position in the square: the reference rendered at an n x n
// grid over it lies within rangeMargin range widths of the set's range at every bounded pixel.
// Prints, per image, the pixels beyond half that margin and beyond all of it.
void checkGrid(int n) {
  int64_t beyondHalf = 0, beyond = 0;
  for (const GoldenImage& g : goldens()) {
    std::vector<uint8_t> outside(g.image.channels[0].size(), 0), outsideHalf(outside.size(), 0);
    for (int ix = 0; ix < n; ++ix)
      for (int iy = 0; iy < n; ++iy) {
        const ImageF img = renderShifted(g, (2.0 * ix / (n - 1) - 1) * kRangeJitter,
                                         (2.0 * iy / (n - 1) - 1) * kRangeJitter);
        for (int c = 0; c < 4; ++c) {
          if (g.raw() && c == 2) continue;  // ln L: judged as L
          for (size_t i = 0; i < outside.size(); ++i) {
            const double v = img.channels[c][i], lo = g.ranges.lo.channels[c][i],
                         hi = g.ranges.hi.channels[c][i];
            const double d = v < lo ? lo - v : v > hi ? v - hi : 0, w = hi - lo;
            const double tiny =
                1e-6 * std::max(std::fabs(lo), std::fabs(hi));  // the rounding of a different sum
            outside[i] |= d > kPortTierMargins.rangeMargin * w + tiny;
            outsideHalf[i] |= d > 0.5 * kPortTierMargins.rangeMargin * w + tiny;
          }
        }
      }
    const int64_t a = std::count(outside.begin(), outside.end(), 1),
                  h = std::count(outsideHalf.begin(), outsideHalf.end(), 1);
    if (a || h)
      std::printf("[ %dx%d grid ] %-46s %lld pixels beyond half the margin, %lld beyond it\n", n, n,
                  g.name.c_str(), (long long)h, (long long)a);
    EXPECT_EQ(a, 0) << g.name;
    beyond += a, beyondHalf += h;
  }
  std::printf("[ %dx%d grid ] all images: %lld pixels beyond half the range margin, %lld beyond it\n", n, n,
              (long long)beyondHalf, (long long)beyond);
}
TEST(PortTier, EveryPositionOfAFiveByFiveGridLiesWithinTheRangeMargin) { checkGrid(5); }
// The same on 81 positions (run by hand: --gtest_also_run_disabled_tests; docs/porting.md's figure).
TEST(PortTier, DISABLED_EveryPositionOfANineByNineGridLiesWithinTheRangeMargin) { checkGrid(9); }

// --- correct ports -----------------------------------------------------------------------------

struct NamedPort {
  std::string name;
  test::EmulatedPort port;
};
test::EmulatedPort withPositions(test::Positions p) {
  test::EmulatedPort port;
  port.positions = p;
  return port;
}
test::EmulatedPort withLanes(const std::string& lanes) {
  test::EmulatedPort port;
  const test::EmulatedLanes l = test::emulatedLanes(lanes);
  port.shade = l.shade, port.color = l.color;
  return port;
}
// Every legitimate variation, each alone, then all of them at once: one line each.
std::vector<NamedPort> legitimateVariations() {
  std::vector<NamedPort> v = {
      {"vertices snapped to 1/16 pixel (4 sub-pixel bits)", withPositions(test::Positions::SubPixelBits4)},
      {"fragments on the billboard plane", withPositions(test::Positions::BillboardPlane)},
      {"float varyings", withPositions(test::Positions::FloatVaryings)},
      {"glibc expf and logf", withLanes("glibc-math")},
      {"exp and log at the Vulkan bound", withLanes("spec-bound-math")},
      {"8-bit filter weights", withLanes("8-bit-filter")},
  };
  test::EmulatedPort fma;
  fma.shade = test::contractedFragment, fma.color = test::contractedColor;
  test::EmulatedPort ftz;
  ftz.flushDenormals = true;
  test::EmulatedPort all = withPositions(test::Positions::SubPixelBits4);
  all.shade = test::allVariationsFragment, all.color = test::allVariationsColor, all.flushDenormals = true;
  if (test::contractionAvailable()) v.push_back({"fused multiply-adds", fma});
  v.push_back({"denormals flushed (FTZ, DAZ)", ftz});
  if (test::contractionAvailable())
    v.push_back({"all at once (1/16-pixel snapping, Vulkan-bound math, 8-bit weights, fma, FTZ)", all});
  return v;
}

// Each variation passes the tier on every golden FOLAR image. Printed: its largest score (1 fails)
// and where, and the share of pixels whose bits it changed.
TEST(PortTier, EveryLegitimateVariationPassesEveryGoldenImage) {
  ASSERT_TRUE(test::contractionAvailable()) << "this CPU has no FMA: the contracted emulation cannot run";
  for (const NamedPort& v : legitimateVariations()) {
    Worst w;
    int64_t differing = 0, pixels = 0;
    for (const GoldenImage& g : goldens()) {
      const ImageF img = test::renderEmulated(g.scene, tablesFor(g.scene.sigma), v.port);
      const TierResult r = judged(g, img);
      EXPECT_TRUE(r.pass) << v.name << " fails " << g.name << ": " << failingPixels(r) << " pixels";
      note(w, r, g.name);
      differing += differingPixels(g.image, img), pixels += int64_t(img.width) * img.height;
    }
    std::printf("[ correct port ] %-56s worst %.3g of the margin (%s); %.1f%% of pixels differ\n",
                v.name.c_str(), w.score, w.where.c_str(), 100.0 * differing / pixels);
  }
}

// --- broken ports ------------------------------------------------------------------------------

// The catalogue's rewrite of the fragment stage, with no bug, is the reference's (its bugs differ
// from the reference in their own step only).
TEST(PortBugs, TheCataloguesRewrittenStageWithNoBugGivesTheGoldenBits) {
  test::EmulatedPort p;
  p.shade = test::rewrittenReferenceShade();
  for (const GoldenImage& g : goldens())
    EXPECT_EQ(differingPixels(g.image, test::renderEmulated(g.scene, tablesFor(g.scene.sigma), p)), 0)
        << g.name;
}

// A bug's failing pixels on a golden image (-1: it passes), each pair judged once per program.
int64_t bugFailing(const test::PortingBug& bug, const GoldenImage& g) {
  static std::map<std::pair<std::string, std::string>, int64_t> cache;
  const auto key = std::make_pair(std::string(bug.name), g.name);
  auto it = cache.find(key);
  if (it == cache.end()) {
    const TierResult t = judged(g, test::renderEmulated(g.scene, tablesFor(g.scene.sigma), bug.port));
    it = cache.emplace(key, t.pass ? -1 : failingPixels(t)).first;
  }
  return it->second;
}
const test::PortingBug& bugNamed(const std::string& name) {
  for (const test::PortingBug& b : test::portingBugs())
    if (name == b.name) return b;
  throw std::invalid_argument("no bug called " + name);
}
const GoldenImage& goldenNamed(const std::string& name) {
  for (const GoldenImage& g : goldens())
    if (g.name == name) return g;
  throw std::invalid_argument("no golden image called " + name);
}

// Every bug fails the tier on at least one golden image. Printed: the images it fails and its
// largest share of failing pixels (the tier's margin against it).
TEST(PortBugs, EveryBugOfTheCatalogueFailsAtLeastOneGoldenImage) {
  ASSERT_GE(test::portingBugs().size(), 12u);
  for (const test::PortingBug& b : test::portingBugs()) {
    int failed = 0;
    double maxShare = 0;
    std::string maxImage;
    for (const GoldenImage& g : goldens()) {
      const int64_t n = bugFailing(b, g);
      if (n < 0) continue;
      ++failed;
      const double share = double(n) / (int64_t(g.image.width) * g.image.height);
      if (share > maxShare) maxShare = share, maxImage = g.name;
    }
    EXPECT_GT(failed, 0) << b.name << " passes every golden image";
    std::printf("[ broken port ] %-36s fails %2d of %zu images; worst share %.1f%% of pixels (%s)\n", b.name,
                failed, goldens().size(), 100 * maxShare, maxImage.c_str());
  }
}

// The scenes beyond the thesis's each catch the port that lacks what they show: the bug fails that
// scene's raw or realistic image. Printed: whether the seven scenes of the thesis's three views
// (Groups 1-3, stereo, plus) would have caught it without them.
TEST(PortBugs, APortLackingAFeatureFailsTheSceneThatShowsIt) {
  const std::pair<const char*, const char*> features[] = {
      {"no-enclosing-form", "group1-inside-sigma1-64"},
      {"no-enclosing-form", "group1-inside-sigma1-plus-64"},
      {"background-depth-test-skipped", "group2-background-sigma1-64"},
      {"lit-range-not-cut-at-background", "group2-background-sigma1-64"},
      {"blended-front-to-back", "group1-overlap-sigma1-64"},
      {"tau-without-sigma-r", "group1-sigma2.5-radius1.5-64"},
      {"radius-ignored", "group1-sigma2.5-radius1.5-64"},
      {"thesis-attenuation-ignored", "group3-thesis-attenuation-sigma1-64"},
      {"laser-along-z-assumed", "group1-grazing-laser-sigma1-64"},
      {"increase-as-difference-of-lookups", "group3-sigma10-64"},
      {"expm1-as-exp-minus-one", "group3-sigma10-64"},
  };
  const char* thesisScenes[] = {
      "group1-sigma1-64",      "group1-sigma1-stereo-headset-64", "group2-sigma1-64",     "group3-sigma1-64",
      "group1-sigma1-plus-64", "group2-sigma1-plus-64",           "group3-sigma1-plus-64"};
  for (const auto& [bug, scene] : features) {
    const test::PortingBug& b = bugNamed(bug);
    const int64_t raw = bugFailing(b, goldenNamed(scene)),
                  realistic = bugFailing(b, goldenNamed(std::string(scene) + "-realistic"));
    EXPECT_TRUE(raw >= 0 || realistic >= 0) << bug << " passes " << scene;
    int caughtBefore = 0;
    for (const char* t : thesisScenes)
      caughtBefore += (bugFailing(b, goldenNamed(t)) >= 0) +
                      (bugFailing(b, goldenNamed(std::string(t) + "-realistic")) >= 0);
    std::printf(
        "[ feature ] %-34s fails %-40s (%lld / %lld pixels); the seven thesis scenes' images it fails: %d\n",
        bug, scene, (long long)std::max<int64_t>(raw, 0), (long long)std::max<int64_t>(realistic, 0),
        caughtBefore);
  }
}

}  // namespace
}  // namespace folar

namespace folar {
namespace {

// The margins against others (run by hand, --gtest_also_run_disabled_tests; docs/porting.md's
// table): for each, the largest score of a correct variation and the bugs that no longer fail.
TEST(PortTier, DISABLED_TheMarginsAgainstOthers) {
  std::vector<NamedPort> ports = legitimateVariations();
  const size_t correct = ports.size();
  // Beyond the tier: filter weights of 4 bits (Vulkan's least subTexelPrecisionBits), and log off by
  // 2^-21 absolutely inside [0.5, 2] (what GLSL and Vulkan allow there).
  ports.push_back({"4-bit filter weights", withLanes("4-bit-filter")});
  ports.push_back({"log off by 2^-21 in [0.5, 2]", withLanes("spec-bound-absolute-log")});
  for (const test::PortingBug& b : test::portingBugs()) ports.push_back({b.name, b.port});
  std::vector<std::vector<ImageF>> renders;
  for (const NamedPort& p : ports) {
    renders.emplace_back();
    for (const GoldenImage& g : goldens())
      renders.back().push_back(test::renderEmulated(g.scene, tablesFor(g.scene.sigma), p.port));
  }
  const PortTierMargins candidates[] = {kPortTierMargins,   {0.5, 2e-2, 1e-9, 0}, {2, 2e-2, 1e-9, 0},
                                        {1, 2e-3, 1e-9, 0}, {1, 1e-2, 1e-9, 0},   {1, 3e-2, 1e-9, 0},
                                        {1, 1e-1, 1e-9, 0}, {1, 2e-2, 1e-7, 0},   {1, 2e-2, 0, 0}};
  for (const PortTierMargins& m : candidates) {
    Worst worst, fourBits, absoluteLog;
    std::string passing;
    for (size_t k = 0; k < ports.size(); ++k) {
      bool failsSome = false;
      for (size_t i = 0; i < goldens().size(); ++i) {
        const GoldenImage& g = goldens()[i];
        const TierResult r = judgePort(g.image, g.ranges, renders[k][i], m, g.raw());
        if (k < correct) note(worst, r, ports[k].name + " " + g.name);
        if (k == correct) note(fourBits, r, g.name);
        if (k == correct + 1) note(absoluteLog, r, g.name);
        failsSome |= !r.pass;
      }
      if (k > correct + 1 && !failsSome) passing += " " + ports[k].name;
    }
    std::printf(
        "[ margins ] range %g, relative %g, absolute %g: correct ports' worst %.3g (%s); bugs passing:%s; "
        "4-bit filter weights' worst %.3g (%s); log off by 2^-21: %.3g (%s)\n",
        m.rangeMargin, m.relative, m.absolute, worst.score, worst.where.c_str(),
        passing.empty() ? " none" : passing.c_str(), fourBits.score, fourBits.where.c_str(),
        absoluteLog.score, absoluteLog.where.c_str());
  }
}

}  // namespace
}  // namespace folar
