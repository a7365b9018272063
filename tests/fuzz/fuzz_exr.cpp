// libFuzzer target: the OpenEXR reader, the three table loaders and the image comparison. The
// bytes become a file (readExr reads paths); it is read or refused with std::runtime_error or
// std::invalid_argument, within bounded memory (libFuzzer's -rss_limit_mb and -malloc_limit_mb
// catch an allocation from a declared size); a readable image is compared with itself and with a
// shifted copy, and loaded as each table kind with the 4-sample parameters of the seed tables
// (corpus/exr/{raymap,lsm,ilsm}-4.exr: `folar precompute --raymap-res 4 --lsm-res 4 --ilsm-res 4`).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "image_compare.h"
#include "image_io.h"
#include "lut.h"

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
  folar::RaymapParams raymap;
  raymap.resolution = 4;
  folar::LsmParams lsm;
  lsm.resolution = 4;
  folar::IlsmParams ilsm;
  ilsm.resolution = 4;
  ilsm.lsm = lsm;
  const auto refusedOrLoaded = [](const auto& load) {
    try {
      (void)load();
    } catch (const std::runtime_error&) {
    } catch (const std::invalid_argument&) {
    }
  };
  refusedOrLoaded([&] { return folar::loadRaymap(path, raymap); });
  refusedOrLoaded([&] { return folar::loadLsm(path, lsm, {}); });
  refusedOrLoaded([&] { return folar::loadIlsm(path, ilsm, {}); });
  return 0;
}
