// libFuzzer target: the per-fragment table samplers on arbitrary tables and coordinates. The bytes
// give a small table of each kind (any float bits, NaN and infinities included) and lookup
// coordinates (any bits); every lookup must stay inside its table (AddressSanitizer) and never
// trap, whatever the values. Tables the samplers refuse (InputError: a density out of range, an
// ILSM column that decreases) are skipped.
#include <cstdint>
#include <cstring>
#include <vector>

#include "errors.h"
#include "lut.h"
#include "lut_sampling.h"

namespace {

struct Bytes {
  const uint8_t* p;
  size_t n;
  float f() {
    float v = 0;
    if (n >= 4) {
      std::memcpy(&v, p, 4);
      p += 4, n -= 4;
    }
    return v;
  }
  int small(int hi) {
    if (n == 0) return 0;
    const int v = *p % hi;
    ++p, --n;
    return v;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace folar;
  Bytes b{data, size};
  const int n = 4 + b.small(5);  // table resolution 4..8
  RaymapTable raymap;
  raymap.params.resolution = n;
  raymap.channels.assign(2 * 12, std::vector<float>(size_t(n) * n));
  for (auto& c : raymap.channels)
    for (float& v : c) v = b.f();
  const double sigma = lut::axisSigma(b.small(256) / 255.0);
  LsmTable lsm;
  lsm.params.resolution = n;
  lsm.sigma = sigmaSamplesFor({sigma}, n);
  lsm.total.resize(lsm.sigma.indices.size() * size_t(n));
  for (float& v : lsm.total) v = b.f();
  IlsmTable ilsm;
  ilsm.params.resolution = n;
  ilsm.sigma = sigmaSamplesFor({sigma}, n);
  ilsm.lnL.resize(ilsm.sigma.indices.size() * size_t(n) * n);
  for (float& v : ilsm.lnL) v = b.f();
  const RaymapSampler rs(raymap);
  float sink = 0;
  for (int k = 0; k < 8; ++k) {
    const RaymapSampler::Sample<float> s = rs.sample<float>(b.small(12), b.f(), b.f());
    sink += s.tau + s.r;
  }
  try {
    const LsmSampler ls(lsm, sigma);
    for (int k = 0; k < 8; ++k) sink += ls.radiance(b.f());
  } catch (const InputError&) {
  }
  try {
    const IlsmSampler is(ilsm, sigma);
    for (int k = 0; k < 8; ++k) {
      const float ux = coordOfX(b.f()), lo = b.f(), hi = b.f();
      sink += is.integratedAt(ux, lo) + is.integratedIncrease(ux, lo < hi ? lo : hi, lo < hi ? hi : lo);
    }
  } catch (const InputError&) {
  }
  volatile float keep = sink;
  (void)keep;
  return 0;
}
