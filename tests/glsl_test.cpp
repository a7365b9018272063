// The GLSL port (glsl/, its tool examples/glsl) on Mesa llvmpipe against the C++ reference: each stage of the
// fragment shader bit for bit (compute- and fragment-shader checks), whole frames bit for bit against the
// golden images and the CPU renderer in exact mode, hardware filtering and GL rasterization
// within stated bounds, and the tool's error messages. Run with LP_NUM_THREADS=2 (CTest sets it).
//
// Without an EGL display or a GL 4.5 core context every test here FAILS with the reason (there is
// no skip): the port is part of what CI checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "density.h"
#include "folar_shader.h"
#include "gl_context.h"
#include "gl_renderer.h"
#include "image_compare.h"
#include "image_io.h"
#include "noise.h"
#include "pipeline.h"
#include "scene.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;
using gl::Filtering;
using gl::Raster;
using test::bitsOf;
using Vec4 = std::array<float, 4>;

// The golden images' tables (tests/golden/README.md): raymap 64, LSM 64, ILSM 64, sigma 1.
const test::TestTables& goldenTables() {
  static const test::TestTables t = test::buildTestTables(64, 64);
  return t;
}

// One headless context for the whole test program (created on first use).
gl::GlContext& context() {
  static std::unique_ptr<gl::GlContext> c;
  static std::string failure;
  if (!c && failure.empty()) {
    try {
      c = std::make_unique<gl::GlContext>();
    } catch (const gl::GlUnavailable& e) {
      failure = e.what();
    }
  }
  if (!c) throw gl::GlUnavailable(failure);
  return *c;
}

// A renderer on the golden tables, one per mode, kept for the program's lifetime.
gl::Renderer& renderer(Filtering f, Raster r) {
  static std::unique_ptr<gl::Renderer> cache[2][2];
  context();
  auto& slot = cache[int(f)][int(r)];
  if (!slot)
    slot = std::make_unique<gl::Renderer>(goldenTables().raymap, goldenTables().lsm, goldenTables().ilsm, 1.0,
                                          f, r);
  return *slot;
}

#define REQUIRE_GL()                                          \
  try {                                                       \
    context();                                                \
  } catch (const gl::GlUnavailable& e) {                      \
    FAIL() << "the GLSL port cannot be tested: " << e.what(); \
  }

Scene goldenScene(const std::string& name) {
  return loadScene(std::string(FOLAR_GOLDEN_DIR) + "/" + name + ".json");
}
// An OpenEXR file's channels come back in the file's (alphabetical) order: put them in R, G, B, A order.
ImageF inRgbaOrder(const ImageF& img) {
  ImageF out(img.width, img.height, {"R", "G", "B", "A"});
  for (int c = 0; c < 4; ++c) {
    const auto it = std::find(img.channelNames.begin(), img.channelNames.end(), out.channelNames[c]);
    if (it == img.channelNames.end())
      throw std::runtime_error("image without channel " + out.channelNames[c]);
    out.channels[c] = img.channels[it - img.channelNames.begin()];
  }
  return out;
}
ImageF goldenImage(const std::string& name) {
  return inRgbaOrder(readExr(std::string(FOLAR_GOLDEN_DIR) + "/" + name + ".exr"));
}

ImageF cpuRender(const Scene& s) {
  const RaymapSampler raymap(goldenTables().raymap);
  const LsmSampler lsm(goldenTables().lsm, s.sigma);
  const IlsmSampler ilsm(goldenTables().ilsm, s.sigma);
  if (s.stereo) {
    const auto eyes = stereoViews(s);
    std::vector<ImageF> img = renderFolarViews(s, {eyes[0], eyes[1]}, {&raymap, &lsm, &ilsm}, 2);
    return sideBySide(img[0], img[1]);
  }
  return renderFolar(s, {&raymap, &lsm, &ilsm}, 2);
}

bool isSubnormal(float x) { return x != 0 && std::fabs(x) < 1.17549435e-38f; }

TEST(GlslContext, SurfacelessEglGivesLlvmpipeWithGl45Core) {
  REQUIRE_GL();
  const std::string r = context().renderer();
  std::printf("[ context ] %s\n", r.c_str());
  EXPECT_NE(r.find("4.5"), std::string::npos) << r;
  EXPECT_TRUE(context().isLlvmpipe()) << "the port's tolerances are measured on llvmpipe; this is " << r;
}

// ---- Stages (stage_check.comp) ----

std::vector<Vec4> zeros(size_t n) { return std::vector<Vec4>(n, Vec4{0, 0, 0, 0}); }

