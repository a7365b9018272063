#include "image_compare.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;

ImageF pattern(int w, int h, float scale, float offset) {
  ImageF img(w, h, {"R", "G", "B", "A"});
  test::Random rng(3);
  for (size_t i = 0; i < img.channels[0].size(); ++i) {
    const float v = rng.uniform(0, 1);
    img.channels[0][i] = scale * v + offset;
    img.channels[1][i] = i % 7 ? 0.5f + v : 0.0f;  // L, zero at some pixels
    img.channels[2][i] = img.channels[1][i] > 0 ? std::log(img.channels[1][i]) : -INFINITY;
    img.channels[3][i] = 1;
  }
  return img;
}

TEST(NormalisedSse, KnownAnswers) {
  const ImageF a = pattern(32, 16, 1, 0);
  EXPECT_NEAR(normalisedSse(a.channels[0], a.channels[0], {}).value, 0.0, 1e-12);
  const ImageF affine = pattern(32, 16, 3.5f, 2.0f);
  EXPECT_NEAR(normalisedSse(a.channels[0], affine.channels[0], {}).value, 0.0, 1e-10);
  const ImageF negative = pattern(32, 16, -1, 0);
  EXPECT_NEAR(normalisedSse(a.channels[0], negative.channels[0], {}).value, 4.0, 1e-10);
  // SSE = 2 - 2 corr: against an unrelated pattern, close to 2.
  ImageF other = a;
  test::Random rng(99);
  for (float& v : other.channels[0]) v = rng.unit();
  EXPECT_NEAR(normalisedSse(a.channels[0], other.channels[0], {}).value, 2.0, 0.2);
  // A constant channel has no SSE.
  const NormalisedSse constant = normalisedSse(a.channels[3], a.channels[3], {});
  EXPECT_FALSE(constant.defined);
}

TEST(CompareImages, LnLIsComparedWhereBothLArePositiveAndMinusInfinityThereIsAllowed) {
  const ImageF a = pattern(32, 16, 1, 0);
  const Comparison c = compareImages(a, a, {"R", "G", "B"}, 1e-6);
  EXPECT_EQ(c.nonFinite, 0);
  const ChannelComparison& b = c.channels[2];
  int64_t positive = 0;
  for (float l : a.channels[1]) positive += l > 0;
  EXPECT_EQ(b.sse.count, positive);
  EXPECT_EQ(b.compared, positive);
  EXPECT_EQ(b.maxAbs, 0.0);
  EXPECT_NEAR(b.ssim, 1.0, 1e-12);
  EXPECT_EQ(c.channels[0].psnr, INFINITY);
}

TEST(CompareImages, NonFiniteValuesAreCountedAndSizesMustMatch) {
  ImageF a = pattern(32, 16, 1, 0), b = a;
  b.channels[0][40] = NAN;
  const Comparison c = compareImages(a, b, {"R"}, 1e-6);
  EXPECT_EQ(c.nonFinite, 1);
  EXPECT_NE(c.firstNonFinite.find("pixel (8, 1)"), std::string::npos) << c.firstNonFinite;
  EXPECT_THROW(compareImages(a, pattern(16, 16, 1, 0), {"R"}, 1e-6), std::invalid_argument);
  EXPECT_THROW(compareImages(a, a, {"Z"}, 1e-6), std::invalid_argument);
}

int runCompare(const std::string& args) {
  const std::string cmd = std::string(FOLAR_EXE) + " compare " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WEXITSTATUS(status);
}

TEST(CompareCli, ExitCodesForEveryOutcome) {
  const fs::path dir = test::freshDir("compare");
  const ImageF a = pattern(32, 16, 1, 0);
  auto save = [&](const std::string& name, const ImageF& img) {
    const std::string p = (dir / name).string();
    writeExr(p, img);
    return p;
  };
  const std::string pa = save("a.exr", a);
  ImageF slightly = a;
  slightly.channels[0][5] += 0.01f;  // one pixel in 512 differs
  ImageF nan = a;
  nan.channels[1][7] = NAN;
  ImageF fewer(32, 16, {"R", "G"});
  const std::string ps = save("slight.exr", slightly), pn = save("nan.exr", nan),
                    pf = save("fewer.exr", fewer), psmall = save("small.exr", pattern(16, 16, 1, 0));
  EXPECT_EQ(runCompare(pa + " " + pa), 0);
  EXPECT_EQ(runCompare(pa + " " + ps + " --failpercent 1"), 1);  // over the threshold, within the percent
  EXPECT_EQ(runCompare(pa + " " + ps), 2);                       // over the threshold, no percent allowed
  EXPECT_EQ(runCompare(pa + " " + ps + " --failpercent 1 --hardfail 0.001"), 2);
  EXPECT_EQ(runCompare(pa + " " + pn + " --failpercent 100 --fail 1e9"), 2);  // non-finite never passes
  EXPECT_EQ(runCompare(pa + " " + psmall), 3);
  EXPECT_EQ(runCompare(pa + " " + pf), 3);
  EXPECT_EQ(runCompare(pa + " " + pa + " --channels R,Q"), 3);
  EXPECT_EQ(runCompare(pa + " " + (dir / "missing.exr").string()), 4);
  EXPECT_EQ(runCompare(pa + " " + ps + " --failpercent 1 --diff " + (dir / "d.exr").string() + " --heatmap " +
                       (dir / "h.png").string()),
            1);
  EXPECT_TRUE(fs::exists(dir / "d.exr"));
  EXPECT_TRUE(fs::exists(dir / "h.png"));
  const ImageF d = readExr((dir / "d.exr").string());
  EXPECT_NEAR(
      d.channels[std::find(d.channelNames.begin(), d.channelNames.end(), "R") - d.channelNames.begin()][5],
      0.01f, 1e-6f);
  fs::remove_all(dir);
}

