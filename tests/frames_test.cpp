#include "frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <stdexcept>
#include <string>

#include "test_util.h"

namespace folar {
namespace {

glm::dvec3 g(const Vec3f& v) { return {v.x, v.y, v.z}; }

TEST(CameraBasis, ThesisGroupOneUpHintOrthogonalises) {
  const CameraBasis cam = makeCameraBasis({0, 1.472, 0.910}, {0, -0.851, -0.526}, {0, -0.526, -0.851});
  // The exact answer: the unit vector of the yz-plane perpendicular to (0, -0.851, -0.526) on the
  // hint's side, (0, 0.526, -0.851) / |.| = (0, 0.52577, -0.85063). An independent implementation rounds it
  // to "about (0, 0.527, -0.850)".
  const double n = std::sqrt(0.526 * 0.526 + 0.851 * 0.851);
  EXPECT_EQ(cam.up.x, 0.0f);
  EXPECT_NEAR(cam.up.y, 0.526 / n, 1e-7);
  EXPECT_NEAR(cam.up.z, -0.851 / n, 1e-7);
  EXPECT_NEAR(cam.up.y, 0.527f, 2e-3f);
  EXPECT_NEAR(cam.up.z, -0.850f, 2e-3f);
  EXPECT_NEAR(glm::dot(g(cam.up), g(cam.forward)), 0.0, 1e-7);
}

TEST(CameraBasis, MatchesGlmLookAtBasis) {
  // glm::lookAtRH's rows are the camera's right, up and -forward: an independent construction.
  test::Random rng(12);
  for (int i = 0; i < 1000; ++i) {
    const Vec3f dir = rng.direction(), hint = rng.direction();
    const Vec3f pos = rng.vec3(-5, 5);
    const CameraBasis cam =
        makeCameraBasis({pos.x, pos.y, pos.z}, {dir.x, dir.y, dir.z}, {hint.x, hint.y, hint.z});
    const glm::dmat4 view = glm::lookAtRH(g(pos), g(pos) + g(dir), g(hint));
    const glm::dvec3 right(view[0][0], view[1][0], view[2][0]);
    const glm::dvec3 up(view[0][1], view[1][1], view[2][1]);
    const glm::dvec3 back(view[0][2], view[1][2], view[2][2]);
    EXPECT_NEAR(glm::distance(g(cam.right), right), 0.0, 1e-6);
    EXPECT_NEAR(glm::distance(g(cam.up), up), 0.0, 1e-6);
    EXPECT_NEAR(glm::distance(g(cam.forward), -back), 0.0, 1e-6);
  }
}

TEST(CameraBasis, IsRightHandedWithYUpForTheDefaultView) {
  const CameraBasis cam = makeCameraBasis({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  EXPECT_EQ(cam.right.x, 1.0f);
  EXPECT_EQ(cam.up.y, 1.0f);
  EXPECT_EQ(cam.forward.z, -1.0f);
}

void expectThrowsMentioning(const std::function<void()>& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(CameraBasis, RefusesParallelZeroAndNonFiniteVectors) {
  expectThrowsMentioning([] { makeCameraBasis({0, 0, 0}, {0, 0, -2}, {0, 0, 5}); }, "parallel");
  expectThrowsMentioning([] { makeCameraBasis({0, 0, 0}, {0, 1, 0}, {0, -1, 0}); }, "parallel");
  expectThrowsMentioning(
      [] {
        makeCameraBasis({0, 0, 0}, {0, 0, 0}, {0, 1, 0});
      },
      "camera direction is the zero vector");
  expectThrowsMentioning(
      [] {
        makeCameraBasis({0, 0, 0}, {0, 0, 1}, {0, 0, 0});
      },
      "up hint is the zero vector");
  expectThrowsMentioning([] { makeCameraBasis({NAN, 0, 0}, {0, 0, 1}, {0, 1, 0}); }, "position");
  expectThrowsMentioning([] { makeCameraBasis({0, 0, 0}, {0, INFINITY, 1}, {0, 1, 0}); }, "not finite");
}

TEST(LaserFrame, PutsTheLaserOnPlusZ) {
  test::Random rng(13);
  for (int i = 0; i < 1000; ++i) {
    const Vec3f o = rng.vec3(-3, 3), dir = rng.direction();
    const LaserFrame f = makeLaserFrame({o.x, o.y, o.z}, {dir.x, dir.y, dir.z});
    const Vec3f atOrigin = f.pointToLaser(o);
    EXPECT_NEAR(length(atOrigin), 0.0f, 1e-6f);
    const Vec3f along = f.pointToLaser(o + dir * 2.0f);
    EXPECT_NEAR(along.x, 0.0f, 2e-6f);
    EXPECT_NEAR(along.y, 0.0f, 2e-6f);
    EXPECT_NEAR(along.z, 2.0f, 2e-6f);
    // Rigid and right-handed: orthonormal rows with det +1, distances preserved.
    const glm::dmat3 r(g(f.ex), g(f.ey), g(f.ez));
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-6);
    const Vec3f p = rng.vec3(-3, 3), q = rng.vec3(-3, 3);
    EXPECT_NEAR(length(f.pointToLaser(p) - f.pointToLaser(q)), length(p - q), 1e-5f);
  }
}

TEST(LaserFrame, ThesisLaserAlongZIsATranslation) {
  const LaserFrame f = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  EXPECT_EQ(f.ex.x, 1.0f);
  EXPECT_EQ(f.ey.y, 1.0f);
  EXPECT_EQ(f.ez.z, 1.0f);
  const Vec3f p = f.pointToLaser(Vec3f{0, 0, 0});
  EXPECT_FLOAT_EQ(p.x, 0.310f);
  EXPECT_FLOAT_EQ(p.y, 0.252f);
  EXPECT_EQ(p.z, 0.0f);
  // A laser along -z is handled too (Duff et al.'s basis has no singular direction).
  const LaserFrame back = makeLaserFrame({0, 0, 0}, {0, 0, -1});
  EXPECT_NEAR(back.pointToLaser(Vec3f{0, 0, -1}).z, 1.0f, 1e-7f);
}

TEST(LaserFrame, RefusesZeroAndNonFiniteInput) {
  expectThrowsMentioning([] { makeLaserFrame({0, 0, 0}, {0, 0, 0}); }, "laser direction is the zero vector");
  expectThrowsMentioning([] { makeLaserFrame({0, NAN, 0}, {0, 0, 1}); }, "laser origin");
}

}  // namespace
}  // namespace folar
