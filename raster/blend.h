// Blending and resolve: shaded fragments into a tile of the float RGBA framebuffer.
//
// Raw coloring adds R = tau and G = L per fragment (blend One One) and the resolve writes
// B = ln G (-inf where G = 0) and A = 1. Realistic coloring clears the tile to the background
// plane's colour where the pixel ray meets it, then blends each fragment's premultiplied colour
// over it in submission order (back to front): dst = C + (1 - C.a) dst.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "coloring.h"
#include "image_io.h"
#include "kernels.h"
#include "rasterize.h"
#include "view.h"

namespace folar {

// Realistic coloring: the tile's pixels whose ray meets the background plane take its colour.
inline void clearTile(ImageF& image, const TileRect& rect, const Projection& proj,
                      const std::optional<Background>& background) {
  if (!background) return;
  const Vec3d eye(proj.camera.position);
  for (int py = rect.y0; py <= rect.y1; ++py)
    for (int px = rect.x0; px <= rect.x1; ++px)
      if (std::isfinite(backgroundDistance(background, eye, proj.pixelDirection(px, py)))) {
        image.at(0, px, py) = background->color.x;
        image.at(1, px, py) = background->color.y;
        image.at(2, px, py) = background->color.z;
        image.at(3, px, py) = 1.0f;
      }
}

// Raw coloring: a batch's tau and L added into R and G (blend One One), in batch order.
template <int W>
void blendRaw(ImageF& image, const FragmentBatch<W>& batch, const float* tau, const float* L) {
  for (int k = 0; k < batch.count; ++k) {
    image.channels[0][batch.pixel[k]] += tau[k];
    image.channels[1][batch.pixel[k]] += L[k];
  }
}

// Realistic coloring: a batch's premultiplied colours blended over the image, in batch order.
template <int W>
void blendRealistic(ImageF& image, const FragmentBatch<W>& batch, const float* r, const float* g,
                    const float* b, const float* a) {
  for (int k = 0; k < batch.count; ++k) {
    const int32_t i = batch.pixel[k];
    const Rgba<float> dst{image.channels[0][i], image.channels[1][i], image.channels[2][i],
                          image.channels[3][i]};
    const Rgba<float> out = blendOver(Rgba<float>{r[k], g[k], b[k], a[k]}, dst);
    image.channels[0][i] = out.r, image.channels[1][i] = out.g, image.channels[2][i] = out.b,
    image.channels[3][i] = out.a;
  }
}

// Raw coloring's resolve: B = ln G (-inf where G = 0) by the set's log kernel, row by row, A = 1.
inline void resolveTile(ImageF& image, const TileRect& rect, const CoreKernels& kernels) {
  const int n = rect.x1 - rect.x0 + 1;
  for (int py = rect.y0; py <= rect.y1; ++py) {
    const size_t row = size_t(py) * image.width + rect.x0;
    kernels.unary(UnaryOp::Log, n, image.channels[1].data() + row, image.channels[2].data() + row);
    std::fill_n(image.channels[3].data() + row, n, 1.0f);
  }
}

}  // namespace folar
