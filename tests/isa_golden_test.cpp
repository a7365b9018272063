// Whole frames through the dispatched fragment kernels (raster/shade.h), under every instruction
// set the CPU has: the golden images of tests/pipeline_test.cpp (Golden.*) come out bit for bit,
// and realistic-coloring and classic-particle frames equal the rasterizer's own.
//
// The rasterizer (raster/pipeline.cpp) does not call the kernels yet; this test rasterizes with
// its public stages (billboard quads, clipping and setup, coverage, perspective-correct world
// position, the background depth test), shades each particle's fragments in one kernel batch and
// blends as it does, so the frames depend on the kernels' bits alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "image_io.h"
#include "pipeline.h"
#include "shade.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

enum class Shader { Folar, Particle };

Vec3d toD(const Vec3f& v) { return {v.x, v.y, v.z}; }
Vec3f toF(const Vec3d& v) { return {float(v.x), float(v.y), float(v.z)}; }

ImageF renderThroughKernels(const Scene& scene, const View& view, const FrameTables& tables, Shader shader,
                            const ShadeKernels& k) {
  const Projection& proj = view.projection;
  const int width = proj.width, height = proj.height;
  ImageF image(width, height, {"R", "G", "B", "A"});
  const bool realistic = scene.coloring == ColoringMode::Realistic;
  const Vec3d eye = toD(proj.camera.position);
  if (realistic && scene.background)
    for (int py = 0; py < height; ++py)
      for (int px = 0; px < width; ++px)
        if (std::isfinite(backgroundDistance(scene.background, eye, proj.pixelDirection(px, py)))) {
          image.at(0, px, py) = scene.background->color.x, image.at(1, px, py) = scene.background->color.y;
          image.at(2, px, py) = scene.background->color.z, image.at(3, px, py) = 1.0f;
        }
  FolarScene fs;
  fs.sigma = static_cast<float>(scene.sigma), fs.fog = scene.fog, fs.laser = scene.laser,
  fs.settings = scene.folar;
  fs.raymap = tables.raymap, fs.lsm = tables.lsm, fs.ilsm = tables.ilsm;
  ParticleScene ps;
  ps.sigma = fs.sigma, ps.fog = scene.fog, ps.laser = scene.laser, ps.lsm = tables.lsm;
  // Back to front from the point the billboards face, stable for ties (as the rasterizer).
  const Vec3d from = toD(view.facing.position);
  std::vector<size_t> order(scene.particles.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return length(toD(scene.particles[a].center) - from) > length(toD(scene.particles[b].center) - from);
  });
  for (size_t index : order) {
    const Particle& p = scene.particles[index];
    const Billboard quad = billboardQuad(p, view.facing);
    std::vector<int> pixel;
    std::vector<float> x, y, z, bg;
    for (const SetupTriangle& t : quadTriangles(quad.corners, proj, scene.nearPlane))
      for (int py = t.minY; py <= t.maxY; ++py)
        for (int px = t.minX; px <= t.maxX; ++px) {
          const Coverage c = coverage(t, px, py);
          if (!c.covered) continue;
          const Vec3d world = interpolateWorld(t, c);
          const Vec3d toFrag = world - eye;
          const double distance = length(toFrag);
          const double b = backgroundDistance(scene.background, eye, toFrag / distance);
          if (distance > b) continue;
          pixel.push_back(py * width + px);
          x.push_back(float(world.x)), y.push_back(float(world.y)), z.push_back(float(world.z));
          bg.push_back(float(b));
        }
    const int n = static_cast<int>(pixel.size());
    std::vector<float> tau(n), L(n), cr(n), cg(n), cb(n), ca(n);
    const float radius = 0.5f * p.size;
    if (shader == Shader::Folar)
      k.folar(fs, proj.camera.position, p.center, radius, n, x.data(), y.data(), z.data(), bg.data(),
              tau.data(), L.data());
    else
      k.particle(ps, p.center, radius, toF(quad.right), toF(quad.up), n, x.data(), y.data(), z.data(),
                 tau.data(), L.data());
    if (realistic)
      k.realistic(scene.realistic, n, tau.data(), L.data(), cr.data(), cg.data(), cb.data(), ca.data());
    for (int i = 0; i < n; ++i) {
      const int px = pixel[i] % width, py = pixel[i] / width;
      if (!realistic) {
        image.at(0, px, py) += tau[i];
        image.at(1, px, py) += L[i];
      } else {
        const Rgba<float> dst{image.at(0, px, py), image.at(1, px, py), image.at(2, px, py),
                              image.at(3, px, py)};
        const Rgba<float> out = blendOver(Rgba<float>{cr[i], cg[i], cb[i], ca[i]}, dst);
        image.at(0, px, py) = out.r, image.at(1, px, py) = out.g, image.at(2, px, py) = out.b,
                        image.at(3, px, py) = out.a;
      }
    }
  }
  if (!realistic)
    for (int py = 0; py < height; ++py)
      for (int px = 0; px < width; ++px) {
        image.at(2, px, py) = logLane(image.at(1, px, py));
        image.at(3, px, py) = 1.0f;
      }
  return image;
}

