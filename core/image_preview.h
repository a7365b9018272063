// 8-bit previews of rendered images and difference heat maps (PNG output of render, compare and
// reproduce).
#pragma once

#include <string>
#include <vector>

#include "image_io.h"

namespace folar {

// RGB preview. Raw (R = tau, G = L, B = ln L): R = tau / max tau, G = L / max L (linear),
// B = ln L mapped from its finite [min, max] to [0, 1] (0 where L = 0). Realistic: RGB clamped to
// [0, 1], encoded with gamma 1/2.2.
std::vector<unsigned char> previewRgb(const ImageF& image, bool realistic);

// |a - b| per named channel (into diff if given) and an RGB heat map of the largest difference
// over the channels, scaled to its maximum: black -> red -> yellow -> white. Non-finite pairs
// count as 0 where equal, else are left out of the scale and shown white.
std::vector<unsigned char> differenceHeatmap(const ImageF& a, const ImageF& b, const std::vector<std::string>& channels,
                                             ImageF* diff = nullptr);

}  // namespace folar
