// Stereo views and the head-motion premise: eye positions and four-angle projections against
// independently written formulas (glm's lookAt and frustum), ipd 0 = mono bit for bit, head
// translation moves the image as a pinhole predicts, billboard facing modes, the classic particle
// fog turning with the head while the ray-march and FOLAR stay fixed in the world, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

#include "image_compare.h"
#include "image_preview.h"
#include "test_render.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

using test::Method;
using test::methodName;
using test::renderStereo;
using test::renderViews;

glm::dvec3 g(const Vec3d& v) { return {v.x, v.y, v.z}; }
glm::dvec3 g(const Vec3f& v) { return {v.x, v.y, v.z}; }
constexpr double kDeg = M_PI / 180.0;

const test::TestTables& tables() {
  static const test::TestTables t = test::buildTestTables(32, 32);
  return t;
}

struct Samplers {
  RaymapSampler raymap{tables().raymap};
  LsmSampler lsm{tables().lsm, 1.0};
  IlsmSampler ilsm{tables().ilsm, 1.0};
  FrameTables frame() const { return {&raymap, &lsm, &ilsm}; }
};
const Samplers& samplers() {
  static const Samplers s;
  return s;
}

// Group 1's particle and laser, seen from `eye` towards the origin.
Scene groupScene(int size, const Vec3d& eye = {0, 1.472, 0.910}, const Vec3d& up = {0, -0.526, -0.851}) {
  Scene s = test::group1Scene(size);
  s.camera = makeCameraBasis(eye, eye * -1.0, up);
  return s;
}

std::vector<ImageF> render(const Scene& s, const std::vector<View>& views, Method m, int threads = 2) {
  return renderViews(s, views, m, samplers().frame(), 0.01, threads);
}

bool sameBits(const ImageF& a, const ImageF& b) {
  if (a.width != b.width || a.height != b.height || a.channels.size() != b.channels.size()) return false;
  for (size_t c = 0; c < a.channels.size(); ++c)
    if (std::memcmp(a.channels[c].data(), b.channels[c].data(), a.channels[c].size() * sizeof(float)) != 0)
      return false;
  return true;
}

// NDC of a world point through glm's lookAt and off-axis frustum (OpenGL conventions, the
// frustum's bounds at the near plane n: left = -n tan(left angle), ...).
glm::dvec2 glmNdc(const CameraBasis& cam, const EyeFov& f, const glm::dvec3& p) {
  const double n = 0.1;
  const glm::dmat4 view = glm::lookAt(g(cam.position), g(cam.position) + g(cam.forward), g(cam.up));
  const glm::dmat4 proj = glm::frustum(-n * std::tan(f.left * kDeg), n * std::tan(f.right * kDeg),
                                       -n * std::tan(f.down * kDeg), n * std::tan(f.up * kDeg), n, 100.0);
  const glm::dvec4 clip = proj * view * glm::dvec4(p, 1.0);
  return {clip.x / clip.w, clip.y / clip.w};
}

