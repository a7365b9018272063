// Rasterization: a tile's binned triangles into fragment batches.
//
// For each triangle of the tile's bin, in submission order, the pixels of its bounding box inside
// the tile are visited row by row with the edge planes stepped incrementally (setup.h); a covered
// pixel gets its perspective-correct world position and its distance to the opaque background
// along the pixel's ray, and is dropped if it lies behind it (the depth test). Fragments of one
// particle are collected into batches of W; a batch is handed to the sink when full and when the
// particle changes, so each batch shares one particle and blends in submission order.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include "binning.h"
#include "setup.h"

namespace folar {

// Up to W fragments of one particle: pixel index (y * width + x), world position, and the
// distance from the eye to the background along the fragment's ray (+inf without one).
template <int W>
struct FragmentBatch {
  int count = 0;
  int32_t particle = -1;
  int32_t pixel[W];
  float x[W], y[W], z[W], bg[W];
};

// Rasterizes the bin of `tile` into batches for sink(const FragmentBatch<W>&); returns the
// number of fragments emitted.
template <int W, class Sink>
int64_t rasterizeTile(const ViewGeometry& geometry, const TileBins& bins, int64_t tile, const TileRect& rect,
                      const Projection& proj, const std::optional<Background>& background, Sink&& sink) {
  const Vec3d eye(proj.camera.position);
  FragmentBatch<W> batch;
  int64_t fragments = 0;
  auto flush = [&] {
    if (batch.count == 0) return;
    sink(static_cast<const FragmentBatch<W>&>(batch));
    fragments += batch.count;
    batch.count = 0;
  };
  for (int64_t b = bins.begin(tile); b < bins.end(tile); ++b) {
    const int32_t index = bins.at(b);
    const SetupTriangle& t = geometry.triangles[index];
    const int32_t particle = geometry.triangleParticle[index];
    if (particle != batch.particle) {
      flush();
      batch.particle = particle;
    }
    const int ax = std::max(t.minX, rect.x0), bx = std::min(t.maxX, rect.x1);
    const int ay = std::max(t.minY, rect.y0), by = std::min(t.maxY, rect.y1);
    if (ax > bx || ay > by) continue;
    Int128 row[3];
    for (int i = 0; i < 3; ++i)
      row[i] = t.edgeOrigin[i] + Int128(ax - t.minX) * t.edgeStepX[i] + Int128(ay - t.minY) * t.edgeStepY[i];
    for (int py = ay; py <= by; ++py) {
      Int128 e[3] = {row[0], row[1], row[2]};
      for (int px = ax; px <= bx; ++px) {
        if (covers(t, e)) {
          const int64_t e64[3] = {static_cast<int64_t>(e[0]), static_cast<int64_t>(e[1]),
                                  static_cast<int64_t>(e[2])};
          const Vec3d world = interpolateWorld(t, e64);
          // Depth test against the opaque background (none: every fragment passes, bg = +inf).
          double bg = INFINITY;
          bool visible = true;
          if (background) {
            const Vec3d toFrag = world - eye;
            const double distance = length(toFrag);
            bg = backgroundDistance(background, eye, toFrag / distance);
            visible = distance <= bg;
          }
          if (visible) {
            const int k = batch.count++;
            batch.pixel[k] = py * proj.width + px;
            batch.x[k] = float(world.x), batch.y[k] = float(world.y), batch.z[k] = float(world.z);
            batch.bg[k] = float(bg);
            if (batch.count == W) flush();
          }
        }
        for (int i = 0; i < 3; ++i) e[i] += t.edgeStepX[i];
      }
      for (int i = 0; i < 3; ++i) row[i] += t.edgeStepY[i];
    }
  }
  flush();
  return fragments;
}

}  // namespace folar
