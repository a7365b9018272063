// Every limit the project enforces on its inputs, in one place (named input_limits.h, not limits.h,
// which would shadow the C header on the include path): scene files, tables, flags and
// renderers check these (and only these), so a limit changes in one line and messages agree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "lut_axes.h"

namespace folar::limits {

// A closed interval [lo, hi] and its text for messages.
template <class T>
struct Range {
  T lo, hi;
  constexpr bool contains(T v) const { return v >= lo && v <= hi; }
  std::string text() const;
};

// Images: width and height of a render or a slice, in pixels.
inline constexpr Range<int> kImageSize{1, 8192};
// Lookup-table resolutions (samples per axis). The ray-mapped textures are N x N per group; the
// LSM N x N; the ILSM N^3 floats (512^3 = 512 MiB is the largest the project builds).
inline constexpr Range<int> kRaymapResolution{4, 4096};
inline constexpr Range<int> kLsmResolution{4, 2048};
inline constexpr Range<int> kIlsmResolution{4, 512};
// The fog density constant: the density axis of the light scattering tables, D(0) .. D(1).
inline constexpr Range<double> kSigma{lut::kSigmaMin, lut::kSigmaMax};
// A scene file's size in bytes (100000 particles written one a line take about 7 MB).
inline constexpr size_t kSceneFileBytes = size_t(64) << 20;
// Particles in a scene and their billboard size (world units).
inline constexpr Range<int> kParticleCount{1, 100000};
inline constexpr Range<double> kParticleSize{1e-4, 1e4};
// World coordinates of positions and direction components.
inline constexpr double kCoordinate = 1e6;
// Worker threads (0 = all cores).
inline constexpr Range<int> kThreads{0, 256};
// Camera: vertical field of view (degrees), near plane; four-angle frusta: each angle (degrees).
inline constexpr Range<double> kFovYDeg{1, 179};
inline constexpr Range<double> kNearPlane{1e-6, 1e3};
inline constexpr Range<double> kFovAngleDeg{-89, 89};
// Fog texture parameters.
inline constexpr Range<double> kNoiseAlpha{0, 100};
inline constexpr Range<double> kNoiseScale{1e-6, 1e4};
inline constexpr Range<double> kNoiseOffset{-1e4, 1e4};
inline constexpr Range<double> kIntensity{0, 1e6};
// Stereo: interpupillary distance (world units).
inline constexpr Range<double> kIpd{0, 10};
// The work a render may do unless the user raises the limit (--work-limit): fragments shaded by
// FOLAR or the classic fog, or density evaluations (samples times particles) of the ray-march.
// 2e10 is about ten minutes on 2 cores at 30 ns per fragment.
inline constexpr int64_t kDefaultWorkLimit = 20'000'000'000;
// The ray-march step (world units).
inline constexpr Range<double> kMarchStep{1e-4, 1};

static_assert(kSigma.lo > 0 && kSigma.lo < kSigma.hi,
              "the density axis is logarithmic: sigma must stay positive");
static_assert(kRaymapResolution.lo >= 2 && kLsmResolution.lo >= 2 && kIlsmResolution.lo >= 2,
              "every table axis needs two samples to interpolate between");
static_assert(kIlsmResolution.hi <= kLsmResolution.hi, "the ILSM integrates LSM rows of its own resolution");
static_assert(kImageSize.hi <= (1 << 13),
              "fixed-point screen coordinates (raster/raster_limits.h) assume 2^13 pixels at most");

// "[lo, hi]" with the numbers as an ostream writes them (0.01, 100, 1e-06).
template <class T>
std::string Range<T>::text() const {
  std::ostringstream s;
  s << "[" << lo << ", " << hi << "]";
  return s.str();
}

}  // namespace folar::limits