TEST(Eyes, SitAtHalfTheIpdAlongTheHeadsRightVector) {
  const Vec3d pos{0.3, 1.2, -0.7}, dir{0.2, -0.9, 0.4}, up{0.1, 0.3, 0.9};
  const CameraBasis head = makeCameraBasis(pos, dir, up);
  // right = forward x (up made orthogonal to forward), written out with glm.
  const glm::dvec3 f = glm::normalize(g(dir));
  const glm::dvec3 u = glm::normalize(g(up) - f * glm::dot(g(up), f));
  const glm::dvec3 right = glm::normalize(glm::cross(f, u));
  for (double ipd : {0.064, 0.0, 1.5}) {
    const glm::dvec3 left = g(eyePosition(head, ipd, -1)), rightEye = g(eyePosition(head, ipd, +1));
    const glm::dvec3 wantL = g(pos) - right * (ipd / 2), wantR = g(pos) + right * (ipd / 2);
    EXPECT_LT(glm::length(left - wantL), 1e-6) << ipd;
    EXPECT_LT(glm::length(rightEye - wantR), 1e-6) << ipd;
    EXPECT_NEAR(glm::length(rightEye - left), ipd, 1e-6);
  }
  // The scene's stereo views use those positions with the head's axes.
  Scene s = groupScene(32, {0.3, 1.2, -0.7}, {0.1, 0.3, 0.9});
  s.stereo = StereoParams{};
  const auto views = stereoViews(s);
  for (int e = 0; e < 2; ++e) {
    const CameraBasis& c = views[e].projection.camera;
    const Vec3f want = eyePosition(s.camera, 0.064, e == 0 ? -1 : 1);
    EXPECT_EQ(c.position.x, want.x);
    EXPECT_EQ(c.position.y, want.y);
    EXPECT_EQ(c.position.z, want.z);
    EXPECT_EQ(c.forward.x, s.camera.forward.x);
    EXPECT_EQ(c.up.y, s.camera.up.y);
    EXPECT_EQ(c.right.z, s.camera.right.z);
  }
  // The left eye is on the left: a point straight ahead of the head is right of the left eye's centre.
  const Vec3d ahead{s.camera.position.x + 2.0 * s.camera.forward.x,
                    s.camera.position.y + 2.0 * s.camera.forward.y,
                    s.camera.position.z + 2.0 * s.camera.forward.z};
  const ClipVertex l = views[0].projection.toClip(ahead), r = views[1].projection.toClip(ahead);
  EXPECT_GT(l.x / l.w, 0);
  EXPECT_LT(r.x / r.w, 0);
}

