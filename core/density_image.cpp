#include "density_image.h"

#include <stdexcept>

#include "errors.h"
#include "lanes.h"
#include "parallel.h"

namespace folar {

SlicePlane parseSlicePlane(const std::string& name) {
  if (name == "xy") return SlicePlane::XY;
  if (name == "xz") return SlicePlane::XZ;
  if (name == "yz") return SlicePlane::YZ;
  throw InputError("slice plane '" + name + "' is not one of xy, xz, yz");
}

const char* slicePlaneName(SlicePlane plane) {
  switch (plane) {
    case SlicePlane::XY: return "xy";
    case SlicePlane::XZ: return "xz";
    case SlicePlane::YZ: return "yz";
  }
  return "?";
}

ImageF densitySlice(const FogParams& fog, SlicePlane plane, int resolution, int threads) {
  if (resolution < 1) throw InputError("slice resolution must be at least 1");
  constexpr int W = 8;
  using FL = FloatLanes<W>;
  const int n = resolution;
  ImageF image(n, n, {"R", "G", "B", "A"});
  parallelFor(n, 1, threads, [&](int64_t rowBegin, int64_t rowEnd) {
    for (int64_t r = rowBegin; r < rowEnd; ++r) {
      const float b = (0.5f - (static_cast<float>(r) + 0.5f) / static_cast<float>(n)) * 2.5f;
      for (int c0 = 0; c0 < n; c0 += W) {
        // Lanes past the row's end evaluate a repeated last column and are not stored.
        FL a;
        for (int i = 0; i < W; ++i) {
          const int c = c0 + i < n ? c0 + i : n - 1;
          a.set(i, ((static_cast<float>(c) + 0.5f) / static_cast<float>(n) - 0.5f) * 2.5f);
        }
        const FL zero(0.0f), bl(b);
        const Vec3T<FL> v = plane == SlicePlane::XY   ? Vec3T<FL>{a, bl, zero}
                            : plane == SlicePlane::XZ ? Vec3T<FL>{a, zero, bl}
                                                      : Vec3T<FL>{zero, a, bl};
        const FL tex = texture(fog, v), dist = distrib(fog, v);
        const FL dens = tex * dist;
        for (int i = 0; i < W && c0 + i < n; ++i) {
          image.at(0, c0 + i, static_cast<int>(r)) = dens[i];
          image.at(1, c0 + i, static_cast<int>(r)) = tex[i];
          image.at(2, c0 + i, static_cast<int>(r)) = dist[i];
          image.at(3, c0 + i, static_cast<int>(r)) = 1.0f;
        }
      }
    }
  });
  return image;
}

}  // namespace folar