// Bit-for-bit, naming the channel and the first pixels that moved.
void expectSameImage(const std::string& what, const ImageF& want, const ImageF& got) {
  ASSERT_EQ(want.width, got.width);
  ASSERT_EQ(want.height, got.height);
  for (size_t c = 0; c < want.channels.size(); ++c) {
    const size_t src = std::find(got.channelNames.begin(), got.channelNames.end(), want.channelNames[c]) -
                       got.channelNames.begin();
    ASSERT_LT(src, got.channels.size());
    int moved = 0;
    std::string first;
    for (size_t i = 0; i < want.channels[c].size(); ++i)
      if (test::bitsOf(want.channels[c][i]) != test::bitsOf(got.channels[src][i]) && moved++ < 3)
        first += " (" + std::to_string(i % want.width) + "," + std::to_string(i / want.width) +
                 "): " + std::to_string(want.channels[c][i]) + " -> " + std::to_string(got.channels[src][i]);
    EXPECT_EQ(moved, 0) << what << " channel " << want.channelNames[c] << ": " << moved << " pixels moved;"
                        << first;
  }
}

// The tables and scenes of tests/pipeline_test.cpp's golden images.
const test::TestTables& goldenTables() {
  static const test::TestTables t = test::buildTestTables(64, 64);
  return t;
}
Scene thesisScene(const Vec3d& view, const Vec3d& up) {
  Scene s;
  s.width = s.height = 64;
  s.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  s.particles = {Particle{{0, 0, 0}, 2.0f}};
  const Vec3d d = normalize(view);
  s.camera = makeCameraBasis(d * -1.73, view, up);
  return s;
}

class IsaFrames : public testing::TestWithParam<Isa> {
 protected:
  void SetUp() override {
    if (!isaSupported(GetParam()))
      GTEST_SKIP() << "this CPU lacks " << isaMissingFeatures(GetParam()) << ": " << isaName(GetParam())
                   << " not tested";
  }
};

TEST_P(IsaFrames, GoldenImagesComeOutBitForBit) {
  const ShadeKernels& k = shadeKernels(GetParam());
  const RaymapSampler raymap(goldenTables().raymap);
  const LsmSampler lsm(goldenTables().lsm, 1.0);
  const IlsmSampler ilsm(goldenTables().ilsm, 1.0);
  const FrameTables tables{&raymap, &lsm, &ilsm};
  const std::string dir = FOLAR_GOLDEN_DIR;
  const struct {
    const char* name;
    Vec3d view, up;
  } mono[] = {{"group1-sigma1-64", {0, -0.851, -0.526}, {0, -0.526, -0.851}},
              {"group2-sigma1-64", {0.577, -0.577, 0.577}, {0.408, 0.816, 0.408}},
              {"group3-sigma1-64", {0, 0, -1}, {0, 1, 0}}};
  for (const auto& m : mono) {
    const Scene s = thesisScene(m.view, m.up);
    expectSameImage(m.name, readExr(dir + "/" + m.name + ".exr"),
                    renderThroughKernels(s, monoView(s), tables, Shader::Folar, k));
  }
  Scene s = thesisScene({0, -0.851, -0.526}, {0, -0.526, -0.851});
  StereoParams st;
  st.fovLeft = kHeadsetFovLeftEye;
  st.fovRight = mirrored(kHeadsetFovLeftEye);
  st.width = st.height = 64;
  st.facing = BillboardFacing::Eye;
  s.stereo = st;
  const auto eyes = stereoViews(s);
  expectSameImage("group1-sigma1-stereo-headset-64", readExr(dir + "/group1-sigma1-stereo-headset-64.exr"),
                  sideBySide(renderThroughKernels(s, eyes[0], tables, Shader::Folar, k),
                             renderThroughKernels(s, eyes[1], tables, Shader::Folar, k)));
}

// Several particles, a background, realistic coloring, both FOLAR settings and the classic
// particle fog: the rasterizer's frames (its 8-lane templates give the scalar bits).
TEST_P(IsaFrames, RealisticAndParticleFramesEqualTheRasterizers) {
  const ShadeKernels& k = shadeKernels(GetParam());
  const test::TestTables& t = goldenTables();
  const RaymapSampler raymap(t.raymap);
  const LsmSampler lsm(t.lsm, 1.0);
  const IlsmSampler ilsm(t.ilsm, 1.0);
  const FrameTables tables{&raymap, &lsm, &ilsm};
  Scene s = thesisScene({0, -0.851, -0.526}, {0, -0.526, -0.851});
  s.width = s.height = 72;
  s.particles = {Particle{{0, 0, 0}, 2.0f}, Particle{{0.3f, 0.1f, -0.2f}, 1.2f},
                 Particle{{-0.4f, 0, 0.3f}, 0.8f}};
  s.background = Background{{0, -0.3 * 0.851, -0.3 * 0.526}, {0, 0.851, 0.526}, {0.1f, 0.2f, 0.3f}};
  for (ColoringMode mode : {ColoringMode::Raw, ColoringMode::Realistic})
    for (int settings = 0; settings < 2; ++settings) {
      s.coloring = mode;
      s.folar.midpoint = settings ? MidpointMode::Exact : MidpointMode::Fragment;
      s.folar.attenuation = settings ? AttenuationMode::Thesis : AttenuationMode::Scaled;
      const std::string what = std::string(mode == ColoringMode::Raw ? "raw" : "realistic") + " settings " +
                               std::to_string(settings);
      expectSameImage("folar " + what, renderFolar(s, tables, 2),
                      renderThroughKernels(s, monoView(s), tables, Shader::Folar, k));
      expectSameImage("particle " + what, renderParticleViews(s, {monoView(s)}, lsm, 2).front(),
                      renderThroughKernels(s, monoView(s), tables, Shader::Particle, k));
    }
}

INSTANTIATE_TEST_SUITE_P(Isa, IsaFrames, testing::Values(Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512),
                         [](const testing::TestParamInfo<Isa>& i) { return std::string(isaName(i.param)); });

}  // namespace
}  // namespace folar
