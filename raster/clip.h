// Primitive clipping: a triangle in clip space against the near plane (w >= near) and the guard
// band (|x|, |y| <= kGuard w), Sutherland-Hodgman, into a convex polygon fanned into triangles.
//
// Nothing else is clipped: the rasterizer's bounding box and edge tests handle the screen edges,
// and the guard band only keeps fixed-point coordinates small (raster_limits.h).
#pragma once

#include <array>

#include "raster_limits.h"
#include "view.h"

namespace folar {

// A convex polygon of at most kMaxVertices vertices (a triangle clipped by five planes gains at
// most one vertex per plane).
struct ClipPolygon {
  static constexpr int kMaxVertices = 8;
  std::array<ClipVertex, kMaxVertices> v;
  int count = 0;
};

// Sutherland-Hodgman against w >= near. Returns 0 or 3..4 vertices.
ClipPolygon clipNear(const std::array<ClipVertex, 3>& triangle, double nearPlane);
// The same polygon clipped to the guard band; 0 or >= 3 vertices.
ClipPolygon clipGuardBand(const ClipPolygon& polygon);

// The triangles of a clipped quad: its two triangles (0 1 2 and 0 2 3) clipped and fanned from
// each polygon's first vertex, in that order.
struct ClippedTriangles {
  static constexpr int kMax = 2 * (ClipPolygon::kMaxVertices - 2);
  std::array<std::array<ClipVertex, 3>, kMax> t;
  int count = 0;
};
ClippedTriangles clipQuad(const std::array<ClipVertex, 4>& quad, double nearPlane);

}  // namespace folar
