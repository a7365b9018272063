// Triangle setup: a clipped triangle snapped to fixed point, with its three edge functions as
// planes (value at the bounding box's first pixel centre and the steps per pixel in x and y) and
// its pixel bounding box. This struct is all the rasterizer sees of a triangle.
//
// Vertices snap to 2^-kSubPixelBits of a pixel (y down, pixel centres at +0.5). An edge function
// is E(p) = (b - a) x (p - a) for the edge from vertex a to b; a pixel is covered when all three
// are > 0, or == 0 on an edge that includes its ties (the top-left style rule: dy > 0, or dy == 0
// and dx < 0), so pixels on an edge two triangles share are covered exactly once. Stepping the
// planes is exact integer arithmetic: it decides what evaluating E at each pixel would.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "clip.h"
#include "raster_limits.h"
#include "scene.h"
#include "vertex_stage.h"
#include "view.h"

namespace folar {

using Int128 = __int128;

struct SetupTriangle {
  int64_t x[3], y[3];          // screen position * 2^kSubPixelBits, y down
  int64_t area;                // twice the signed area, > 0 after setup
  bool includeZero[3];         // tie rule per edge (edge i runs from vertex i+1 to i+2)
  ClipVertex v[3];             // clip vertices, for perspective-correct varyings
  int minX, maxX, minY, maxY;  // pixel bounding box (inclusive), clamped to the screen
  // Edge planes: E_i at pixel (minX, minY)'s centre, and its change per pixel step in x and y.
  Int128 edgeOrigin[3];
  int64_t edgeStepX[3], edgeStepY[3];
};
// False for a degenerate (zero-area) triangle or one that covers no pixel centre's box.
bool setupTriangle(const ClipVertex (&v)[3], int width, int height, SetupTriangle& out);

// Edge function values at pixel (px, py)'s centre, evaluated directly; covered if all are > 0 or
// == 0 on an included edge. (The rasterizer steps the planes instead; tests check both agree.)
struct Coverage {
  bool covered;
  int64_t e[3];
};
Coverage coverage(const SetupTriangle& t, int px, int py);

// Whether edge values e cover a pixel under the triangle's tie rule.
inline bool covers(const SetupTriangle& t, const Int128 (&e)[3]) {
  for (int i = 0; i < 3; ++i)
    if (e[i] < 0 || (e[i] == 0 && !t.includeZero[i])) return false;
  return true;
}

// Perspective-correct world position at a covered pixel with edge values e:
// barycentrics b_i = e_i / area, sum (b_i / w_i) P_i over sum b_i / w_i.
Vec3d interpolateWorld(const SetupTriangle& t, const int64_t (&e)[3]);
inline Vec3d interpolateWorld(const SetupTriangle& t, const Coverage& c) { return interpolateWorld(t, c.e); }

// A billboard's corners through the vertex stage, clipping and setup: the triangles the
// rasterizer covers (two, or a fan after clipping; none behind the eye).
std::vector<SetupTriangle> quadTriangles(const std::array<Vec3d, 4>& corners, const Projection& proj,
                                         double nearPlane);
// The same for a particle's quad facing the projection's own eye.
std::vector<SetupTriangle> billboardTriangles(const Particle& particle, const Projection& proj,
                                              double nearPlane);

// What a view's fragments need of a particle besides its triangles.
struct PreparedParticle {
  Vec3f center;
  float radius;
  Vec3f right, up;  // the quad's axes (the classic particle shader's u, v)
  // The view's eye is inside the particle: its quad is the enclosing quad at the near plane and
  // its fragments run the enclosing forms of the shaders (docs/method.md section 7.10).
  bool enclosesEye = false;
};

// Whether a particle's sphere contains the eye (distance to the centre below R).
bool enclosesEye(const Particle& particle, const Vec3f& eye);

// The quad a particle that encloses the eye is drawn with: in the plane at twice the near distance
// in front of the eye, covering the view's whole frustum (NDC [-1.25, 1.25]^2), counter-clockwise
// as seen from the eye, with the eye's right and up as its axes.
Billboard enclosingQuad(const Projection& proj, double nearPlane);

// A view's geometry after setup: its particles back to front as seen from the point the
// billboards face (a stable sort: equal distances keep the scene's order; engines sort once for
// the head's centre in stereo), and their triangles in that submission order.
struct ViewGeometry {
  std::vector<PreparedParticle> particles;
  std::vector<SetupTriangle> triangles;
  std::vector<int32_t> triangleParticle;  // index into particles, per triangle
};
ViewGeometry setupView(const Scene& scene, const View& view);

}  // namespace folar