TEST(Projection, FourAnglesMatchGlmsOffAxisFrustum) {
  const CameraBasis axisAligned = makeCameraBasis({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  const CameraBasis tilted = makeCameraBasis({0.2, -0.4, 1.1}, {0.3, -0.5, -0.8}, {0.1, 0.9, -0.2});
  const EyeFov fovs[] = {{45, 40, 45, 45}, {50, 44, 46, 50}, {-10, 50, 30, 5}, {30, 30, 20, 20}};
  test::Random rng(7);
  for (const CameraBasis* cam : {&axisAligned, &tilted})
    for (const EyeFov& f : fovs) {
      const Projection p = makeFovProjection(*cam, f, 97, 64);
      for (int i = 0; i < 200; ++i) {
        const float side = rng.uniform(-1.5f, 1.5f);
        const float vertical = rng.uniform(-1.5f, 1.5f);
        const float depth = rng.uniform(0.2f, 20.0f);
        const glm::dvec3 world = g(cam->position) + g(cam->right) * double(side * depth) +
                                 g(cam->up) * double(vertical * depth) + g(cam->forward) * double(depth);
        const ClipVertex c = p.toClip({world.x, world.y, world.z});
        const glm::dvec2 want = glmNdc(*cam, f, world);
        // glm's lookAt rebuilds the axes from our float forward and up: 1e-7-sized differences
        // for the tilted camera; the axis-aligned one is exact in float.
        const double tol = cam == &axisAligned ? 1e-12 : 1e-6;
        ASSERT_NEAR(c.x / c.w, want.x, tol * (1 + std::fabs(want.x))) << f.left << " " << f.right;
        ASSERT_NEAR(c.y / c.w, want.y, tol * (1 + std::fabs(want.y)));
        ASSERT_NEAR(c.w, depth, std::max(tol, 1e-15) * 10 * depth);
      }
      // Each pixel's ray lands on that pixel's centre (to 1e-5 pixel with the float axes, which
      // are orthonormal only to float precision).
      const double pixelTol = cam == &axisAligned ? 1e-9 : 1e-5;
      for (int py : {0, 17, 63})
        for (int px : {0, 40, 96}) {
          const Vec3d d = p.pixelDirection(px, py);
          const ClipVertex c = p.toClip(Vec3d{cam->position.x, cam->position.y, cam->position.z} + d * 3.0);
          EXPECT_NEAR((c.x / c.w * 0.5 + 0.5) * 97, px + 0.5, pixelTol);
          EXPECT_NEAR((0.5 - c.y / c.w * 0.5) * 64, py + 0.5, pixelTol);
        }
    }
  // The frustum's edges are the four angles (right = +x, up = +y here): the left edge of a
  // frustum whose "left" is -10 degrees lies 10 degrees to the right of the view axis.
  const Projection p = makeFovProjection(axisAligned, {-10, 50, 30, 5}, 64, 64);
  const ClipVertex left = p.toClip({std::tan(10 * kDeg), 0, -1}),
                   right = p.toClip({std::tan(50 * kDeg), 0, -1});
  const ClipVertex up = p.toClip({0, std::tan(30 * kDeg), -1}), down = p.toClip({0, -std::tan(5 * kDeg), -1});
  EXPECT_NEAR(left.x / left.w, -1.0, 1e-12);
  EXPECT_NEAR(right.x / right.w, 1.0, 1e-12);
  EXPECT_NEAR(up.y / up.w, 1.0, 1e-12);
  EXPECT_NEAR(down.y / down.w, -1.0, 1e-12);
}

TEST(Projection, SceneFieldOfViewGivesTheLeftEyeItsAnglesAndTheRightEyeTheMirror) {
  Scene s = groupScene(32);
  StereoParams st;
  st.fovLeft = EyeFov{45, 40, 45, 45};
  st.fovRight = mirrored(*st.fovLeft);
  st.width = 60, st.height = 64;
  s.stereo = st;
  const auto views = stereoViews(s);
  const glm::dvec3 p =
      g(s.camera.position) + g(s.camera.forward) * 2.0 + g(s.camera.right) * 0.3 + g(s.camera.up) * -0.2;
  const EyeFov want[2] = {{45, 40, 45, 45}, {40, 45, 45, 45}};
  for (int e = 0; e < 2; ++e) {
    EXPECT_EQ(views[e].projection.width, 60);
    EXPECT_EQ(views[e].projection.height, 64);
    const ClipVertex c = views[e].projection.toClip({p.x, p.y, p.z});
    const glm::dvec2 ndc = glmNdc(views[e].projection.camera, want[e], p);
    EXPECT_NEAR(c.x / c.w, ndc.x, 1e-6);  // glm rebuilds the float axes (see above)
    EXPECT_NEAR(c.y / c.w, ndc.y, 1e-6);
  }
}

TEST(Stereo, IpdZeroGivesEachEyeTheMonoImageBitForBit) {
  for (BillboardFacing facing : {BillboardFacing::Center, BillboardFacing::Eye})
    for (Method m : {Method::Folar, Method::Raymarch, Method::Particle}) {
      Scene s = groupScene(24);
      const ImageF mono = render(s, {monoView(s)}, m).front();
      StereoParams st;
      st.ipd = 0;
      st.width = st.height = 24;
      st.facing = facing;
      s.stereo = st;
      const auto eyes = renderStereo(s, m, samplers().frame(), 0.01, 2);
      EXPECT_TRUE(sameBits(eyes[0], mono)) << methodName(m);
      EXPECT_TRUE(sameBits(eyes[1], mono)) << methodName(m);
      // And with a real ipd the eyes differ from it (the check above can fail).
      s.stereo->ipd = 0.064;
      const auto apart = renderStereo(s, m, samplers().frame(), 0.01, 2);
      EXPECT_FALSE(sameBits(apart[0], mono)) << methodName(m);
      EXPECT_FALSE(sameBits(apart[0], apart[1])) << methodName(m);
    }
}

TEST(Stereo, AnEyeFacingItsBillboardsIsTheMonoRenderFromTheEyesPosition) {
  for (Method m : {Method::Folar, Method::Raymarch, Method::Particle}) {
    Scene s = groupScene(24);
    StereoParams st;
    st.ipd = 0.3;
    st.width = st.height = 24;
    st.facing = BillboardFacing::Eye;
    s.stereo = st;
    const auto eyes = renderStereo(s, m, samplers().frame(), 0.01, 2);
    for (int e = 0; e < 2; ++e) {
      Scene moved = s;
      moved.stereo.reset();
      moved.camera.position = eyePosition(s.camera, 0.3, e == 0 ? -1 : 1);
      EXPECT_TRUE(sameBits(eyes[e], render(moved, {monoView(moved)}, m).front()))
          << methodName(m) << " eye " << e;
    }
  }
}

// Optical-depth-weighted centroid of the R channel, in pixels.
glm::dvec2 centroid(const ImageF& img) {
  double sum = 0, sx = 0, sy = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double v = img.at(0, x, y);
      sum += v, sx += v * (x + 0.5), sy += v * (y + 0.5);
    }
  return {sx / sum, sy / sum};
}

TEST(Stereo, HeadTranslationMovesTheImageAsThePinholePredicts) {
  // A smooth (noise-free) particle 3 ahead of the head; moving the head by t along its right
  // vector moves the particle's image by -t f / (aspect z) * W / 2 pixels, f = 1 / tan 30 deg.
  // That is the centre's shift; the blob's centroid also moves outwards by a second-order
  // perspective term (the off-axis sphere's image is stretched), about theta rho^2 in angle:
  // with rho = 0.05 rad and theta <= 0.083 under 0.2% of the shift, within the tolerance below.
  Scene s;
  s.width = s.height = 96;
  s.camera = makeCameraBasis({0, 0, 3}, {0, 0, -1}, {0, 1, 0});
  s.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  s.fog.alpha = 0;
  s.particles = {Particle{{0, 0, 0}, 0.3f}};
  const glm::dvec2 before = centroid(render(s, {monoView(s)}, Method::Raymarch).front());
  EXPECT_NEAR(before.x, 48, 1e-3);
  EXPECT_NEAR(before.y, 48, 1e-3);
  const double f = 1.0 / std::tan(30 * kDeg);
  for (double t : {0.1, -0.25}) {
    StereoParams st;
    st.ipd = 2 * t;  // the right eye sits t along the head's right vector
    st.width = st.height = 96;
    s.stereo = st;
    const auto eyes = renderStereo(s, Method::Raymarch, samplers().frame(), 0.01, 2);
    const glm::dvec2 moved = centroid(eyes[1]);
    const double shift = -t * f / 3.0 * 48;
    EXPECT_NEAR(moved.x - before.x, shift, 0.002 * std::fabs(shift)) << t;
    EXPECT_NEAR(moved.y - before.y, 0, 1e-3) << t;
    const glm::dvec2 other = centroid(eyes[0]);
    EXPECT_NEAR(other.x - before.x, -shift, 0.002 * std::fabs(shift)) << t;
  }
}

// The quad's unit normal (counter-clockwise corners seen from the front).
glm::dvec3 quadNormal(const std::array<Vec3d, 4>& q) {
  return glm::normalize(glm::cross(g(q[1]) - g(q[0]), g(q[3]) - g(q[0])));
}

TEST(Billboards, CentreModeFacesTheHeadAndEyeModeFacesEachEye) {
  Scene s = groupScene(32);
  const Particle p{{0.4f, -0.3f, 0.2f}, 1.4f};
  for (BillboardFacing facing : {BillboardFacing::Center, BillboardFacing::Eye}) {
    StereoParams st;
    st.ipd = 0.5;  // large, so the two promises differ clearly
    st.width = st.height = 32;
    st.facing = facing;
    s.stereo = st;
    const auto views = stereoViews(s);
    for (int e = 0; e < 2; ++e) {
      const glm::dvec3 target = facing == BillboardFacing::Center
                                    ? g(s.camera.position)
                                    : g(eyePosition(s.camera, 0.5, e == 0 ? -1 : 1));
      const Billboard b = billboardQuad(p, views[e].facing);
      const glm::dvec3 toTarget = glm::normalize(target - g(p.center));
      EXPECT_GT(glm::dot(quadNormal(b.corners), toTarget), 1 - 1e-12) << int(facing) << " eye " << e;
      glm::dvec3 mid(0);
      for (const Vec3d& c : b.corners) mid += g(c) / 4.0;
      EXPECT_LT(glm::length(mid - g(p.center)), 1e-6);
      EXPECT_NEAR(glm::length(g(b.corners[1]) - g(b.corners[0])), 1.4, 1e-6);
      EXPECT_NEAR(glm::length(g(b.corners[3]) - g(b.corners[0])), 1.4, 1e-6);
      EXPECT_NEAR(glm::dot(g(b.right), g(b.up)), 0, 1e-12);
      // The quad's up stays on the head's side of up: billboards keep the head's roll.
      EXPECT_GT(glm::dot(g(b.up), g(s.camera.up)), 0.9);
    }
    // Centre mode: both eyes see the same quad; eye mode: two different quads.
    const auto q0 = billboardQuad(p, views[0].facing).corners, q1 = billboardQuad(p, views[1].facing).corners;
    const double apart = glm::length(g(q0[0]) - g(q1[0]));
    if (facing == BillboardFacing::Center) {
      EXPECT_EQ(apart, 0);
    } else {
      EXPECT_GT(apart, 0.05);
    }
  }
}

// A finding for VR porters: the thesis's billboard (side 2R, through the centre, facing the eye)
// spans atan(R / d) from the centre direction, the sphere's silhouette asin(R / d). From
// Group 1's distance d = 1.73 R that is 30.0 against 35.3 degrees, hidden by a 60-degree mono
// view but not by a headset's wide per-eye frustum: there FOLAR (and the classic cards) draw
// nothing where the ray-march sees fog.
TEST(Billboards, AQuadOfSide2RCutsTheSilhouetteOfANearSphere) {
  Scene s = groupScene(48);
  StereoParams st;
  st.fovLeft = kHeadsetFovLeftEye;
  st.fovRight = mirrored(kHeadsetFovLeftEye);
  st.width = st.height = 48;
  s.stereo = st;
  const auto march = renderStereo(s, Method::Raymarch, samplers().frame(), 0.01, 2);
  const auto folar = renderStereo(s, Method::Folar, samplers().frame(), 0.01, 2);
  double total = 0, missed = 0;
  int missedPixels = 0;
  for (size_t i = 0; i < march[0].channels[0].size(); ++i) {
    const float tau = march[0].channels[0][i];
    total += tau;
    if (folar[0].channels[0][i] == 0 && tau > 0) missed += tau, ++missedPixels;
  }
  EXPECT_GT(missedPixels, 20);
  EXPECT_GT(missed / total, 0.01);
  // The mono 60-degree view of the same head sees no such pixel: its edges are inside the quad.
  Scene mono = groupScene(48);
  const ImageF m = render(mono, {monoView(mono)}, Method::Raymarch).front();
  const ImageF f = render(mono, {monoView(mono)}, Method::Folar).front();
  int monoMissed = 0;
  for (size_t i = 0; i < m.channels[0].size(); ++i)
    monoMissed += f.channels[0][i] == 0 && m.channels[0][i] > 0;
  EXPECT_EQ(monoMissed, 0);
  std::printf("headset frustum: FOLAR misses %d pixels holding %.1f%% of the ray-march's optical depth\n",
              missedPixels, 100 * missed / total);
}

// The R (tau) channel of img rotated as a 90-degree head roll turns the screen: out(px, py) =
// img(W - 1 - py, px) (square images, symmetric frustum).
std::vector<float> rolledBack(const ImageF& img) {
  std::vector<float> out(img.channels[0].size());
  for (int py = 0; py < img.height; ++py)
    for (int px = 0; px < img.width; ++px)
      out[size_t(py) * img.width + px] = img.at(0, img.width - 1 - py, px);
  return out;
}

double sse(const std::vector<float>& a, const std::vector<float>& b) {
  const NormalisedSse s = normalisedSse(a, b, {});
  EXPECT_TRUE(s.defined);
  return s.value;
}

TEST(HeadRoll, ClassicFogTurnsWithTheHeadWhileTheRayMarchAndFolarStayFixedInTheWorld) {
  // One particle straight ahead; the head rolls 90 degrees about its view axis.
  Scene s;
  s.width = s.height = 40;
  s.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  s.particles = {Particle{{0, 0, 0}, 2.0f}};
  s.camera = makeCameraBasis({0, 0, 3}, {0, 0, -1}, {0, 1, 0});
  Scene rolled = s;
  rolled.camera = makeCameraBasis({0, 0, 3}, {0, 0, -1}, {1, 0, 0});  // up = the old right
  std::map<Method, std::pair<ImageF, ImageF>> img;
  for (Method m : {Method::Raymarch, Method::Folar, Method::Particle})
    img[m] = {render(s, {monoView(s)}, m).front(), render(rolled, {monoView(rolled)}, m).front()};
  const auto& [march0, march90] = img[Method::Raymarch];
  const auto& [folar0, folar90] = img[Method::Folar];
  const auto& [classic0, classic90] = img[Method::Particle];
  // Fixed in the world: the rolled image is the upright one turned with the screen.
  EXPECT_LT(sse(march90.channels[0], rolledBack(march0)), 1e-6);
  EXPECT_LT(sse(folar90.channels[0], rolledBack(folar0)), 1e-4);
  // Fixed to the head: the classic pattern stays where it was on the screen ...
  EXPECT_LT(sse(classic90.channels[0], classic0.channels[0]), 1e-6);
  // ... and so differs from the world-fixed answer: the radial profile is the same after a
  // quarter turn, the noise pattern is not (0.095 measured, against 1e-6 above).
  EXPECT_GT(sse(classic90.channels[0], rolledBack(classic0)), 0.05);
  // Hence the premise: against the ray-march of the same pose, the classic fog's error grows
  // with the roll, FOLAR's does not.
  const double classicErr0 = sse(march0.channels[0], classic0.channels[0]);
  const double classicErr90 = sse(march90.channels[0], classic90.channels[0]);
  const double folarErr0 = sse(march0.channels[0], folar0.channels[0]);
  const double folarErr90 = sse(march90.channels[0], folar90.channels[0]);
  EXPECT_GT(classicErr90, 1.3 * classicErr0) << classicErr0 << " -> " << classicErr90;
  EXPECT_NEAR(folarErr90, folarErr0, 0.01) << folarErr0 << " -> " << folarErr90;
}

TEST(Stereo, IdenticalBitsForOneTwoAndThreeThreads) {
  Scene s = groupScene(70);  // two tiles wide per eye, not a multiple of the tile size
  s.particles = {Particle{{0, 0, 0}, 2.0f}, Particle{{0.3f, 0.1f, -0.2f}, 1.2f},
                 Particle{{-0.4f, 0, 0.3f}, 0.8f}};
  StereoParams st;
  st.fovLeft = EyeFov{50, 44, 46, 50};
  st.fovRight = mirrored(*st.fovLeft);
  st.width = 70, st.height = 66;
  st.facing = BillboardFacing::Eye;
  s.stereo = st;
  for (ColoringMode mode : {ColoringMode::Raw, ColoringMode::Realistic})
    for (Method m : {Method::Folar, Method::Particle, Method::Raymarch}) {
      if (m == Method::Raymarch && mode == ColoringMode::Realistic)
        continue;  // the slowest; raw covers its path
      s.coloring = mode;
      const auto one = renderStereo(s, m, samplers().frame(), 0.02, 1);
      for (int threads : {2, 3}) {
        const auto many = renderStereo(s, m, samplers().frame(), 0.02, threads);
        EXPECT_TRUE(sameBits(one[0], many[0]) && sameBits(one[1], many[1]))
            << methodName(m) << " " << threads;
      }
    }
}

TEST(Stereo, SideBySideAndAnaglyphPutEachEyeWhereTheyPromise) {
  ImageF l(3, 2, {"R", "G"}), r(2, 2, {"R", "G"});
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) l.at(0, x, y) = 10 * y + x, l.at(1, x, y) = -1;
    for (int x = 0; x < 2; ++x) r.at(0, x, y) = 100 + 10 * y + x, r.at(1, x, y) = -2;
  }
  const ImageF both = sideBySide(l, r);
  ASSERT_EQ(both.width, 5);
  EXPECT_EQ(both.at(0, 2, 1), 12);
  EXPECT_EQ(both.at(0, 3, 1), 110);
  EXPECT_EQ(both.at(1, 4, 0), -2);
  EXPECT_THROW(sideBySide(l, ImageF(2, 3, {"R", "G"})), std::invalid_argument);
  // Anaglyph: left white / right black gives red; left black / right white gives cyan.
  std::vector<unsigned char> rgb = {255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255, 255};  // 4 x 1: L0 L1 | R0 R1
  const std::vector<unsigned char> a = anaglyphRgb(rgb, 4, 1);
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a[0], 255);
  EXPECT_EQ(a[1], 0);
  EXPECT_EQ(a[2], 0);
  EXPECT_EQ(a[3], 0);
  EXPECT_EQ(a[4], 255);
  EXPECT_EQ(a[5], 255);
}

}  // namespace
}  // namespace folar