// expLane and logLane over their whole range (subnormal results and arguments included) and
// atan2Lane over all quadrants. In a compute shader: identical bits everywhere. In a fragment
// shader llvmpipe's rasterizer threads run with denormals flushed (FTZ/DAZ): the only differences
// allowed there are subnormal exp results read as 0 and subnormal log arguments read as 0
// (ln = -inf); the test prints how many there are.
TEST(GlslStages, ExpLogAtan2AreTheCppBitsExceptFlushedSubnormalsInFragmentShaders) {
  REQUIRE_GL();
  test::Random rng(5);
  std::vector<Vec4> expIn, logIn, atanIn;
  for (int i = 0; i < 200000; ++i) {
    expIn.push_back({rng.uniform(-110.0f, 95.0f), 0, 0, 0});
    logIn.push_back({std::bit_cast<float>(rng.bits() & 0x7fffffffu), 0, 0, 0});  // any positive float
    atanIn.push_back({rng.uniform(-3, 3), rng.uniform(-3, 3), 0, 0});
  }
  for (float s : {0.0f, -0.0f, INFINITY, -INFINITY, 1.0f, -1.0f, 1e-40f, 88.72f, -87.3f, -103.9f, NAN}) {
    expIn.push_back({s, 0, 0, 0});
    logIn.push_back({s, 0, 0, 0});
    atanIn.push_back({s, -s, 0, 0});
    atanIn.push_back({-1.0f, s, 0, 0});
  }
  while (atanIn.size() > expIn.size()) expIn.push_back({0, 0, 0, 0}), logIn.push_back({1, 0, 0, 0});
  const size_t n = expIn.size();
  gl::Renderer& r = renderer(Filtering::Exact, Raster::Exact);
  const Scene scene = goldenScene("group1-sigma1-64");
  int64_t subnormalExp = 0, subnormalLog = 0;
  for (size_t i = 0; i < n; ++i)
    subnormalExp += isSubnormal(expLane(expIn[i][0])), subnormalLog += isSubnormal(logIn[i][0]);
  for (bool fragment : {false, true}) {
    const auto expOut = r.runStage(gl::Stage::Exp, scene, expIn, zeros(n), fragment).out;
    const auto logOut = r.runStage(gl::Stage::Log, scene, logIn, zeros(n), fragment).out;
    const auto atanOut = r.runStage(gl::Stage::Atan2, scene, atanIn, zeros(n), fragment).out;
    int64_t expDiff = 0, expFlushed = 0, logDiff = 0, logFlushed = 0, atanDiff = 0, atanFlushed = 0;
    auto same = [](float x, float y) { return bitsOf(x) == bitsOf(y) || (std::isnan(x) && std::isnan(y)); };
    for (size_t i = 0; i < n; ++i) {
      const float e = expLane(expIn[i][0]), l = logLane(logIn[i][0]),
                  a = atan2Lane(atanIn[i][0], atanIn[i][1]);
      if (!same(e, expOut[i][0])) {
        if (fragment && isSubnormal(e) && expOut[i][0] == 0.0f)
          ++expFlushed;
        else if (++expDiff < 4)
          ADD_FAILURE() << "expLane(" << expIn[i][0] << ") = " << e << ", GLSL " << expOut[i][0];
      }
      if (!same(l, logOut[i][0])) {
        if (fragment && isSubnormal(logIn[i][0]) && logOut[i][0] == -INFINITY)
          ++logFlushed;
        else if (++logDiff < 4)
          ADD_FAILURE() << "logLane(" << logIn[i][0] << ") = " << l << ", GLSL " << logOut[i][0];
      }
      if (!same(a, atanOut[i][0])) {
        if (fragment && (isSubnormal(atanIn[i][0]) || isSubnormal(atanIn[i][1])))
          ++atanFlushed;
        else if (++atanDiff < 4)
          ADD_FAILURE() << "atan2Lane(" << atanIn[i][0] << ", " << atanIn[i][1] << ") = " << a << ", GLSL "
                        << atanOut[i][0];
      }
    }
    std::printf(
        "[ elementary, %s shader ] %zu inputs each: exp %lld differ (+%lld of %lld subnormal results flushed "
        "to 0), log %lld differ (+%lld of %lld subnormal arguments read as 0), atan2 %lld differ (+%lld with "
        "a subnormal argument)\n",
        fragment ? "fragment" : "compute", n, (long long)expDiff, (long long)expFlushed,
        (long long)subnormalExp, (long long)logDiff, (long long)logFlushed, (long long)subnormalLog,
        (long long)atanDiff, (long long)atanFlushed);
    EXPECT_EQ(expDiff + logDiff + atanDiff, 0);
  }
  EXPECT_GT(subnormalExp, 0);  // the inputs reach the subnormal range
  EXPECT_GT(subnormalLog, 0);
}

// snoise at 10^5 random points, 4 in 10 of which have a contributing gradient-tie corner: the
// integer tie rule gives the C++ bits everywhere.
TEST(GlslStages, SimplexNoiseIsTheCppBitsAtTiePointsToo) {
  REQUIRE_GL();
  test::Random rng(9);
  std::vector<Vec4> in;
  for (int i = 0; i < 100000; ++i) {
    const Vec3f v = rng.vec3(-50, 50);
    in.push_back({v.x, v.y, v.z, 0});
  }
  const auto out = renderer(Filtering::Exact, Raster::Exact)
                       .runStage(gl::Stage::Snoise, goldenScene("group1-sigma1-64"), in, zeros(in.size()))
                       .out;
  int64_t diff = 0, ties = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    const Vec3f v{in[i][0], in[i][1], in[i][2]};
    ties += snoiseHasContributingTie(v);
    if (bitsOf(snoise(v)) != bitsOf(out[i][0]) && ++diff < 4)
      ADD_FAILURE() << "snoise(" << v.x << ", " << v.y << ", " << v.z << ") = " << snoise(v) << ", GLSL "
                    << out[i][0];
  }
  std::printf("[ noise ] %zu points, %lld with a contributing tie corner: %lld differ\n", in.size(),
              (long long)ties, (long long)diff);
  EXPECT_EQ(diff, 0);
  EXPECT_GT(ties, int64_t(in.size()) / 4);
}

