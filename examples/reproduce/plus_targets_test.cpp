// Issue 16's targets (plus_targets.h) on given numbers: numbers that meet every target, numbers
// that miss one by a little, undefined measures, and words that follow the numbers.
#include "plus_targets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace folar::study {
namespace {

// Groups 1 and 3 halved and better, Group 2 a little lower, the map halved.
PlusMeasurements passing() {
  PlusMeasurements m;
  const double thesisL[3] = {0.40, 0.30, 1.20}, plusL[3] = {0.10, 0.29, 0.50};
  const double thesisLn[3] = {0.60, 0.20, 0.90}, plusLn[3] = {0.30, 0.20, 0.20};
  for (int g = 0; g < 3; ++g)
    m.thesisL[g] = thesisL[g], m.plusL[g] = plusL[g], m.thesisLnL[g] = thesisLn[g], m.plusLnL[g] = plusLn[g];
  m.thesisMapMedianL = 0.8, m.plusMapMedianL = 0.2, m.thesisMapP90L = 1.6, m.plusMapP90L = 0.8;
  return m;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PlusTargets, TheEightTargetsWithTheirBounds) {
  const std::vector<Target> t = plusTargets(passing());
  ASSERT_EQ(t.size(), 8u);
  const char* measures[] = {"Group 1 SSE(L)",
                            "Group 1 SSE(ln L)",
                            "Group 2 SSE(L)",
                            "Group 2 SSE(ln L)",
                            "Group 3 SSE(L)",
                            "Group 3 SSE(ln L)",
                            "failure map median SSE(L)",
                            "failure map 90th-percentile SSE(L)"};
  const double bounds[] = {0.5, 0.5, 1, 1, 0.5, 0.5, 0.5, 0.5};
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t[k].measure, measures[k]);
    EXPECT_EQ(t[k].bound, bounds[k]) << t[k].measure;
  }
  EXPECT_EQ(t[0].thesis, 0.40);
  EXPECT_EQ(t[0].plus, 0.10);
  EXPECT_EQ(t[7].thesis, 1.6);
  EXPECT_EQ(t[7].plus, 0.8);
}

TEST(PlusTargets, NumbersThatMeetEveryTarget) {
  const std::vector<Target> t = plusTargets(passing());
  for (const Target& x : t) EXPECT_TRUE(targetMet(x)) << x.measure;
  EXPECT_TRUE(allTargetsMet(t));
  const std::string v = plusVerdict(t);
  EXPECT_NE(v.find("targets are met**"), std::string::npos) << v;
  EXPECT_EQ(v.find("not met"), std::string::npos) << v;
  EXPECT_NE(v.find("criterion: all 8 targets met"), std::string::npos) << v;
  EXPECT_NE(v.find("measured: 8 of 8 met"), std::string::npos) << v;
  // The smallest and largest ratio: Group 3 SSE(ln L) 0.2 / 0.9, Group 2 SSE(ln L) 0.2 / 0.2.
  EXPECT_NE(v.find("from 0.222 to 1)"), std::string::npos) << v;
  EXPECT_EQ(v.find("missed"), std::string::npos) << v;
}

TEST(PlusTargets, ExactlyHalfAndExactlyEqualMeet) {
  EXPECT_TRUE(targetMet({"x", 0.5, 0.25, 0.5}));
  EXPECT_TRUE(targetMet({"x", 0.5, 0.5, 1}));
  EXPECT_TRUE(targetMet({"x", 0, 0, 0.5}));
  EXPECT_FALSE(targetMet({"x", 0.5, std::nextafter(0.25, 1.0), 0.5}));
  EXPECT_FALSE(targetMet({"x", 0.5, std::nextafter(0.5, 1.0), 1}));
}

TEST(PlusTargets, NumbersThatMissOneTarget) {
  PlusMeasurements m = passing();
  m.plusL[2] = 0.61;  // Group 3 SSE(L): 0.61 of 1.20 is more than half, though lower
  std::vector<Target> t = plusTargets(m);
  EXPECT_FALSE(targetMet(t[4]));
  EXPECT_STREQ(comparedWord(t[4].thesis, t[4].plus), "lower");
  EXPECT_FALSE(allTargetsMet(t));
  std::string v = plusVerdict(t);
  EXPECT_NE(v.find("targets are not met**"), std::string::npos) << v;
  EXPECT_NE(v.find("measured: 7 of 8 met"), std::string::npos) << v;
  EXPECT_NE(
      v.find("missed: Group 3 SSE(L) (plus 0.61, thesis 1.2, 0.508 times; criterion: at most half the thesis "
             "variant's)"),
      std::string::npos)
      << v;
  EXPECT_EQ(count(v, "Group 3 SSE(L)"), 1u) << v;
  // Group 2 worse: the "no worse" target fails.
  m = passing();
  m.plusLnL[1] = 0.21;
  t = plusTargets(m);
  EXPECT_FALSE(targetMet(t[3]));
  EXPECT_STREQ(comparedWord(t[3].thesis, t[3].plus), "higher");
  v = plusVerdict(t);
  EXPECT_NE(v.find("missed: Group 2 SSE(ln L) (plus 0.21, thesis 0.2, 1.05 times; criterion: no higher than "
                   "the thesis "
                   "variant's)"),
            std::string::npos)
      << v;
  // The map's 90th percentile not halved.
  m = passing();
  m.plusMapP90L = 0.81;
  v = plusVerdict(plusTargets(m));
  EXPECT_NE(v.find("targets are not met**"), std::string::npos) << v;
  EXPECT_NE(v.find("missed: failure map 90th-percentile SSE(L)"), std::string::npos) << v;
}

