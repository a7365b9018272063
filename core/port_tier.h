// The port tier of a golden set (docs/porting.md, "The port tier"): what a correct GPU port of
// FOLAR may legitimately differ from the reference by, as per-pixel ranges that folar golden
// computes from the reference itself, and the judgement of a port's image against them.
//
// Where a port's fragments land is what moves its pixels most (its rasterizer snaps vertices to
// another sub-pixel grid, or it places fragments on the billboard plane itself, or interpolates in
// float): the set ships, per image, the range each channel spans when the reference renders every
// pixel's fragments at the offsets kRangeOffsets from its centre. Everything else a correct port
// does differently (hardware filtering, the platform's exp and log, fused multiply-adds, denormals
// flushed to zero) moves values far less, relative to the value: a margin covers it. A port's
// pixel passes a channel when it lies in [lo - m, hi + m] with
//
//   m = rangeMargin (hi - lo) + relative max(|lo|, |hi|) + absolute peak,
//
// peak the channel's largest magnitude over the golden image. In a raw image B is ln G: its
// bounds are ln of G's allowed bounds (so where L may be 0, ln L has no lower bound).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frames.h"
#include "image_io.h"
#include "view.h"

namespace folar {

// The view with every pixel sampled (dx, dy) pixels away from its centre (x right, y down): the
// frustum shifted so that pixel (px, py)'s centre sees what (px + 0.5 + dx, py + 0.5 + dy) saw.
// The eye, its axes and the point the billboards face are unchanged, so a render through it is
// the reference's image of fragments that land elsewhere in their pixels.
View shiftedView(const View& view, double dx, double dy);

// Where the set's ranges sample each pixel: the centre and the eight points of the square of half
// side kRangeJitter pixels around it (corners and edge midpoints). 1/32 pixel is the largest
// displacement of a fragment whose triangle's vertices snap to 1/16 pixel, the least sub-pixel
// precision OpenGL (GL_SUBPIXEL_BITS >= 4) and Vulkan (subPixelPrecisionBits >= 4) allow.
inline constexpr double kRangeJitter = 1.0 / 32.0;
struct PixelOffset {
  double dx, dy;
};
inline constexpr PixelOffset kRangeOffsets[9] = {{0, 0},
                                                 {-kRangeJitter, -kRangeJitter},
                                                 {0, -kRangeJitter},
                                                 {kRangeJitter, -kRangeJitter},
                                                 {-kRangeJitter, 0},
                                                 {kRangeJitter, 0},
                                                 {-kRangeJitter, kRangeJitter},
                                                 {0, kRangeJitter},
                                                 {kRangeJitter, kRangeJitter}};

// Pixels whose rays within the square of kRangeJitter pass on both sides of the laser's line (or
// along it): there L grows without bound as a fragment lands nearer the line (the in-scatter's
// 1/x), so no finite number of samples bounds it from above. One byte per pixel, 1 where so; the
// laser's whole line is taken, also behind its origin and the eye (never fewer pixels than need it).
// Several views (a stereo pair) lie side by side, as the images do.
std::vector<uint8_t> laserCrossings(const std::vector<View>& views, const LaserFrame& laser);

// Per channel and pixel, the least and the greatest value of the samples (same size and channels);
// -inf is kept (ln 0), NaN is refused (std::invalid_argument).
struct PixelRanges {
  ImageF lo, hi;
};
PixelRanges rangeOf(const std::vector<ImageF>& samples);

// The ranges with no bound at the laser-crossing pixels (laserCrossings) in every channel that
// depends on L: G and B of a raw image, all four of a realistic one (tau, R of a raw image, keeps
// its range there).
void unboundLaserCrossings(PixelRanges& ranges, const std::vector<uint8_t>& crossings, bool raw);

// The ranges as one image: channel "C.lo" and "C.hi" for every channel C (the set's
// NAME-ranges.exr), and back (std::invalid_argument naming a missing channel).
ImageF packRanges(const PixelRanges& ranges);
PixelRanges unpackRanges(const ImageF& packed, const std::vector<std::string>& channels);

// The margin of the port tier (the manifest's "port" entry).
struct PortTierMargins {
  double rangeMargin = 0, relative = 0, absolute = 0;
  int64_t allowedPixels = 0;  // pixels that may fail, in each channel
};

// The margins a golden set's port tier uses (docs/porting.md gives the measurements they rest on).
inline constexpr PortTierMargins kPortTierMargins{1.0, 2e-2, 1e-9, 0};

// One pixel of one channel as the tier saw it.
struct TierPixel {
  int x = 0, y = 0;
  std::string channel;
  float golden = 0, lo = 0, hi = 0, port = 0;
  double allowedLo = 0, allowedHi = 0;  // [lo - m, hi + m]; for ln L, ln of L's
  double score = 0;                     // distance outside [lo, hi] over the margin: > 1 fails
};
struct TierChannel {
  std::string name;
  int64_t failing = 0, nonFinite = 0;
  double worstScore = 0;  // the largest score of a pixel with finite values
  TierPixel worstPixel;   // that pixel (passing or not)
  bool pass = true;
};
struct TierResult {
  int64_t pixels = 0;
  std::vector<TierChannel> channels;
  std::vector<TierPixel> worst;  // the failing pixels with the largest scores, worst first (at most 8)
  bool pass = true;
  // Which stage's output differs most, in a porter's terms (empty when the image passes).
  std::string stage;
};

// Judges a port's image against a golden image and its ranges on the golden's channels R, G, B, A;
// raw: B is ln G. Throws std::invalid_argument on a size or channel mismatch.
TierResult judgePort(const ImageF& golden, const PixelRanges& ranges, const ImageF& port,
                     const PortTierMargins& margins, bool raw);

}  // namespace folar
