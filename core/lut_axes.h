// Axis mappings and the sample convention of the lookup tables (docs/method.md sections 3.2 and 3.3).
//
// x = X(u) = exp(20u - 10) (distance to the laser and ray offset lambda), sigma = D(v) =
// 10^(4v - 2). Sample n of N sits at t_n = n / (N - 1): the first and last samples are the range
// ends. A lookup at t uses the continuous index t (N - 1), linear interpolation, t clamped to
// [0, 1]. A GPU texture with texel centres at (n + 0.5) / N needs the remap
// (t (N - 1) + 0.5) / N (docs/lut-format.md).
#pragma once

#include <cmath>

namespace folar::lut {

inline constexpr double kXLogMin = -10.0;   // X(0) = e^-10
inline constexpr double kXLogSpan = 20.0;   // X(1) = e^10
inline constexpr double kSigmaMin = 0.01;   // D(0)
inline constexpr double kSigmaMax = 100.0;  // D(1)

// Sample position t_n in [0, 1].
inline double sampleT(int n, int count) { return count > 1 ? static_cast<double>(n) / (count - 1) : 0.0; }

inline double axisX(double u) { return std::exp(kXLogSpan * u + kXLogMin); }
inline double axisSigma(double v) { return std::pow(10.0, 4.0 * v - 2.0); }
// Inverses (u of a distance, v of a density); u(0) = -inf.
inline double coordOfX(double x) { return (std::log(x) - kXLogMin) / kXLogSpan; }
inline double coordOfSigma(double sigma) { return (std::log10(sigma) + 2.0) / 4.0; }

// Cell width of the 2D model at density coordinate v: l(v) = 0.5 exp(-4 v^2) / 256 (docs/method.md
// section 3.2).
inline double cellWidth(double v) { return 0.5 * std::exp(-4.0 * v * v) / 256.0; }

// Linear interpolation of a sampled function at a continuous sample index (clamped to the ends).
template <class T>
double interpolateAt(const T* samples, int count, double index) {
  if (!(index > 0.0)) return samples[0];  // also -inf and NaN
  if (index >= count - 1) return samples[count - 1];
  const int i0 = static_cast<int>(index);
  const double f = index - i0;
  return (1.0 - f) * samples[i0] + f * samples[i0 + 1];
}

// Linear interpolation at coordinate t (index t (N - 1), clamped to [0, 1]).
template <class T>
double interpolate(const T* samples, int count, double t) {
  if (!(t > 0.0)) return samples[0];  // also t = -inf (x = 0) and NaN
  if (t >= 1.0) return samples[count - 1];
  return interpolateAt(samples, count, t * (count - 1));
}

// The two samples a lookup at t reads (equal at the ends and at exact sample positions).
struct Bracket {
  int lo, hi;
};
inline Bracket bracket(int count, double t) {
  if (!(t > 0.0)) return {0, 0};
  if (t >= 1.0) return {count - 1, count - 1};
  const int lo = static_cast<int>(t * (count - 1));
  return {lo, lo + 1 < count ? lo + 1 : count - 1};
}

}  // namespace folar::lut
