// Image comparison (folar compare), in the spirit of OpenImageIO's idiff, with the thesis's
// normalised SSE (docs/method.md section 6, eqs. 47-48).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image_io.h"

namespace folar {

// docs/method.md section 6: I' = (I - mean) / sqrt(sum (I - mean)^2), SSE = sum (I'_a - I'_b)^2 = 2 - 2 corr, in
// [0, 4], over the pixels where mask is 1 (all if mask is empty). defined = false for a constant
// channel (no SSE exists), never NaN.
struct NormalisedSse {
  bool defined;
  double value;
  int64_t count;
};
NormalisedSse normalisedSse(const std::vector<float>& a, const std::vector<float>& b, const std::vector<uint8_t>& mask);

// Mean SSIM over non-overlapping 8 x 8 blocks (constants (0.01 D)^2, (0.03 D)^2, D = a's
// dynamic range over the mask), using only masked pixels; 1 for identical images.
double blockSsim(const std::vector<float>& a, const std::vector<float>& b, const std::vector<uint8_t>& mask, int width,
                 int height);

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
Comparison compareImages(const ImageF& a, const ImageF& b, const std::vector<std::string>& channels, double threshold);

}  // namespace folar
