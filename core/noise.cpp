#include "noise.h"

namespace folar::detail {

const NoiseTables& noiseTables() {
  static const NoiseTables tables = [] {
    NoiseTables t;
    for (int x = kPermuteMin; x <= kPermuteMax; ++x) {
      const float xf = static_cast<float>(x);
      t.permute[x - kPermuteMin] = permute(xf);
      const Vec3f g = hashGradient(xf);
      t.gradient[0][x - kPermuteMin] = g.x;
      t.gradient[1][x - kPermuteMin] = g.y;
      t.gradient[2][x - kPermuteMin] = g.z;
    }
    for (int j = 0; j < 64; ++j) {
      const Vec3f g = j < 49 ? hashGradient(static_cast<float>(j)) : Vec3f{0, 0, 0};
      t.gradient49[0][j] = g.x;
      t.gradient49[1][j] = g.y;
      t.gradient49[2][j] = g.z;
    }
    return t;
  }();
  return tables;
}

}  // namespace folar::detail