// Density, facet tracing and weights, and the blended ray-mapped lookup (steps 2-4), bit for bit.
TEST(GlslStages, DensityFacetWeightsAndSampleFacetsAreTheCppBits) {
  REQUIRE_GL();
  test::Random rng(21);
  const size_t n = 50000;
  std::vector<Vec4> pts, dirs, eyes, frags;
  for (size_t i = 0; i < n; ++i) {
    const Vec3f v = rng.vec3(-1.1f, 1.1f), d = rng.direction();
    pts.push_back({v.x, v.y, v.z, 0});
    dirs.push_back({d.x, d.y, d.z, 0});
    const Vec3f e = d * 1.73f, f = rng.vec3(-0.9f, 0.9f);
    eyes.push_back({e.x, e.y, e.z, 0});
    frags.push_back({f.x, f.y, f.z, rng.uniform(0.5f, 1.5f)});
  }
  gl::Renderer& r = renderer(Filtering::Exact, Raster::Exact);
  const Scene scene = goldenScene("group1-sigma1-64");
  const auto dens = r.runStage(gl::Stage::Density, scene, pts, zeros(n)).out;
  const auto facets = r.runStage(gl::Stage::Facets, scene, dirs, zeros(n));
  const auto samples = r.runStage(gl::Stage::SampleFacets, scene, eyes, frags).out;
  const RaymapSampler raymap(goldenTables().raymap);
  int64_t densDiff = 0, facetDiff = 0, sampleDiff = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vec3f v{pts[i][0], pts[i][1], pts[i][2]}, d{dirs[i][0], dirs[i][1], dirs[i][2]};
    densDiff += bitsOf(density(scene.fog, v)) != bitsOf(dens[i][0]);
    const auto slots = facetSlots<float>(traceFacet(d));
    const auto weights = facetWeights(-d, slots);
    for (int s = 0; s < 4; ++s)
      facetDiff += float(slots[s]) != facets.aux[i][s] || bitsOf(weights[s]) != bitsOf(facets.out[i][s]);
    const RayOffset<float> ray = rayOffset(Vec3f{eyes[i][0], eyes[i][1], eyes[i][2]},
                                           Vec3f{frags[i][0], frags[i][1], frags[i][2]}, Vec3f{0, 0, 0});
    const auto s = sampleFacets(raymap, ray, frags[i][3]);
    sampleDiff += bitsOf(s.tau) != bitsOf(samples[i][0]) || bitsOf(s.r) != bitsOf(samples[i][1]);
  }
  std::printf("[ stages ] %zu inputs: density %lld, facet slots/weights %lld, sampleFacets %lld differ\n", n,
              (long long)densDiff, (long long)facetDiff, (long long)sampleDiff);
  EXPECT_EQ(densDiff, 0);
  EXPECT_EQ(facetDiff, 0);
  EXPECT_EQ(sampleDiff, 0);
}

// The light scattering models' lookups (LSM radiance, ILSM integrated radiance at any sign of mu)
// with exact filtering, bit for bit.
TEST(GlslStages, LsmAndIlsmLookupsAreTheCppBitsWithExactFiltering) {
  REQUIRE_GL();
  test::Random rng(33);
  const size_t n = 50000;
  std::vector<Vec4> in;
  for (size_t i = 0; i < n; ++i) {
    const float x = std::exp(rng.uniform(-12.0f, 11.0f)) * (i % 97 == 0 ? 0.0f : 1.0f);
    const float mu = std::exp(rng.uniform(-12.0f, 11.0f)) * (rng.unit() < 0.5f ? -1.0f : 1.0f);
    in.push_back({x, mu, 0, 0});
  }
  gl::Renderer& r = renderer(Filtering::Exact, Raster::Exact);
  const Scene scene = goldenScene("group1-sigma1-64");
  const auto lsmOut = r.runStage(gl::Stage::Lsm, scene, in, zeros(n)).out;
  const auto ilsmOut = r.runStage(gl::Stage::Ilsm, scene, in, zeros(n)).out;
  const LsmSampler lsm(goldenTables().lsm, 1.0);
  const IlsmSampler ilsm(goldenTables().ilsm, 1.0);
  int64_t lsmDiff = 0, ilsmDiff = 0, ilsmFlushed = 0;
  for (size_t i = 0; i < n; ++i) {
    lsmDiff += bitsOf(lsm.radiance(in[i][0])) != bitsOf(lsmOut[i][0]);
    const float cpu = ilsm.integratedAt(coordOfX(in[i][0]), in[i][1]);
    if (bitsOf(cpu) != bitsOf(ilsmOut[i][0])) {
      if (isSubnormal(cpu) && ilsmOut[i][0] == 0.0f)
        ++ilsmFlushed;
      else
        ++ilsmDiff;
    }
  }
  std::printf("[ tables ] %zu lookups: LSM %lld, ILSM %lld differ (+%lld subnormal results flushed)\n", n,
              (long long)lsmDiff, (long long)ilsmDiff, (long long)ilsmFlushed);
  EXPECT_EQ(lsmDiff, 0);
  EXPECT_EQ(ilsmDiff, 0);
}

// expm1Lane over its range (arguments near 0 and subnormal included), bit for bit in a compute
// shader; in a fragment shader the only differences allowed are subnormal arguments or results
// (flushed, as for expLane).
TEST(GlslStages, Expm1IsTheCppBitsExceptFlushedSubnormalsInFragmentShaders) {
  REQUIRE_GL();
  test::Random rng(55);
  std::vector<Vec4> in;
  for (int i = 0; i < 100000; ++i) in.push_back({rng.uniform(-110.0f, 89.0f), 0, 0, 0});
  for (int i = 0; i < 100000; ++i)  // |x| from 2^-140 to 1: Kahan's branch, u = 1 and subnormals
    in.push_back(
        {std::ldexp(rng.uniform(1.0f, 2.0f), -int(rng.bits() % 141)) * (rng.unit() < 0.5f ? -1.0f : 1.0f), 0,
         0, 0});
  for (float s :
       {0.0f, -0.0f, INFINITY, -INFINITY, 0.5f, -0.5f, 0.49999997f, -0.49999997f, 1e-40f, -1e-40f, NAN})
    in.push_back({s, 0, 0, 0});
  gl::Renderer& r = renderer(Filtering::Exact, Raster::Exact);
  const Scene scene = goldenScene("group1-sigma1-64");
  for (bool fragment : {false, true}) {
    const auto out = r.runStage(gl::Stage::Expm1, scene, in, zeros(in.size()), fragment).out;
    int64_t diff = 0, flushed = 0;
    for (size_t i = 0; i < in.size(); ++i) {
      const float cpu = expm1Lane(in[i][0]);
      if (bitsOf(cpu) == bitsOf(out[i][0]) || (std::isnan(cpu) && std::isnan(out[i][0]))) continue;
      if (fragment && (isSubnormal(in[i][0]) || isSubnormal(cpu)))
        ++flushed;
      else if (++diff < 4)
        ADD_FAILURE() << "expm1Lane(" << in[i][0] << ") = " << cpu << ", GLSL " << out[i][0];
    }
    std::printf("[ expm1, %s shader ] %zu inputs: %lld differ (+%lld with a subnormal argument or result)\n",
                fragment ? "fragment" : "compute", in.size(), (long long)diff, (long long)flushed);
    EXPECT_EQ(diff, 0);
  }
}

