// An eye that walks into the fog (docs/method.md section 7.10): from outside Group 1's particle to
// its centre, FOLAR and the classic fog render a non-empty frame at every step, FOLAR's optical
// depth follows the ray-march's (the reference, which marches from the eye whatever its place)
// and is continuous where the eye crosses the particle's surface, where the quad changes from the
// billboard to the enclosing quad at the near plane; the plus variant's light follows the
// ray-march's closer than the thesis variant's along the same walk.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "image_compare.h"
#include "pipeline.h"
#include "raymarch.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

const test::TestTables& tables() {
  static const test::TestTables t = test::buildTestTables(48, 32);
  return t;
}

double meanOf(const std::vector<float>& v) {
  double s = 0;
  for (float x : v) s += x;
  return s / double(v.size());
}

struct Frame {
  double distance, folarTau, classicTau, marchTau, sseTau, relativeRmseTau;
  bool finite;
};

// The three methods from an eye at `distance` from the centre along Group 1's view line.
Frame renderAt(double distance) {
  const RaymapSampler raymap(tables().raymap);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  Scene s = test::group1Scene(32);
  const Vec3d view = normalize(Vec3d{0, -0.851, -0.526});
  s.camera = makeCameraBasis(view * -distance, view, {0, -0.526, -0.851});
  const ImageF folar = renderFolar(s, {&raymap, &lsm, &ilsm}, 2);
  const ImageF classic = renderParticleViews(s, {monoView(s)}, lsm, 2).front();
  const ImageF march = renderRaymarch(s, lsm, RaymarchSettings{}, 2);
  bool finite = true;
  for (const ImageF* img : {&folar, &classic})
    for (size_t i = 0; i < img->channels[0].size(); ++i)
      finite = finite && std::isfinite(img->channels[0][i]) && std::isfinite(img->channels[1][i]) &&
               img->channels[1][i] >= 0;
  const Comparison c = compareImages(march, folar, {"R"}, 1e30);
  return {distance,
          meanOf(folar.channels[0]),
          meanOf(classic.channels[0]),
          meanOf(march.channels[0]),
          c.channels[0].sse.defined ? c.channels[0].sse.value : 0.0,
          c.channels[0].rmse / meanOf(march.channels[0]),
          finite};
}

TEST(EyeInsideTheFog, EveryFrameOfAWalkToTheCentreShowsFogThatFollowsTheRayMarch) {
  // R = 1: the eye crosses the surface between 1.02 and 0.98.
  const double path[] = {1.73, 1.4, 1.15, 1.02, 0.98, 0.85, 0.6, 0.35, 0.1, 0.0};
  std::vector<Frame> frames;
  for (double d : path) frames.push_back(renderAt(d));
  for (const Frame& f : frames) {
    std::printf(
        "[ walk ] eye at %.2f: mean tau FOLAR %.4f classic %.4f ray-march %.4f; FOLAR: SSE tau %.4f, RMSE / "
        "mean %.4f\n",
        f.distance, f.folarTau, f.classicTau, f.marchTau, f.sseTau, f.relativeRmseTau);
    EXPECT_TRUE(f.finite) << f.distance;
    EXPECT_GT(f.folarTau, 0.05 * f.marchTau) << "FOLAR's frame is empty with the eye at " << f.distance;
    EXPECT_GT(f.classicTau, 0.05 * f.marchTau) << "the classic frame is empty with the eye at " << f.distance;
    // FOLAR follows the reference's optical depth: within 7% on average and 20% per pixel (RMSE over
    // the mean). The normalised SSE is not asked for inside: near the centre every ray sees half a
    // chord and the image is nearly flat, so the SSE measures only the noise pattern, which FOLAR's
    // full-chord tables cannot split at the eye (0.01 outside, up to 2.8 at the centre).
    EXPECT_NEAR(f.folarTau / f.marchTau, 1.0, 0.07) << f.distance;
    EXPECT_LT(f.relativeRmseTau, 0.2) << f.distance;
    if (f.distance > 1) {
      EXPECT_LT(f.sseTau, 0.15) << f.distance;
    }
  }
  // Continuity across the surface: FOLAR's change is no larger than the reference's plus 5%.
  const Frame &out = frames[3], &in = frames[4];
  EXPECT_LE(std::fabs(in.folarTau - out.folarTau),
            std::fabs(in.marchTau - out.marchTau) + 0.05 * out.marchTau);
  // The classic fog's frames are continuous too: its change across the surface is below half its mean.
  EXPECT_LT(std::fabs(in.classicTau - out.classicTau), 0.5 * out.classicTau);
}

// The plus variant (docs/method.md section 8) on the same walk: every frame finite and lit, its
// tau the thesis variant's, and its L closer to the ray-march's (step 0.0002: coarser steps miss
// the beam core at some pixel) than the thesis variant's, outside the particle and inside it.
TEST(EyeInsideTheFog, ThePlusVariantLightsEveryFrameOfTheWalkAndFollowsTheRayMarchsLight) {
  const RaymapSampler raymap(tables().raymap);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  // The eye exactly at the centre is left out: it lies on the laser's z = 0 plane looking to z < 0,
  // so both variants' lit ranges are empty and the march's L is one sample at its eye.
  for (const double distance : {1.73, 1.15, 1.02, 0.98, 0.6, 0.1, 0.01}) {
    Scene s = test::group1Scene(32);
    const Vec3d view = normalize(Vec3d{0, -0.851, -0.526});
    s.camera = makeCameraBasis(view * -distance, view, {0, -0.526, -0.851});
    const ImageF thesis = renderFolar(s, {&raymap, &lsm, &ilsm}, 2);
    s.folar.variant = FolarVariant::Plus;
    const ImageF plus = renderFolar(s, {&raymap, &lsm, &ilsm}, 2);
    RaymarchSettings rs;
    rs.step = 0.0002;
    const ImageF march = renderRaymarch(s, lsm, rs, 2);
    double lit = 0, worstTau = 0;
    for (size_t i = 0; i < plus.channels[0].size(); ++i) {
      ASSERT_TRUE(std::isfinite(plus.channels[0][i]) && std::isfinite(plus.channels[1][i]) &&
                  plus.channels[1][i] >= 0)
          << distance;
      lit += plus.channels[1][i] > 0;
      worstTau = std::max(worstTau, double(std::fabs(plus.channels[0][i] - thesis.channels[0][i])) /
                                        std::max(1e-30, double(thesis.channels[0][i])));
    }
    const double ssePlus = compareImages(march, plus, {"G"}, 1e30).channels[0].sse.value;
    const double sseThesis = compareImages(march, thesis, {"G"}, 1e30).channels[0].sse.value;
    std::printf(
        "[ walk ] eye at %.2f: SSE(L) against the ray-march: plus %.4f, thesis %.4f; mean L plus / march "
        "%.3f\n",
        distance, ssePlus, sseThesis, meanOf(plus.channels[1]) / meanOf(march.channels[1]));
    EXPECT_GT(lit, 0.25 * plus.channels[0].size()) << distance;
    EXPECT_LT(worstTau, 1e-6) << distance;
    EXPECT_LT(ssePlus, sseThesis) << distance;
    EXPECT_LT(ssePlus, 0.03) << distance;
  }
}

}  // namespace
}  // namespace folar
