// libFuzzer target: the OpenEXR reader and the image comparison. The bytes become a file (readExr
// reads paths); it is read or refused with std::runtime_error, within bounded memory (libFuzzer's
// -rss_limit_mb and -malloc_limit_mb catch an allocation from a declared size); a readable image
// is compared with itself and with a shifted copy.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "image_compare.h"
#include "image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/folar-fuzz-exr-" + std::to_string(::getpid()) + ".exr";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    folar::Attributes attributes;
    const folar::ImageF img = folar::readExr(path, &attributes);
    for (const auto& kv : attributes) (void)folar::attributeText(kv.second);
    if (img.width > 0 && img.height > 0 && !img.channelNames.empty()) {
      folar::ImageF shifted = img;
      for (auto& c : shifted.channels)
        for (float& v : c) v = v * 0.5f + 1.0f;
      const folar::Comparison same = folar::compareImages(img, img, img.channelNames, 1e-6);
      const folar::Comparison other = folar::compareImages(img, shifted, img.channelNames, 1e-6);
      (void)same, (void)other;
    }
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