// A missed target says whether the reference resolves the order: |sqrt(plus) - sqrt(thesis)|
// against twice the root of the reference's own error.
TEST(PlusTargets, AMissedTargetSaysWhetherTheReferenceResolvesTheOrder) {
  PlusMeasurements m = passing();
  m.plusL[1] = 0.0072, m.thesisL[1] = 0.0048;  // Group 2 SSE(L) higher with plus
  m.referenceL[1] = 0.0145;                    // 2 sqrt(e) = 0.24 > |0.0849 - 0.0693|
  std::vector<Target> t = plusTargets(m);
  EXPECT_FALSE(targetMet(t[2]));
  EXPECT_EQ(t[2].referenceError, 0.0145);
  EXPECT_EQ(resolution(t[2]), "not resolved");
  std::string v = plusVerdict(t);
  EXPECT_NE(
      v.find("Group 2 SSE(L) (plus 0.0072, thesis 0.0048, 1.5 times; criterion: no higher than the thesis "
             "variant's), not resolved by the reference: |sqrt(plus) - sqrt(thesis)| 0.01557"),
      std::string::npos)
      << v;
  m.referenceL[1] = 1e-6;  // 2 sqrt(e) = 0.002 < 0.0156
  t = plusTargets(m);
  EXPECT_EQ(resolution(t[2]), "resolved");
  EXPECT_NE(plusVerdict(t).find("), resolved by the reference"), std::string::npos) << plusVerdict(t);
  // No reference error: no claim either way; the map's targets never carry one.
  m.referenceL[1] = NAN;
  t = plusTargets(m);
  EXPECT_EQ(resolution(t[2]), "");
  EXPECT_EQ(plusVerdict(t).find("by the reference"), std::string::npos);
  EXPECT_TRUE(std::isnan(t[6].referenceError));
}

TEST(PlusTargets, AnUndefinedMeasureIsNotMet) {
  PlusMeasurements m = passing();
  m.plusLnL[0] = NAN;  // e.g. no pixel with L > 0 in both images
  const std::vector<Target> t = plusTargets(m);
  EXPECT_FALSE(targetMet(t[1]));
  EXPECT_TRUE(std::isnan(targetRatio(t[1])));
  EXPECT_STREQ(comparedWord(t[1].thesis, t[1].plus), "undefined");
  const std::string v = plusVerdict(t);
  EXPECT_NE(v.find("targets are not met**"), std::string::npos) << v;
  EXPECT_NE(v.find("Group 1 SSE(ln L) (plus undefined, thesis 0.6, ratio undefined"), std::string::npos) << v;
  // Nothing measured: nothing met, and the verdict says so.
  const std::string none = plusVerdict(plusTargets(PlusMeasurements{}));
  EXPECT_NE(none.find("targets are not met**"), std::string::npos) << none;
  EXPECT_NE(none.find("measured: 0 of 8 met)"), std::string::npos) << none;
  EXPECT_FALSE(allTargetsMet({}));
}

TEST(PlusTargets, WordsFollowTheNumbers) {
  EXPECT_STREQ(comparedWord(1.0, 0.5), "lower");
  EXPECT_STREQ(comparedWord(0.5, 1.0), "higher");
  EXPECT_STREQ(comparedWord(0.5, 0.5), "equal");
  EXPECT_STREQ(comparedWord(INFINITY, 0.5), "undefined");
  EXPECT_EQ(criterionWords(0.5), "at most half the thesis variant's");
  EXPECT_EQ(criterionWords(1), "no higher than the thesis variant's");
  EXPECT_EQ(criterionWords(0.25), "at most 0.25 times the thesis variant's");
  EXPECT_EQ(targetRatio({"x", 0.4, 0.1, 0.5}), 0.25);
  EXPECT_EQ(targetRatio({"x", 0, 0, 0.5}), 1.0);
  EXPECT_EQ(targetRatio({"x", 0, 0.1, 0.5}), INFINITY);
  EXPECT_FALSE(targetMet({"x", 0, 0.1, 1}));
}

}  // namespace
}  // namespace folar::study
