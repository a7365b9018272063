#include "clip.h"

namespace folar {

namespace {

// One clipping plane: keep where dist(v) >= 0.
template <class Dist>
ClipPolygon clipPlane(const ClipPolygon& in, Dist dist) {
  ClipPolygon out;
  for (int i = 0; i < in.count; ++i) {
    const ClipVertex& a = in.v[i];
    const ClipVertex& b = in.v[(i + 1) % in.count];
    const double da = dist(a), db = dist(b);
    if (da >= 0) out.v[out.count++] = a;
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out.v[out.count++] = {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.w + (b.w - a.w) * t,
                            a.world + (b.world - a.world) * t};
    }
  }
  return out;
}

}  // namespace

ClipPolygon clipNear(const std::array<ClipVertex, 3>& triangle, double nearPlane) {
  ClipPolygon poly;
  for (const ClipVertex& v : triangle) poly.v[poly.count++] = v;
  poly = clipPlane(poly, [&](const ClipVertex& v) { return v.w - nearPlane; });
  if (poly.count < 3) poly.count = 0;
  return poly;
}

ClipPolygon clipGuardBand(const ClipPolygon& polygon) {
  ClipPolygon poly = clipPlane(polygon, [](const ClipVertex& v) { return kGuard * v.w - v.x; });
  if (poly.count >= 3) poly = clipPlane(poly, [](const ClipVertex& v) { return kGuard * v.w + v.x; });
  if (poly.count >= 3) poly = clipPlane(poly, [](const ClipVertex& v) { return kGuard * v.w - v.y; });
  if (poly.count >= 3) poly = clipPlane(poly, [](const ClipVertex& v) { return kGuard * v.w + v.y; });
  if (poly.count < 3) poly.count = 0;
  return poly;
}

ClippedTriangles clipQuad(const std::array<ClipVertex, 4>& cv, double nearPlane) {
  ClippedTriangles out;
  for (const std::array<ClipVertex, 3>& tri :
       {std::array<ClipVertex, 3>{cv[0], cv[1], cv[2]}, std::array<ClipVertex, 3>{cv[0], cv[2], cv[3]}}) {
    const ClipPolygon near = clipNear(tri, nearPlane);
    if (near.count == 0) continue;
    const ClipPolygon poly = clipGuardBand(near);
    for (int k = 1; k + 1 < poly.count; ++k) out.t[out.count++] = {poly.v[0], poly.v[k], poly.v[k + 1]};
  }
  return out;
}

}  // namespace folar
