#include "cg.h"

#include <gtest/gtest.h>

#include <cmath>

#include "elementary.h"
#include "test_util.h"

namespace folar {
namespace {

TEST(Cg, ClampIsMaxOfLowAndMinOfHighAndX) {
  EXPECT_EQ(cg::clamp(0.5f, 0.0f, 1.0f), 0.5f);
  EXPECT_EQ(cg::clamp(-3.0f, 0.0f, 1.0f), 0.0f);
  EXPECT_EQ(cg::clamp(7.0f, 0.0f, 1.0f), 1.0f);
  // Swapped bounds: max(a, min(b, x)) returns a whatever x is (the reading eq. 33 depends on).
  EXPECT_EQ(cg::clamp(5.0f, 3.0f, 1.0f), 3.0f);
  EXPECT_EQ(cg::clamp(-5.0f, 3.0f, 1.0f), 3.0f);
  EXPECT_EQ(cg::clamp(2.0f, 3.0f, 1.0f), 3.0f);
}

TEST(Cg, SaturateClampsToUnitInterval) {
  EXPECT_EQ(cg::saturate(-0.25f), 0.0f);
  EXPECT_EQ(cg::saturate(0.25f), 0.25f);
  EXPECT_EQ(cg::saturate(1.25f), 1.0f);
}

TEST(Cg, MinMaxReturnTheNumberWhenOneOperandIsNaN) {
  EXPECT_EQ(cg::min(NAN, 2.0f), 2.0f);
  EXPECT_EQ(cg::min(2.0f, NAN), 2.0f);
  EXPECT_EQ(cg::max(NAN, 2.0f), 2.0f);
  EXPECT_EQ(cg::max(2.0f, NAN), 2.0f);
  // So clamp(NaN, a, b) = max(a, min(b, NaN)) = max(a, b): saturate(NaN) is 1 (HLSL's is 0).
  EXPECT_EQ(cg::saturate(NAN), 1.0f);
}

TEST(Cg, LerpIsExactAtZeroAndOneWhereTheDifferenceFormIsNot) {
  test::Random rng(7);
  int differenceFormMisses = 0;
  for (int i = 0; i < 100000; ++i) {
    const float magnitude =
        rng.uniform(-1e6f, 1e6f);  // one draw per declarator: operand order is unspecified
    const float a = magnitude * rng.unit(), b = rng.uniform(-1.0f, 1.0f);
    ASSERT_EQ(cg::lerp(a, b, 0.0f), a);
    ASSERT_EQ(cg::lerp(a, b, 1.0f), b);
    if (a + 1.0f * (b - a) != b) ++differenceFormMisses;
  }
  // The other reading of lerp, a + f (b - a), is not exact at f = 1: this test tells them apart.
  EXPECT_GT(differenceFormMisses, 1000);
}

TEST(Cg, LerpInterpolatesLinearly) {
  EXPECT_EQ(cg::lerp(2.0f, 4.0f, 0.5f), 3.0f);
  EXPECT_EQ(cg::lerp(2.0f, 4.0f, 0.25f), 2.5f);
}

TEST(Cg, StepIsOneWhereXReachesTheEdge) {
  EXPECT_EQ(cg::step(1.0f, 1.0f), 1.0f);
  EXPECT_EQ(cg::step(1.0f, 0.999f), 0.0f);
  EXPECT_EQ(cg::step(0.0f, -0.0f), 1.0f);
}

TEST(Cg, Atan2TakesYFirst) {
  // atan2(y, x) is the angle of the point (x, y): (0, 1) is straight up.
  const double pi = 3.14159265358979323846;
  EXPECT_EQ(atan2Lane(1.0f, 0.0f), static_cast<float>(pi / 2));
  EXPECT_EQ(atan2Lane(0.0f, 1.0f), 0.0f);
  EXPECT_EQ(atan2Lane(0.0f, -1.0f), static_cast<float>(pi));
  EXPECT_NEAR(atan2Lane(1.0f, -1.0f), static_cast<float>(3 * pi / 4), 3e-7f);
  EXPECT_NEAR(atan2Lane(-1.0f, -1.0f), static_cast<float>(-3 * pi / 4), 3e-7f);
  EXPECT_NEAR(atan2Lane(2.0f, 1.0f), static_cast<float>(std::atan2(2.0, 1.0)), 2e-7f);
}

}  // namespace
}  // namespace folar
