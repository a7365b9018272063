// libFuzzer target: the scene reader. Any text is either a scene or refused with InputError
// (SceneError); any other exception, a crash, a leak or undefined behaviour is a finding.
#include <cstdint>
#include <string>

#include "scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const folar::Scene s = folar::parseScene(text, "fuzz.json");
    (void)s;
  } catch (const folar::InputError&) {
  }
  return 0;
}