// The ILSM's increase between two offsets (integratedIncrease, issue 14) with exact filtering, bit
// for bit, on pairs of every kind: across 0, on either side, nearly equal (where the difference of
// two lookups goes negative), below X(0), equal. With hardware filtering it is never negative or NaN
// either.
TEST(GlslStages, IlsmIncreaseIsTheCppBitsAndNeverNegative) {
  REQUIRE_GL();
  test::Random rng(66);
  const size_t n = 60000;
  std::vector<Vec4> in;
  auto logUniform = [&](float lo, float hi) { return std::exp(rng.uniform(lo, hi)); };
  for (size_t i = 0; i < n; ++i) {
    const float x = i % 101 == 0 ? 0.0f : logUniform(-12.0f, 11.0f);
    float lo, hi;
    switch (i % 5) {
      case 0:
        lo = logUniform(-12, 11) * (rng.unit() < 0.5f ? -1 : 1),
        hi = logUniform(-12, 11) * (rng.unit() < 0.5f ? -1 : 1);
        break;
      case 1:
        lo = logUniform(-12, 11), hi = lo * (1 + logUniform(-14, -1));
        break;  // one side, nearly equal
      case 2:
        hi = -logUniform(-12, 11), lo = hi * (1 + logUniform(-14, -1));
        break;  // negative side
      case 3:
        lo = logUniform(-16, -10), hi = logUniform(-16, -9);
        break;  // at or below X(0)
      default:
        lo = hi = logUniform(-12, 11) * (rng.unit() < 0.5f ? -1 : 1);
        break;
    }
    if (lo > hi) std::swap(lo, hi);
    in.push_back({x, lo, hi, 0});
  }
  const Scene scene = goldenScene("group1-sigma1-64");
  const IlsmSampler ilsm(goldenTables().ilsm, 1.0);
  const auto exact =
      renderer(Filtering::Exact, Raster::Exact).runStage(gl::Stage::IlsmIncrease, scene, in, zeros(n)).out;
  const auto hardware =
      renderer(Filtering::Hardware, Raster::Exact).runStage(gl::Stage::IlsmIncrease, scene, in, zeros(n)).out;
  int64_t diff = 0, oldNegative = 0, hardwareBad = 0;
  for (size_t i = 0; i < n; ++i) {
    const float ux = coordOfX(in[i][0]);
    const float cpu = ilsm.integratedIncrease(ux, in[i][1], in[i][2]);
    oldNegative += ilsm.integratedAt(ux, in[i][2]) - ilsm.integratedAt(ux, in[i][1]) < 0;
    if (bitsOf(cpu) != bitsOf(exact[i][0]) && ++diff < 4)
      ADD_FAILURE() << "integratedIncrease(x " << in[i][0] << ", " << in[i][1] << ", " << in[i][2]
                    << ") = " << cpu << ", GLSL " << exact[i][0];
    hardwareBad += !(hardware[i][0] >= 0);
  }
  std::printf(
      "[ ILSM increase ] %zu pairs (%lld where the difference of two lookups is negative): %lld differ; "
      "hardware filtering: %lld negative or NaN\n",
      n, (long long)oldNegative, (long long)diff, (long long)hardwareBad);
  EXPECT_EQ(diff, 0);
  EXPECT_EQ(hardwareBad, 0);
  EXPECT_GT(oldNegative, 0);  // the inputs reach the case the increase exists for
}

// The whole fragment stage and the realistic coloring at random fragments, with and without a
// background distance, bit for bit (except subnormal L, flushed).
TEST(GlslStages, FolarFragmentAndRealisticColorAreTheCppBits) {
  REQUIRE_GL();
  test::Random rng(44);
  const size_t n = 40000;
  std::vector<Vec4> a, b, colorIn;
  for (size_t i = 0; i < n; ++i) {
    const Vec3f e = rng.direction() * rng.uniform(1.2f, 3.0f), f = rng.vec3(-0.9f, 0.9f);
    a.push_back({e.x, e.y, e.z, rng.uniform(0.6f, 1.4f)});
    b.push_back({f.x, f.y, f.z, i % 3 == 0 ? INFINITY : rng.uniform(0.5f, 3.0f)});
    colorIn.push_back({rng.uniform(0, 3), i % 5 == 0 ? 0.0f : std::exp(rng.uniform(-8, 5)), 0, 0});
  }
  gl::Renderer& r = renderer(Filtering::Exact, Raster::Exact);
  const Scene scene = goldenScene("group1-sigma1-64");
  const auto frag = r.runStage(gl::Stage::Fragment, scene, a, b).out;
  const auto color = r.runStage(gl::Stage::Realistic, scene, colorIn, zeros(n)).out;
  const RaymapSampler raymap(goldenTables().raymap);
  const LsmSampler lsm(goldenTables().lsm, 1.0);
  const IlsmSampler ilsm(goldenTables().ilsm, 1.0);
  FolarScene fs;
  fs.sigma = 1.0f;
  fs.fog = scene.fog;
  fs.laser = scene.laser;
  fs.settings = scene.folar;
  fs.raymap = &raymap, fs.lsm = &lsm, fs.ilsm = &ilsm;
  int64_t fragDiff = 0, lit = 0, colorDiff = 0;
  for (size_t i = 0; i < n; ++i) {
    const RawFragment<float> cpu =
        folarFragment(fs, Vec3f{a[i][0], a[i][1], a[i][2]}, Vec3f{b[i][0], b[i][1], b[i][2]}, Vec3f{0, 0, 0},
                      a[i][3], b[i][3]);
    lit += cpu.L > 0;
    fragDiff +=
        bitsOf(cpu.tau) != bitsOf(frag[i][0]) || (bitsOf(cpu.L) != bitsOf(frag[i][1]) && !isSubnormal(cpu.L));
    const Rgba<float> c = realisticColor(scene.realistic, colorIn[i][0], colorIn[i][1]);
    colorDiff += bitsOf(c.r) != bitsOf(color[i][0]) || bitsOf(c.g) != bitsOf(color[i][1]) ||
                 bitsOf(c.b) != bitsOf(color[i][2]) || bitsOf(c.a) != bitsOf(color[i][3]);
  }
  std::printf("[ fragment ] %zu fragments (%lld lit): %lld differ; realistic colours: %lld differ\n", n,
              (long long)lit, (long long)fragDiff, (long long)colorDiff);
  EXPECT_EQ(fragDiff, 0);
  EXPECT_EQ(colorDiff, 0);
  EXPECT_GT(lit, int64_t(n) / 10);
}