// The tiers count a pixel as failing only past both the absolute and the relative threshold, allow
// failPercent of the pixels (or allowFailures), and hardfail overrides the percent; warnings are the
// same with their own thresholds; the verdict is the worst channel's.
TEST(Tolerance, TiersFollowIdiffsRules) {
  ImageF a = pattern(20, 10, 1, 0), b = a;                     // 200 pixels
  for (int i = 0; i < 6; ++i) b.channels[0][i * 17] += 0.01f;  // 3% of R moved by 0.01
  Tolerance t;
  t.all.fail = 0.004;
  t.all.warn = 0.004;
  EXPECT_EQ(judge(a, b, {"R"}, t).verdict, Verdict::Failure);  // no percent allowed
  t.failPercent = 10;
  EXPECT_EQ(judge(a, b, {"R"}, t).verdict, Verdict::Warning);  // within the failures, over the warnings
  t.warnPercent = 3;
  EXPECT_EQ(judge(a, b, {"R"}, t).verdict,
            Verdict::Pass);  // idiff -fail 0.004 -failpercent 10 -warn 0.004 -warnpercent 3
  t.all.hardFail = 0.005;
  EXPECT_EQ(judge(a, b, {"R"}, t).verdict, Verdict::Failure);
  t.allowFailures = 6;
  EXPECT_EQ(judge(a, b, {"R"}, t).verdict, Verdict::Pass);  // six may fail by any amount
  // Relative: 0.01 on values around 0.5 is a 2% change.
  Tolerance r;
  r.all.fail = r.all.warn = 1e-6;
  r.all.failRelative = r.all.warnRelative = 0.5;
  EXPECT_EQ(judge(a, b, {"R"}, r).verdict, Verdict::Pass);
  // Per channel: G's own threshold, R's the default.
  ImageF c = a;
  for (float& v : c.channels[1]) v *= 1.001f;
  Tolerance p;
  p.byChannel.push_back({"G", ChannelThresholds{0.01, 0, 0.01, 0}});
  const ToleranceResult pr = judge(a, c, {"R", "G"}, p);
  EXPECT_EQ(pr.channels[0].verdict, Verdict::Pass);
  EXPECT_EQ(pr.channels[1].verdict, Verdict::Pass);
  EXPECT_EQ(judge(a, c, {"R", "G"}, Tolerance{}).verdict, Verdict::Failure);
}

// A NaN is named in its own channel, and ln L's -inf is allowed only where L is 0.
TEST(Tolerance, NonFiniteValuesFailInTheirOwnChannel) {
  const ImageF a = pattern(16, 8, 1, 0);
  ImageF b = a;
  b.channels[1][9] = NAN;  // G
  const ToleranceResult r = judge(a, b, {"R", "G", "B"}, Tolerance{});
  EXPECT_EQ(r.channels[1].verdict, Verdict::Failure);
  EXPECT_EQ(r.channels[1].nonFinite, 1);
  EXPECT_NE(r.channels[1].firstNonFinite.find("second image, pixel (9, 0): nan"), std::string::npos)
      << r.channels[1].firstNonFinite;
  EXPECT_EQ(r.channels[0].nonFinite, 0);
  EXPECT_EQ(judge(a, a, {"B"}, Tolerance{}).verdict, Verdict::Pass);  // -inf where L = 0, in both
}

// The CLI's tiers, idiff's names and exit codes, per-channel items, and --json.
TEST(CompareCli, IdiffTiersPerChannelThresholdsAndJson) {
  const fs::path dir = test::freshDir("compare_tiers");
  const ImageF a = pattern(20, 10, 1, 0);
  ImageF b = a;
  for (int i = 0; i < 6; ++i) b.channels[0][i * 17] += 0.01f;
  const std::string pa = (dir / "a.exr").string(), pb = (dir / "b.exr").string();
  writeExr(pa, a);
  writeExr(pb, b);
  const std::string both = pa + " " + pb;
  EXPECT_EQ(runCompare(both + " --fail 0.004 --failpercent 10 --hardfail 0.25"), 1);
  EXPECT_EQ(runCompare(both + " --fail 0.004 --failpercent 10 --hardfail 0.25 --warn 0.004 --warnpercent 3"),
            0);
  EXPECT_EQ(runCompare(both + " --fail 0.004 --fail R=0.02 --warn R=0.02"), 0);  // R's own threshold
  EXPECT_EQ(runCompare(both + " --failrelative 0.5 --warnrelative 0.5"), 0);
  EXPECT_EQ(runCompare(both + " --allowfailures 6"), 0);
  EXPECT_NE(runCompare(both + " --hardfail nan"), 0);
  EXPECT_NE(runCompare(both + " --fail G=abc"), 0);
  const test::CommandResult j =
      test::runCommand(std::string(FOLAR_EXE) + " compare " + both + " --json --fail 0.004");
  EXPECT_EQ(j.exitCode, 2);
  EXPECT_NE(j.output.find("\"result\": \"FAILURE\""), std::string::npos) << j.output;
  EXPECT_NE(j.output.find("\"failing\": 6"), std::string::npos) << j.output;
  ImageF n = a;
  n.channels[1][9] = NAN;
  writeExr(pb, n);
  const test::CommandResult m = test::runCommand(std::string(FOLAR_EXE) + " compare " + both);
  EXPECT_EQ(m.exitCode, 2);
  EXPECT_NE(
      m.output.find("G: 1 value(s) not allowed to be non-finite (first: second image, pixel (9, 0): nan)"),
      std::string::npos)
      << m.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
