// libFuzzer target: the image comparison and the difference heat map on arbitrary images (sizes
// 1..16, any float bits in R, G, B: NaN, infinities and -inf in ln L included). Results are
// reports, never crashes; a channel without variance has no SSE ("undefined"), never NaN.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "image_compare.h"
#include "image_preview.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace folar;
  if (size < 2) return 0;
  const int w = 1 + data[0] % 16, h = 1 + data[1] % 16;
  data += 2, size -= 2;
  ImageF a(w, h, {"R", "G", "B"}), b(w, h, {"R", "G", "B"});
  size_t at = 0;
  for (ImageF* img : {&a, &b})
    for (auto& c : img->channels)
      for (float& v : c) {
        if (at + 4 <= size) std::memcpy(&v, data + at, 4);
        at += 4;
      }
  const Comparison cmp = compareImages(a, b, {"R", "G", "B"}, 1e-6);
  for (const ChannelComparison& c : cmp.channels)
    if (c.sse.defined && std::isnan(c.sse.value)) std::abort();  // SSE is defined or "undefined", never NaN
  ImageF diff;
  (void)differenceHeatmap(a, b, {"R", "G", "B"}, &diff);
  (void)previewRgb(a, false);
  (void)previewRgb(b, true);
  return 0;
}