// ---- Whole frames ----

struct FrameAgreement {
  int64_t pixels = 0, identical = 0;  // all four channels the same bits
  double maxRel[3] = {0, 0, 0};       // per channel R, G (relative to the reference), B (absolute)
};
FrameAgreement agreement(const ImageF& ref, const ImageF& img) {
  FrameAgreement a;
  a.pixels = int64_t(ref.width) * ref.height;
  for (int64_t i = 0; i < a.pixels; ++i) {
    bool same = true;
    for (int c = 0; c < 4; ++c) same &= bitsOf(ref.channels[c][i]) == bitsOf(img.channels[c][i]);
    a.identical += same;
    for (int c = 0; c < 2; ++c) {
      const double r = ref.channels[c][i], v = img.channels[c][i];
      if (r != v) a.maxRel[c] = std::max(a.maxRel[c], r == 0 ? INFINITY : std::fabs(v - r) / std::fabs(r));
    }
    const double rb = ref.channels[2][i], vb = img.channels[2][i];
    if (bitsOf(float(rb)) != bitsOf(float(vb)))
      a.maxRel[2] =
          std::max(a.maxRel[2], std::isfinite(rb) && std::isfinite(vb) ? std::fabs(vb - rb) : INFINITY);
  }
  return a;
}

const char* kGoldens[] = {"group1-sigma1-64", "group2-sigma1-64", "group3-sigma1-64",
                          "group1-sigma1-stereo-headset-64"};

// Exact mode (texelFetch filtering, CPU coverage): at least 99.9% of each golden image's pixels
// have the golden bits in all four channels, and any other pixel is within 2^-20 relative in tau
// and L and 1e-6 in ln L (the differences llvmpipe's subnormal flush can leave). Measured: 100%.
TEST(GlslGolden, ExactModeGivesTheGoldenBits) {
  REQUIRE_GL();
  for (const char* name : kGoldens) {
    const ImageF ref = goldenImage(name);
    const ImageF img = renderer(Filtering::Exact, Raster::Exact).render(goldenScene(name));
    ASSERT_EQ(img.width, ref.width);
    ASSERT_EQ(img.height, ref.height);
    const FrameAgreement a = agreement(ref, img);
    std::printf(
        "[ golden exact ] %-34s %lld of %lld pixels identical (%.3f%%); max rel tau %.3g, L %.3g, abs ln L "
        "%.3g\n",
        name, (long long)a.identical, (long long)a.pixels, 100.0 * a.identical / a.pixels, a.maxRel[0],
        a.maxRel[1], a.maxRel[2]);
    EXPECT_GE(double(a.identical), 0.999 * double(a.pixels)) << name;
    EXPECT_LE(a.maxRel[0], std::ldexp(1.0, -20)) << name;
    EXPECT_LE(a.maxRel[1], std::ldexp(1.0, -20)) << name;
    EXPECT_LE(a.maxRel[2], 1e-6) << name;
  }
}

struct Accuracy {
  double sse[3];  // R, G, B (B over both L > 0)
  double maxRelTau, maxRelL;
  double p99RelL;
};
Accuracy accuracy(const ImageF& ref, const ImageF& img) {
  const Comparison c = compareImages(ref, img, {"R", "G", "B"}, 0);
  Accuracy a{};
  for (int k = 0; k < 3; ++k) a.sse[k] = c.channels[k].sse.defined ? c.channels[k].sse.value : NAN;
  std::vector<double> relL;
  for (size_t i = 0; i < ref.channels[0].size(); ++i) {
    const double t = ref.channels[0][i], tv = img.channels[0][i], l = ref.channels[1][i],
                 lv = img.channels[1][i];
    if (t != tv) a.maxRelTau = std::max(a.maxRelTau, t == 0 ? INFINITY : std::fabs(tv - t) / t);
    const double rl = l == lv ? 0.0 : (l == 0 ? INFINITY : std::fabs(lv - l) / l);
    a.maxRelL = std::max(a.maxRelL, rl);
    relL.push_back(rl);
  }
  std::sort(relL.begin(), relL.end());
  a.p99RelL = relL[size_t(0.99 * (relL.size() - 1))];
  return a;
}

void printAccuracy(const char* what, const char* name, const Accuracy& a) {
  std::printf(
      "[ %s ] %-34s SSE tau %.3g, L %.3g, ln L %.3g; max rel tau %.3g, L %.3g (99th percentile %.3g)\n", what,
      name, a.sse[0], a.sse[1], a.sse[2], a.maxRelTau, a.maxRelL, a.p99RelL);
}

