#include "image_preview.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "errors.h"

namespace folar {

namespace {

unsigned char to8(double v) {
  return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

}  // namespace

std::vector<unsigned char> previewRgb(const ImageF& img, bool realistic) {
  const size_t n = size_t(img.width) * img.height;
  const std::vector<float>&r = img.channel("R"), &g = img.channel("G"), &b = img.channel("B");
  std::vector<unsigned char> rgb(3 * n);
  if (realistic) {
    for (size_t i = 0; i < n; ++i) {
      rgb[3 * i] = to8(std::pow(std::max(0.0f, r[i]), 1.0 / 2.2));
      rgb[3 * i + 1] = to8(std::pow(std::max(0.0f, g[i]), 1.0 / 2.2));
      rgb[3 * i + 2] = to8(std::pow(std::max(0.0f, b[i]), 1.0 / 2.2));
    }
    return rgb;
  }
  double maxTau = 0, maxL = 0, minLn = INFINITY, maxLn = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    maxTau = std::max(maxTau, double(r[i]));
    maxL = std::max(maxL, double(g[i]));
    if (std::isfinite(b[i])) minLn = std::min(minLn, double(b[i])), maxLn = std::max(maxLn, double(b[i]));
  }
  for (size_t i = 0; i < n; ++i) {
    rgb[3 * i] = to8(maxTau > 0 ? r[i] / maxTau : 0);
    rgb[3 * i + 1] = to8(maxL > 0 ? g[i] / maxL : 0);
    rgb[3 * i + 2] = to8(std::isfinite(b[i]) && maxLn > minLn ? (b[i] - minLn) / (maxLn - minLn) : 0);
  }
  return rgb;
}

std::vector<unsigned char> differenceHeatmap(const ImageF& a, const ImageF& b,
                                             const std::vector<std::string>& channels, ImageF* diff) {
  const size_t n = size_t(a.width) * a.height;
  if (diff) *diff = ImageF(a.width, a.height, channels);
  std::vector<float> worst(n, 0.0f);
  std::vector<uint8_t> unbounded(n, 0);
  float peak = 0;
  for (size_t c = 0; c < channels.size(); ++c) {
    const std::vector<float>&va = a.channel(channels[c]), &vb = b.channel(channels[c]);
    for (size_t i = 0; i < n; ++i) {
      const bool finite = std::isfinite(va[i]) && std::isfinite(vb[i]);
      const float d = finite ? std::fabs(va[i] - vb[i]) : (va[i] == vb[i] ? 0.0f : INFINITY);
      if (diff) diff->channels[c][i] = d;
      if (std::isfinite(d)) {
        worst[i] = std::max(worst[i], d);
        peak = std::max(peak, d);
      } else {
        unbounded[i] = 1;
      }
    }
  }
  std::vector<unsigned char> rgb(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const double t = unbounded[i] ? 1.0 : (peak > 0 ? worst[i] / peak : 0);
    rgb[3 * i] = to8(3 * t);
    rgb[3 * i + 1] = to8(3 * t - 1);
    rgb[3 * i + 2] = to8(3 * t - 2);
  }
  return rgb;
}

std::vector<unsigned char> anaglyphRgb(const std::vector<unsigned char>& rgb, int width, int height) {
  if (width % 2 != 0 || rgb.size() != size_t(3) * width * height)
    throw InputError("anaglyphRgb: expected an even-width side-by-side RGB image");
  const int half = width / 2;
  std::vector<unsigned char> out(size_t(3) * half * height);
  auto luma = [&](int x, int y) {
    const unsigned char* p = &rgb[3 * (size_t(y) * width + x)];
    return to8((0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) / 255.0);
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < half; ++x) {
      unsigned char* o = &out[3 * (size_t(y) * half + x)];
      o[0] = luma(x, y);
      o[1] = o[2] = luma(half + x, y);
    }
  return out;
}

std::vector<unsigned char> montageRgb(const std::vector<std::vector<unsigned char>>& tiles, int tileWidth,
                                      int tileHeight, int columns, int gap, int& width, int& height) {
  const int count = static_cast<int>(tiles.size());
  const int rows = (count + columns - 1) / columns;
  width = columns * tileWidth + (columns - 1) * gap;
  height = rows * tileHeight + (rows - 1) * gap;
  std::vector<unsigned char> out(size_t(3) * width * height, 40);
  for (int t = 0; t < count; ++t) {
    if (tiles[t].size() != size_t(3) * tileWidth * tileHeight)
      throw InputError("montageRgb: a tile has the wrong size");
    const int ox = (t % columns) * (tileWidth + gap), oy = (t / columns) * (tileHeight + gap);
    for (int y = 0; y < tileHeight; ++y)
      std::copy_n(&tiles[t][3 * size_t(y) * tileWidth], 3 * tileWidth,
                  &out[3 * (size_t(oy + y) * width + ox)]);
  }
  return out;
}

}  // namespace folar
