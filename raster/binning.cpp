#include "binning.h"

namespace folar {

TileBins binTriangles(const std::vector<SetupTriangle>& triangles, const TileGrid& grid, int64_t maxEntries) {
  // Two passes over the triangles: count per tile, then fill; both in submission order.
  TileBins bins;
  bins.offsets.assign(grid.count() + 1, 0);
  auto forTiles = [&](const SetupTriangle& t, auto&& visit) {
    for (int ty = t.minY / kTileSize; ty <= t.maxY / kTileSize; ++ty)
      for (int tx = t.minX / kTileSize; tx <= t.maxX / kTileSize; ++tx) visit(int64_t(ty) * grid.tilesX + tx);
  };
  bins.triangles = static_cast<int64_t>(triangles.size());
  int64_t entries = 0;
  for (const SetupTriangle& t : triangles)
    entries +=
        int64_t(t.maxX / kTileSize - t.minX / kTileSize + 1) * (t.maxY / kTileSize - t.minY / kTileSize + 1);
  if (entries > maxEntries) {
    bins.all = true;
    bins.offsets.clear();
    return bins;
  }
  for (const SetupTriangle& t : triangles) forTiles(t, [&](int64_t tile) { ++bins.offsets[tile + 1]; });
  for (int64_t tile = 0; tile < grid.count(); ++tile) bins.offsets[tile + 1] += bins.offsets[tile];
  bins.indices.resize(bins.offsets.back());
  std::vector<int64_t> next(bins.offsets.begin(), bins.offsets.end() - 1);
  for (size_t i = 0; i < triangles.size(); ++i)
    forTiles(triangles[i], [&](int64_t tile) { bins.indices[next[tile]++] = static_cast<int32_t>(i); });
  return bins;
}

}  // namespace folar