// Hardware filtering (GL_LINEAR at the texel-centre remap) with the CPU's coverage, against the
// goldens (docs/porting.md): the bounds of L and ln L are 5-7 times the largest values measured on
// llvmpipe since Q is the ILSM's increase (issue 14); tau's are those set before it (tau did not move).
TEST(GlslGolden, HardwareFilteringStaysWithinTheStatedSseAndRelativeError) {
  REQUIRE_GL();
  for (const char* name : kGoldens) {
    const Accuracy a =
        accuracy(goldenImage(name), renderer(Filtering::Hardware, Raster::Exact).render(goldenScene(name)));
    printAccuracy("hardware", name, a);
    EXPECT_LT(a.sse[0], 1e-12) << name;
    EXPECT_LT(a.sse[1], 2e-13) << name;
    EXPECT_LT(a.sse[2], 5e-11) << name;
    EXPECT_LT(a.maxRelTau, 5e-5) << name;
    EXPECT_LT(a.maxRelL, 2e-3) << name;
    EXPECT_LT(a.p99RelL, 2e-5) << name;
  }
}

// GL's own rasterization and float varyings (the engine path), either filtering: the fragment's
// world position moves by up to the CPU's 1/256-pixel vertex snapping, which the laser's narrow
// beam amplifies in L. Bounds 4-6 times the measured values (docs/porting.md).
TEST(GlslGolden, GlRasterizationStaysWithinTheStatedSseAndRelativeError) {
  REQUIRE_GL();
  for (Filtering f : {Filtering::Exact, Filtering::Hardware})
    for (const char* name : kGoldens) {
      const Accuracy a = accuracy(goldenImage(name), renderer(f, Raster::Gl).render(goldenScene(name)));
      printAccuracy(f == Filtering::Exact ? "gl raster, exact filtering" : "gl raster, hardware filtering",
                    name, a);
      EXPECT_LT(a.sse[0], 2e-7) << name;
      EXPECT_LT(a.sse[1], 1e-3) << name;
      EXPECT_LT(a.sse[2], 2e-5) << name;
      EXPECT_LT(a.maxRelTau, 1.0) << name;
      EXPECT_LT(a.maxRelL, 1.0) << name;
      EXPECT_LT(a.p99RelL, 0.02) << name;
    }
}

// Beyond the goldens (raw, one particle): several overlapping particles (blend order), a
// background plane (depth test, rBg, realistic background colour), realistic coloring, an image
// size that is not a multiple of anything, the exact midpoint and the thesis attenuation: the
// port in exact mode gives the CPU renderer's bits.
TEST(GlslRender, ExactModeGivesTheCpuBitsForParticlesBackgroundAndBothColorings) {
  REQUIRE_GL();
  Scene s = goldenScene("group2-sigma1-64");
  s.width = 83, s.height = 61;
  s.particles = {Particle{{0, 0, 0}, 2.0f}, Particle{{0.3f, 0.1f, -0.2f}, 1.2f},
                 Particle{{-0.4f, 0, 0.3f}, 0.8f}, Particle{{0.5f, -0.3f, 0.1f}, 0.9f}};
  // The plane faces the camera and cuts through the particles: part of their fragments lie behind it.
  const int64_t open = [&] {
    const RaymapSampler raymap(goldenTables().raymap);
    const LsmSampler lsm(goldenTables().lsm, s.sigma);
    const IlsmSampler ilsm(goldenTables().ilsm, s.sigma);
    RenderStats stats;
    renderFolar(s, {&raymap, &lsm, &ilsm}, 2, &stats);
    return stats.fragments;
  }();
  s.background = Background{{0.2, -0.3, 0.25}, {-0.577, 0.577, -0.577}, {0.1f, 0.2f, 0.3f}};
  {
    const RaymapSampler raymap(goldenTables().raymap);
    const LsmSampler lsm(goldenTables().lsm, s.sigma);
    const IlsmSampler ilsm(goldenTables().ilsm, s.sigma);
    RenderStats stats;
    renderFolar(s, {&raymap, &lsm, &ilsm}, 2, &stats);
    std::printf("[ cpu vs port ] %lld fragments without the plane, %lld in front of it\n", (long long)open,
                (long long)stats.fragments);
    EXPECT_LT(stats.fragments, open);
    EXPECT_GT(stats.fragments, open / 4);
  }
  // A second plane, edge-on to the view (its normal the camera's right vector), to the right of the
  // eye: only the rays of the image's right part meet it, so the realistic background colour
  // covers part of the image and the rest stays transparent.
  const Background planes[2] = {*s.background,
                                Background{{-0.2, 0, 0.2}, {-0.707, 0, 0.707}, {0.4f, 0.3f, 0.2f}}};
  for (const Background& plane : planes)
    for (ColoringMode mode : {ColoringMode::Raw, ColoringMode::Realistic})
      for (int variant = 0; variant < 2; ++variant) {
        s.background = plane;
        s.coloring = mode;
        s.folar.midpoint = variant ? MidpointMode::Exact : MidpointMode::Fragment;
        s.folar.attenuation = variant ? AttenuationMode::Thesis : AttenuationMode::Scaled;
        const ImageF cpu = cpuRender(s);
        const ImageF port = renderer(Filtering::Exact, Raster::Exact).render(s);
        const FrameAgreement a = agreement(cpu, port);
        int64_t background = 0;
        for (float alpha : cpu.channels[3]) background += alpha == 1.0f;
        std::printf(
            "[ cpu vs port ] plane %d, %s, variant %d: %lld of %lld pixels identical (%lld with alpha 1)\n",
            int(&plane - planes), mode == ColoringMode::Raw ? "raw" : "realistic", variant,
            (long long)a.identical, (long long)a.pixels, (long long)background);
        EXPECT_EQ(a.identical, a.pixels);
      }
}

