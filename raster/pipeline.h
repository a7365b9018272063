// The software rasterizer: billboard particles through a GPU-like pipeline into a float RGBA
// framebuffer, shaded by the FOLAR fragment stage.
//
// Stages (each a function of explicit inputs): billboard quad facing the eye -> vertex stage
// (clip position and the thesis's v2f varyings) -> near-plane clipping in clip space ->
// perspective divide and viewport -> fixed-point triangle setup (8 sub-pixel bits, pixel centres
// at +0.5, a consistent tie rule so shared edges are covered once) -> perspective-correct
// varyings -> fragment stage in batches of 8 -> depth test against the optional background ->
// blending, particles back to front. The screen is split into 64 x 64 tiles, each owned by one
// worker from start to finish, so every pixel sees its fragments in the same order for any thread
// count. No mipmaps, derivatives or 2x2 quads: the tables are read at level 0.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "image_io.h"
#include "lut_sampling.h"
#include "scene.h"

namespace folar {

inline constexpr int kTileSize = 64;
inline constexpr int kSubPixelBits = 8;
inline constexpr int kFragmentBatch = 8;

// A vertex after the vertex stage: clip position (x, y, w; w = view depth) and the world position.
struct ClipVertex {
  double x, y, w;
  Vec3d world;
};

// Clip-space projection of a world point for a camera (vertical field of view, aspect W/H).
struct Projection {
  CameraBasis camera;
  double focal;   // 1 / tan(fov_y / 2)
  double aspect;  // width / height
  int width, height;
  ClipVertex toClip(const Vec3d& world) const;
  // Unit direction of the ray from the eye through pixel (px, py)'s centre (row 0 at the top).
  Vec3d pixelDirection(int px, int py) const;
};

// Distance along the unit ray (eye, dir) to the opaque background plane; +inf without one, or
// when the plane is behind the eye or parallel to the ray.
double backgroundDistance(const std::optional<Background>& background, const Vec3d& eye, const Vec3d& dir);
Projection makeProjection(const Scene& scene);

// The quad of a particle facing the eye: corners C +- R right +- R up, counter-clockwise as seen
// from the eye, right and up perpendicular to (eye - C) (camera up as the hint).
std::array<Vec3d, 4> billboardCorners(const Particle& particle, const CameraBasis& camera);

// Sutherland-Hodgman against w >= near. Returns 0 or 3..4 vertices (a convex polygon).
std::vector<ClipVertex> clipNear(const std::array<ClipVertex, 3>& triangle, double nearPlane);

// A triangle in fixed-point screen space with its edge functions, ready to rasterize.
struct SetupTriangle {
  int64_t x[3], y[3];  // screen position * 2^kSubPixelBits, y down
  int64_t area;        // twice the signed area, > 0 after setup
  bool includeZero[3]; // tie rule per edge (edge i runs from vertex i+1 to i+2)
  ClipVertex v[3];
  int minX, maxX, minY, maxY;  // pixel bounding box (inclusive), clamped to the screen
};
// False for a degenerate (zero-area) triangle.
bool setupTriangle(const ClipVertex (&v)[3], int width, int height, SetupTriangle& out);

// Edge function values at pixel (px, py)'s centre; covered if all are > 0 or == 0 on an
// included edge.
struct Coverage {
  bool covered;
  int64_t e[3];
};
Coverage coverage(const SetupTriangle& t, int px, int py);

// A particle's billboard through the vertex stage, near-plane and guard-band clipping and setup:
// the triangles the rasterizer covers (two, or a fan after clipping; none behind the eye).
std::vector<SetupTriangle> billboardTriangles(const Particle& particle, const Projection& proj, double nearPlane);

// Perspective-correct world position at a covered pixel.
Vec3d interpolateWorld(const SetupTriangle& t, const Coverage& c);

// The tables a frame samples.
struct FrameTables {
  const RaymapSampler* raymap;
  const LsmSampler* lsm;
  const IlsmSampler* ilsm;
};

struct RenderStats {
  int64_t fragments = 0;  // fragments shaded (after the background depth test)
};

// Renders the scene with FOLAR. Channels R, G, B, A: raw coloring (tau, L, ln L, 1) or realistic.
ImageF renderFolar(const Scene& scene, const FrameTables& tables, int threads, RenderStats* stats = nullptr);

}  // namespace folar
