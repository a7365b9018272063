// Measurements on rendered images that the report's sections and the claims table share: each
// pixel ray's geometry against the laser (how near it passes, where), the beam's width, axis and
// profile along the laser, error shares by pixel class, frame-time summaries and per-channel heat
// maps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image_io.h"
#include "scene.h"

namespace folar::study {

// Per pixel of a scene's mono view: the ray's chord through the particles (the union of the
// spheres' chords) against the laser's line.
struct PixelGeometry {
  int width = 0, height = 0;
  std::vector<float> distance;        // least distance from the chord to the laser line (+inf: no particle)
  std::vector<float> laserZ;          // laser-space z of the laser's point nearest the chord there
  std::vector<uint8_t> inside;        // 1 where the ray's point nearest the laser line lies on a chord
  std::vector<float> attenuationExp;  // sigma * lambda_max of eq. 39 (thesis attenuation): sigma times the
                                      // distance from that nearest point to the chord's eye-side end
                                      // (the default attenuation's exponent is that times sine)
  std::vector<float> sine;            // |sin| of the angle between the ray and the laser
};
PixelGeometry pixelGeometry(const Scene& scene);

// The beam in one raw image (G = L) over a geometry.
struct BeamMetrics {
  double totalL = 0;
  double halfLightDistance =
      0;  // half of the image's L lies on pixels whose chord passes within this of the laser
  double shareOutside = 0;  // share of L on pixels whose nearest point to the laser is off every chord
  double glowShare = 0;  // share of the chord pixels with L >= kGlowLevel of the lit pixels' 99th percentile
  double printedShare = 0;      // share of the chord pixels with L >= 1 (the thesis's prints clamp at 1)
  double meanTau = 0;           // mean of R over pixels with a chord
  bool elongated = false;       // the brightest 2% of pixels form a line (principal axes 3:1 or more)
  double axisDeg = 0;           // that line's direction in the image, degrees in [0, 180)
  double lengthPx = 0;          // its extent along the axis (5th to 95th percentile), pixels
  std::vector<double> profile;  // L summed over pixels within kBeamCore of the laser, per bin of laser z
};
inline constexpr double kBeamCore = 0.05;  // world units (R = 1)
inline constexpr double kGlowLevel = 0.01;
inline constexpr int kProfileBins = 16;
BeamMetrics beamMetrics(const ImageF& raw, const PixelGeometry& g);

// Pearson correlation of two equally long series (NaN if either is constant).
double correlation(const std::vector<double>& a, const std::vector<double>& b);

// Share of the normalised SSE of channel c (docs/method.md section 6) that comes from the pixels
// where mask is 1 (NaN where the SSE is undefined).
double sseShare(const ImageF& reference, const ImageF& image, int c, const std::vector<uint8_t>& mask);

// Heat map of one channel's per-pixel normalised difference |a' - b'| (the terms whose squares
// sum to the SSE), black -> red -> yellow -> white on a log scale over `decades` below its maximum.
std::vector<unsigned char> channelHeatmap(const ImageF& a, const ImageF& b, int c, double decades = 3);

// Frame times in ms: median, min, max over the frames.
struct Timing {
  int frames = 0;
  double median = 0, min = 0, max = 0;
  int64_t work = 0;  // per frame: fragments, or the ray-march's density samples
};
Timing summarize(std::vector<double> ms, int64_t work);
double median(std::vector<double> v);  // NaN for none
// The p-quantile (p in [0, 1]) interpolated linearly between the sorted values; NaN for none.
double percentile(std::vector<double> v, double p);

// 8-bit display difference of two RGB previews: mean |a - b| over pixels and channels, in 1/255.
double meanDisplayDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b);

}  // namespace folar::study
