// Image comparison (folar compare), in the spirit of OpenImageIO's idiff, with the thesis's
// normalised SSE (docs/method.md section 6, eqs. 47-48).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "image_io.h"

namespace folar {

// docs/method.md section 6: I' = (I - mean) / sqrt(sum (I - mean)^2), SSE = sum (I'_a - I'_b)^2 = 2 - 2 corr,
// in [0, 4], over the pixels where mask is 1 (all if mask is empty). defined = false for a constant channel
// (no SSE exists), never NaN.
struct NormalisedSse {
  bool defined;
  double value;
  int64_t count;
};
NormalisedSse normalisedSse(const std::vector<float>& a, const std::vector<float>& b,
                            const std::vector<uint8_t>& mask);

// Mean SSIM over non-overlapping 8 x 8 blocks (constants (0.01 D)^2, (0.03 D)^2, D = a's
// dynamic range over the mask), using only masked pixels; 1 for identical images.
double blockSsim(const std::vector<float>& a, const std::vector<float>& b, const std::vector<uint8_t>& mask,
                 int width, int height);

struct ChannelComparison {
  std::string name;
  NormalisedSse sse;
  int64_t compared = 0;  // pixels compared (finite in both; for ln L, both L > 0)
  double rmse = 0, psnr = 0, meanAbs = 0, maxAbs = 0, meanRelative = 0, ssim = 1;
  int maxX = 0, maxY = 0;
  int64_t overThreshold = 0;
};

struct Comparison {
  std::vector<ChannelComparison> channels;
  int64_t nonFinite = 0;       // non-finite values not allowed by the format (a hard failure)
  std::string firstNonFinite;  // where, for the message
};

// Compares the named channels of a (reference) and b. Both must have the same size and hold the
// channels (throws std::invalid_argument otherwise). The raw images' B channel (ln L) may be -inf
// where the same image's G (L) is 0, as the format says; it is compared where both L > 0. Any
// other non-finite value is counted in nonFinite.
Comparison compareImages(const ImageF& a, const ImageF& b, const std::vector<std::string>& channels,
                         double threshold);

// Pass, warn and fail tiers in the manner of OpenImageIO's idiff, per channel (tau and L have
// different scales). A pixel's channel "fails" when its difference d = |a - b| exceeds `fail` and
// its relative difference d / max(|a|, |b|) exceeds `failRelative` (0: no relative condition);
// likewise "warns" with `warn` and `warnRelative`. A channel fails when more pixels fail than
// max(allowFailures, failPercent% of the pixels), or when more than allowFailures pixels differ by
// more than `hardFail`; it warns under the same rules with the warn thresholds. A value that the
// format does not allow to be non-finite (anything but ln L's -inf where L = 0) fails, always.
struct ChannelThresholds {
  double fail = 1e-6, failRelative = 0, warn = 1e-6, warnRelative = 0;
  double hardFail = INFINITY, hardWarn = INFINITY;
};
struct Tolerance {
  ChannelThresholds all;                                             // every channel's, unless
  std::vector<std::pair<std::string, ChannelThresholds>> byChannel;  // a channel's own
  double failPercent = 0, warnPercent = 0;
  int64_t allowFailures = 0;
  const ChannelThresholds& of(const std::string& channel) const;
};

enum class Verdict { Pass = 0, Warning = 1, Failure = 2 };
const char* verdictName(Verdict v);  // "PASS", "WARNING", "FAILURE"

struct ChannelVerdict {
  std::string name;
  int64_t failing = 0, warning = 0, overHardFail = 0, overHardWarn = 0;
  int64_t nonFinite = 0;       // values the format does not allow, in either image
  std::string firstNonFinite;  // "first image, pixel (x, y): nan", for the message
  double maxError = 0;
  int maxX = 0, maxY = 0;
  Verdict verdict = Verdict::Pass;
};
struct ToleranceResult {
  std::vector<ChannelVerdict> channels;
  int64_t pixels = 0;
  Verdict verdict = Verdict::Pass;  // the worst channel's
};
// Judges b against the reference a on the named channels (same size; throws InputError otherwise).
ToleranceResult judge(const ImageF& a, const ImageF& b, const std::vector<std::string>& channels,
                      const Tolerance& tolerance);

}  // namespace folar
