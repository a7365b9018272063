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
std::vector<unsigned char> differenceHeatmap(const ImageF& a, const ImageF& b,
                                             const std::vector<std::string>& channels,
                                             ImageF* diff = nullptr);

// A red-cyan anaglyph of a side-by-side RGB pair (left eye in columns [0, width/2)): the left
// eye's luma (Rec. 601 weights) in red, the right eye's in green and blue. width must be even.
std::vector<unsigned char> anaglyphRgb(const std::vector<unsigned char>& sideBySideRgb, int width,
                                       int height);

// RGB tiles of one size in a grid (row by row, `columns` per row) with `gap` pixels of dark grey
// between them; the montage's size goes to width and height.
std::vector<unsigned char> montageRgb(const std::vector<std::vector<unsigned char>>& tiles, int tileWidth,
                                      int tileHeight, int columns, int gap, int& width, int& height);

}  // namespace folar
