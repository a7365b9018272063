// Binning: the screen as kTileSize x kTileSize tiles, and per tile the triangles whose bounding
// box meets it, in submission order (back to front), so that a tile's worker blends every pixel's
// fragments in the same order whatever the thread count, and never looks at a triangle that
// cannot touch it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "raster_limits.h"
#include "setup.h"

namespace folar {

// A tile's pixel rectangle, inclusive.
struct TileRect {
  int x0, y0, x1, y1;
};

struct TileGrid {
  int width, height, tilesX, tilesY;
  TileGrid(int w, int h)
      : width(w),
        height(h),
        tilesX((w + kTileSize - 1) / kTileSize),
        tilesY((h + kTileSize - 1) / kTileSize) {}
  int64_t count() const { return int64_t(tilesX) * tilesY; }
  TileRect rect(int64_t tile) const {
    const int x0 = int(tile % tilesX) * kTileSize, y0 = int(tile / tilesX) * kTileSize;
    return {x0, y0, std::min(width, x0 + kTileSize) - 1, std::min(height, y0 + kTileSize) - 1};
  }
};

// Per-tile triangle lists, packed: tile t's triangle indices are indices[offsets[t] .. offsets[t+1]),
// ascending (submission order). When the lists would hold more than kMaxBinEntries entries (huge
// triangles times many tiles: 1 GiB), every tile instead lists every triangle (`all`), which the
// rasterizer's bounding-box test then filters: the same fragments in the same order, in bounded
// memory.
inline constexpr int64_t kMaxBinEntries = int64_t(1) << 28;
struct TileBins {
  std::vector<int64_t> offsets;
  std::vector<int32_t> indices;
  bool all = false;
  int64_t triangles = 0;
  // The range of list positions for a tile, and the triangle at a position.
  int64_t begin(int64_t tile) const { return all ? 0 : offsets[tile]; }
  int64_t end(int64_t tile) const { return all ? triangles : offsets[tile + 1]; }
  int32_t at(int64_t position) const { return all ? static_cast<int32_t>(position) : indices[position]; }
};
TileBins binTriangles(const std::vector<SetupTriangle>& triangles, const TileGrid& grid,
                      int64_t maxEntries = kMaxBinEntries);

}  // namespace folar
