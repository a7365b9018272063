#include "density_image.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "errors.h"
#include "kernels.h"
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
    case SlicePlane::XY:
      return "xy";
    case SlicePlane::XZ:
      return "xz";
    case SlicePlane::YZ:
      return "yz";
  }
  return "?";
}

ImageF densitySlice(const FogParams& fog, SlicePlane plane, int resolution, int threads) {
  if (resolution < 1) throw InputError("slice resolution must be at least 1");
  const int n = resolution;
  ImageF image(n, n, {"R", "G", "B", "A"});
  const CoreKernels& kernels = coreKernels();
  parallelFor(n, 1, threads, [&](int64_t rowBegin, int64_t rowEnd) {
    std::vector<float> a(n), bl(n), zero(n, 0.0f), tex(n), dist(n);
    for (int64_t r = rowBegin; r < rowEnd; ++r) {
      const float b = (0.5f - (static_cast<float>(r) + 0.5f) / static_cast<float>(n)) * 2.5f;
      for (int c = 0; c < n; ++c)
        a[c] = ((static_cast<float>(c) + 0.5f) / static_cast<float>(n) - 0.5f) * 2.5f;
      std::fill(bl.begin(), bl.end(), b);
      const float* x = plane == SlicePlane::YZ ? zero.data() : a.data();
      const float* y = plane == SlicePlane::XY ? bl.data() : plane == SlicePlane::XZ ? zero.data() : a.data();
      const float* z = plane == SlicePlane::XY ? zero.data() : bl.data();
      kernels.textureDistrib(fog, n, x, y, z, tex.data(), dist.data());  // the dispatched lanes
      for (int c = 0; c < n; ++c) {
        image.at(0, c, static_cast<int>(r)) = tex[c] * dist[c];
        image.at(1, c, static_cast<int>(r)) = tex[c];
        image.at(2, c, static_cast<int>(r)) = dist[c];
        image.at(3, c, static_cast<int>(r)) = 1.0f;
      }
    }
  });
  return image;
}

}  // namespace folar
