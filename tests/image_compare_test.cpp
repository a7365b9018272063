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
  const std::string ps = save("slight.exr", slightly), pn = save("nan.exr", nan), pf = save("fewer.exr", fewer),
                    psmall = save("small.exr", pattern(16, 16, 1, 0));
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
  EXPECT_NEAR(d.channels[std::find(d.channelNames.begin(), d.channelNames.end(), "R") - d.channelNames.begin()][5], 0.01f, 1e-6f);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
