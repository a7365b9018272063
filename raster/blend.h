// Blending and resolve: shaded fragments into a tile of the float RGBA framebuffer.
//
// Raw coloring adds R = tau and G = L per fragment (blend One One) and the resolve writes
// B = ln G (-inf where G = 0) and A = 1. Realistic coloring clears the tile to the background
// plane's colour where the pixel ray meets it, then blends each fragment's premultiplied colour
// over it in submission order (back to front): dst = C + (1 - C.a) dst.
#pragma once

#include <cmath>
#include <optional>

#include "coloring.h"
#include "image_io.h"
#include "rasterize.h"
#include "view.h"

namespace folar {

// Realistic coloring: the tile's pixels whose ray meets the background plane take its colour.
inline void clearTile(ImageF& image, const TileRect& rect, const Projection& proj, const std::optional<Background>& background) {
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

// A batch's shaded fragments (lanes 0 .. count-1 of raw) into the image.
template <int W, class F>
void blendBatch(ImageF& image, const FragmentBatch<W>& batch, const RawFragment<F>& raw, ColoringMode coloring,
                const RealisticParams& realistic) {
  const int width = image.width;
  if (coloring == ColoringMode::Raw) {
    for (int k = 0; k < batch.count; ++k) {
      const int px = batch.pixel[k] % width, py = batch.pixel[k] / width;
      image.at(0, px, py) += laneAt(raw.tau, k);
      image.at(1, px, py) += laneAt(raw.L, k);
    }
    return;
  }
  const Rgba<F> color = realisticColor(realistic, raw.tau, raw.L);
  for (int k = 0; k < batch.count; ++k) {
    const int px = batch.pixel[k] % width, py = batch.pixel[k] / width;
    const Rgba<float> dst{image.at(0, px, py), image.at(1, px, py), image.at(2, px, py), image.at(3, px, py)};
    const Rgba<float> out = blendOver(Rgba<float>{laneAt(color.r, k), laneAt(color.g, k), laneAt(color.b, k), laneAt(color.a, k)}, dst);
    image.at(0, px, py) = out.r, image.at(1, px, py) = out.g, image.at(2, px, py) = out.b, image.at(3, px, py) = out.a;
  }
}

// Raw coloring's resolve: B = ln G (-inf where G = 0), A = 1.
inline void resolveTile(ImageF& image, const TileRect& rect) {
  for (int py = rect.y0; py <= rect.y1; ++py)
    for (int px = rect.x0; px <= rect.x1; ++px) {
      image.at(2, px, py) = logLane(image.at(1, px, py));
      image.at(3, px, py) = 1.0f;
    }
}

}  // namespace folar