// The thesis's scenes (examples/scenes: Groups 1-5 at every density, raw and realistic, stereo) at
// 64^2 with 64/64/64 tables built for each scene's density: exact mode against the CPU renderer.
// At least 99.9% of each image's pixels are bit-identical; a differing pixel may only be one
// whose CPU value is subnormal in some channel (llvmpipe's fragment threads flush those to 0).
TEST(GlslRender, ExactModeGivesTheCpuBitsOnTheThesisScenes) {
  REQUIRE_GL();
  int64_t scenes = 0, total = 0, identical = 0, subnormal = 0;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(FOLAR_SCENES_DIR)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    if (name.rfind("group", 0) != 0 && name.rfind("stereo", 0) != 0) continue;
    Scene s = loadScene(file.string());
    s.width = s.height = 64;
    if (s.stereo) s.stereo->width = s.stereo->height = 64;
    const test::TestTables tables = test::buildTestTables(64, 64, s.fog.alpha, s.sigma);
    const RaymapSampler raymap(tables.raymap);
    const LsmSampler lsm(tables.lsm, s.sigma);
    const IlsmSampler ilsm(tables.ilsm, s.sigma);
    std::vector<View> views;
    if (s.stereo) {
      const auto eyes = stereoViews(s);
      views = {eyes[0], eyes[1]};
    } else {
      views = {monoView(s)};
    }
    const std::vector<ImageF> cpu = renderFolarViews(s, views, {&raymap, &lsm, &ilsm}, 2);
    gl::Renderer port(tables.raymap, tables.lsm, tables.ilsm, s.sigma, Filtering::Exact, Raster::Exact);
    const std::vector<ImageF> gpu = port.renderViews(s, views);
    for (size_t v = 0; v < views.size(); ++v) {
      const FrameAgreement a = agreement(cpu[v], gpu[v]);
      int64_t unexplained = 0, flushed = 0;
      for (int64_t i = 0; i < a.pixels; ++i) {
        bool same = true, sub = false;
        for (int c = 0; c < 4; ++c) {
          same &= bitsOf(cpu[v].channels[c][i]) == bitsOf(gpu[v].channels[c][i]);
          sub |= isSubnormal(cpu[v].channels[c][i]);
        }
        if (!same) (sub ? flushed : unexplained) += 1;
      }
      std::printf(
          "[ thesis scenes ] %-24s %s%lld of %lld pixels identical, %lld differ at a subnormal, %lld "
          "otherwise\n",
          name.c_str(), views.size() > 1 ? (v ? "right eye " : "left eye ") : "", (long long)a.identical,
          (long long)a.pixels, (long long)flushed, (long long)unexplained);
      EXPECT_GE(double(a.identical), 0.999 * double(a.pixels)) << name;
      EXPECT_EQ(unexplained, 0) << name;
      total += a.pixels, identical += a.identical, subnormal += flushed;
    }
    ++scenes;
  }
  std::printf("[ thesis scenes ] %lld scenes: %lld of %lld pixels identical, %lld differ at a subnormal\n",
              (long long)scenes, (long long)identical, (long long)total, (long long)subnormal);
  EXPECT_GE(scenes, 20);
}

// Where the difference of two ILSM lookups made L negative (issue 14, docs/accuracy.md: high
// densities, both ends of the lit range on one side of the laser), the port in exact mode gives
// the CPU renderer's bits with both midpoints, and no pixel has L < 0 or NaN (B = ln L is -inf
// exactly where L = 0). With that difference put back into the shader's integratedRadiance by
// hand, these frames had 20 / 54 (Group 1, midpoint fragment / exact) and 182 / 151 (Group 3)
// pixels with L < 0 or NaN, and 30-64% of their pixels differed from the CPU's.
TEST(GlslRender, ExactModeGivesTheCpuBitsAndNoNegativeLAtHighDensities) {
  REQUIRE_GL();
  const std::pair<const char*, double> cases[] = {{"group1-sigma1", 10.0}, {"group3-sigma1", 20.0}};
  for (const auto& [file, sigma] : cases) {
    Scene s = loadScene(std::string(FOLAR_SCENES_DIR) + "/" + file + ".json");
    s.width = s.height = 128;
    s.sigma = sigma;
    const test::TestTables tables = test::buildTestTables(64, 64, s.fog.alpha, s.sigma);
    const RaymapSampler raymap(tables.raymap);
    const LsmSampler lsm(tables.lsm, s.sigma);
    const IlsmSampler ilsm(tables.ilsm, s.sigma);
    gl::Renderer port(tables.raymap, tables.lsm, tables.ilsm, s.sigma, Filtering::Exact, Raster::Exact);
    for (MidpointMode midpoint : {MidpointMode::Fragment, MidpointMode::Exact}) {
      s.folar.midpoint = midpoint;
      const ImageF cpu = renderFolar(s, {&raymap, &lsm, &ilsm}, 2);
      const ImageF gpu = port.render(s);
      const FrameAgreement a = agreement(cpu, gpu);
      int64_t lit = 0, bad = 0;
      for (int64_t i = 0; i < a.pixels; ++i) {
        const float L = gpu.channels[1][i], lnL = gpu.channels[2][i];
        lit += L > 0;
        bad += !(L >= 0) || std::isnan(lnL) || ((L == 0) != (lnL == -INFINITY));
      }
      const char* m = midpoint == MidpointMode::Exact ? "exact" : "fragment";
      std::printf(
          "[ high density ] %s at sigma %g, midpoint %s: %lld of %lld pixels identical, %lld lit, %lld with "
          "L < 0 or NaN\n",
          file, sigma, m, (long long)a.identical, (long long)a.pixels, (long long)lit, (long long)bad);
      EXPECT_EQ(a.identical, a.pixels) << file << " midpoint " << m;
      EXPECT_EQ(bad, 0) << file << " midpoint " << m;
    }
  }
}

// ---- The tool ----

using test::CommandResult;
CommandResult run(const std::string& command) { return test::runCommand(command); }

