// Prints tests/noise_golden.inc: snoise at integer lattice points, on x = y = z, and at |x| of 1e3
// and 1e5. Built as the target noise_golden_gen (not part of the test run).
#include <cstdio>
#include <vector>

#include "noise.h"

int main() {
  std::vector<folar::Vec3f> points;
  for (int x = -2; x <= 2; ++x)
    for (int y = -1; y <= 1; ++y) points.push_back({float(x), float(y), float(x + y)});
  for (float t : {-7.25f, -1.5f, -0.3f, 0.1f, 0.5f, 1.0f, 2.75f, 13.0f, 41.7f}) points.push_back({t, t, t});
  for (float s : {1e3f, -1e3f, 1e5f, -1e5f}) {
    points.push_back({s, 0.25f, -0.5f});
    points.push_back({0.75f, s, s * 0.5f});
    points.push_back({s + 0.125f, -s, 3.5f});
  }
  for (const auto& v : points) {
    const float n = folar::snoise(v);
    std::printf("    {{%af, %af, %af}, 0x%08xu},  // snoise(%.9g, %.9g, %.9g) = %.9g\n", v.x, v.y, v.z,
                std::bit_cast<unsigned>(n), v.x, v.y, v.z, n);
  }
}
