#include "raymap.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "errors.h"
#include "icosahedron.h"
#include "input_limits.h"
#include "kernels.h"
#include "parallel.h"

namespace folar {

float raymapTexelCoord(int index, int resolution) {
  return static_cast<float>(2 * index + 1 - resolution) / static_cast<float>(resolution) * 1.25f;
}

RaymapTexel integrateChord(const FogParams& fog, const Vec3f& v, const Vec3f& n, float step) {
  const float rr = dot(v, v);
  if (!(rr < 1.0f)) return {0.0f, 0.0f};
  const float h = std::sqrt(1.0f - rr);
  const int steps = std::max(1, static_cast<int>(std::ceil(2.0f * h / step)));
  float x[512], y[512], z[512], f[512];  // steps <= ceil(2 / step); buildRaymap checks step >= 0.004
  for (int m = 0; m < steps; ++m) {
    const float t = static_cast<float>(2 * m + 1 - steps) / static_cast<float>(steps) * h;
    x[m] = v.x + n.x * t, y[m] = v.y + n.y * t, z[m] = v.z + n.z * t;
  }
  coreKernels().density(fog, steps, x, y, z, f);  // the dispatched lanes: the bits of density<float>
  double sum = 0.0;
  for (int m = 0; m < steps / 2; ++m)
    sum += static_cast<double>(f[m]) + static_cast<double>(f[steps - 1 - m]);
  if (steps % 2) sum += f[steps / 2];
  return {static_cast<float>(sum * (2.0 * h / steps)), h};
}

int antipodalGroup(int k) {
  static constexpr int kAntipode[kGroupCount] = {3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8};
  return kAntipode[k];
}

RaymapTable buildRaymap(const RaymapParams& params, const BuildOptions& options, bool mirror) {
  const int n = params.resolution;
  if (!limits::kRaymapResolution.contains(n))
    throw InputError("raymap resolution must be in " + limits::kRaymapResolution.text());
  if (!(params.step >= 0.004f && params.step <= 2.0f)) throw InputError("raymap step must be in [0.004, 2]");
  RaymapTable table{params,
                    std::vector<std::vector<float>>(2 * kGroupCount, std::vector<float>(size_t(n) * n))};
  std::vector<int> groups;
  for (int k = 0; k < kGroupCount; ++k)
    if (!mirror || k < antipodalGroup(k)) groups.push_back(k);
  const auto& frames = groupFrames();
  // One work item = one row of one group.
  parallelFor(static_cast<int64_t>(groups.size()) * n, 1, options.threads, [&](int64_t begin, int64_t end) {
    for (int64_t item = begin; item < end; ++item) {
      const int k = groups[item / n], r = static_cast<int>(item % n);
      const GroupFrame& g = frames[k];
      const float b = raymapTexelCoord(n - 1 - r, n);  // row 0 at the top: b decreases with r
      for (int c = 0; c < n; ++c) {
        const float a = raymapTexelCoord(c, n);
        const Vec3f v = g.right * a + g.up * b;
        const RaymapTexel texel = integrateChord(params.fog, v, g.n, params.step);
        table.channels[2 * k][size_t(r) * n + c] = texel.tau;
        table.channels[2 * k + 1][size_t(r) * n + c] = texel.r;
        if (mirror) {
          const int m = antipodalGroup(k);
          table.channels[2 * m][size_t(r) * n + (n - 1 - c)] = texel.tau;
          table.channels[2 * m + 1][size_t(r) * n + (n - 1 - c)] = texel.r;
        }
      }
      if (options.progress) options.progress->advance(mirror ? 2 * n : n);
    }
  });
  return table;
}

}  // namespace folar