// folar-gl render on a golden scene file writes the golden image (tables built into a fresh cache).
TEST(GlslCli, RenderOfAGoldenSceneFileWritesTheGoldenBits) {
  REQUIRE_GL();
  const fs::path dir = test::freshDir("glsl_cli");
  const CommandResult r =
      run(std::string(FOLAR_GL_EXE) + " render " + FOLAR_GOLDEN_DIR + "/group3-sigma1-64.json --out " +
          (dir / "g3.exr").string() + " --tables-dir " + (dir / "tables").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const FrameAgreement a =
      agreement(goldenImage("group3-sigma1-64"), inRgbaOrder(readExr((dir / "g3.exr").string())));
  EXPECT_EQ(a.identical, a.pixels);
  fs::remove_all(dir);
}

// The golden scene files (tests/golden/<name>.json) are what a port renders: build/folar render
// on each reproduces its golden image bit for bit, with the tables it builds for the file (no GL).
TEST(GoldenSceneFiles, FolarRenderOfEachReproducesItsGoldenImage) {
  const fs::path dir = test::freshDir("golden_files");
  for (const char* name : kGoldens) {
    const std::string out = (dir / (std::string(name) + ".exr")).string();
    const CommandResult r =
        run(std::string(FOLAR_EXE) + " render " + FOLAR_GOLDEN_DIR + "/" + name + ".json --out " + out +
            " --tables-dir " + (dir / "tables").string() + " --threads 2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const FrameAgreement a = agreement(goldenImage(name), inRgbaOrder(readExr(out)));
    EXPECT_EQ(a.identical, a.pixels) << name;
  }
  fs::remove_all(dir);
}

// llvmpipe's thread count does not change a bit: LP_NUM_THREADS 1, 2 and 3 give the golden image
// (the stereo one: two views, several tiles each) in both raster modes' exact filtering.
TEST(GlslCli, AnyLlvmpipeThreadCountGivesTheSameBits) {
  REQUIRE_GL();
  const fs::path dir = test::freshDir("glsl_threads");
  const std::string name = "group1-sigma1-stereo-headset-64";
  for (const char* raster : {"exact", "gl"}) {
    ImageF first;
    for (int threads : {1, 2, 3}) {
      const std::string out = (dir / ("t" + std::to_string(threads) + ".exr")).string();
      const CommandResult r = run("LP_NUM_THREADS=" + std::to_string(threads) + " " + FOLAR_GL_EXE +
                                  " render " + FOLAR_GOLDEN_DIR + "/" + name + ".json --raster " + raster +
                                  " --out " + out + " --tables-dir " + (dir / "tables").string());
      ASSERT_EQ(r.exitCode, 0) << r.output;
      const ImageF img = inRgbaOrder(readExr(out));
      if (threads == 1) {
        first = img;
        if (std::string(raster) == "exact") {
          const FrameAgreement g = agreement(goldenImage(name), img);
          EXPECT_EQ(g.identical, g.pixels);
        }
        continue;
      }
      const FrameAgreement a = agreement(first, img);
      EXPECT_EQ(a.identical, a.pixels) << raster << " raster, LP_NUM_THREADS=" << threads;
    }
  }
  fs::remove_all(dir);
}

// Without an EGL display (here: glvnd pointed at no vendor library) folar-gl exits 2 saying which
// step failed and which packages provide it, and writes nothing.
TEST(GlslCli, NoEglDisplayFailsSayingWhatIsMissing) {
  const fs::path dir = test::freshDir("glsl_noegl");
  const CommandResult r =
      run("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json " + std::string(FOLAR_GL_EXE) +
          " render " + FOLAR_GOLDEN_DIR + "/group1-sigma1-64.json --out " + (dir / "x.exr").string() +
          " --tables-dir " + (dir / "tables").string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("no EGL display"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libegl-mesa0"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.exr"));
  fs::remove_all(dir);
}

// What the port does not have is refused before anything is drawn, naming why: the plus variant
// and an eye inside a particle (the CPU renderer's enclosing form, docs/method.md section 7.10).
TEST(GlslRender, ThePlusVariantAndAnEyeInsideAParticleAreRefusedNamingWhy) {
  REQUIRE_GL();
  gl::Renderer& r = renderer(Filtering::Exact, Raster::Exact);
  Scene s = goldenScene("group2-sigma1-64");
  s.path = "inside.json";
  s.folar.variant = FolarVariant::Plus;
  try {
    r.render(s);
    FAIL() << "the plus variant was rendered";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("folar.variant \"plus\" has no GLSL port"), std::string::npos)
        << e.what();
  }
  s.folar.variant = FolarVariant::Thesis;
  s.particles.push_back(Particle{s.camera.position + Vec3f{0.1f, 0, 0}, 0.5f});  // radius 0.25 > 0.1
  try {
    r.render(s);
    FAIL() << "an eye inside a particle was rendered";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("inside.json: /particles/1"), std::string::npos) << m;
    EXPECT_NE(m.find("contains the eye"), std::string::npos) << m;
  }
  s.particles.back().size = 0.19f;  // radius 0.095: the eye is outside, the frame renders
  EXPECT_NO_THROW(r.render(s));
}

TEST(GlslCli, BadModesAndScenesAreRefusedNamingWhatIsAllowed) {
  const fs::path dir = test::freshDir("glsl_bad");
  const std::string exe = std::string(FOLAR_GL_EXE) + " render " + FOLAR_GOLDEN_DIR +
                          "/group1-sigma1-64.json --out " + (dir / "x.exr").string();
  CommandResult r = run(exe + " --filtering linear");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--filtering"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hardware"), std::string::npos) << r.output;
  r = run(exe + " --raster msaa");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--raster"), std::string::npos) << r.output;
  r = run(exe + " --threads 2");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("LP_NUM_THREADS"), std::string::npos) << r.output;
  std::FILE* f = std::fopen((dir / "bad.json").c_str(), "w");
  std::fputs(
      "{\"camera\": {\"position\": [0, 0, 2], \"direction\": [0, 0, -1], \"up\": [0, 1, 0]}, \"fog\": "
      "{\"sigma\": 500}}",
      f);
  std::fclose(f);
  r = run(std::string(FOLAR_GL_EXE) + " render " + (dir / "bad.json").string() + " --out " +
          (dir / "x.exr").string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("/fog/sigma"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[0.01, 100]"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.exr"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
