// The software rasterizer: billboard particles through a GPU-like pipeline into a float RGBA
// framebuffer, shaded by the FOLAR fragment stage.
//
// A frame renders one or more views (the mono camera, or a head's two eyes): each view has its
// eye and projection and the point its billboards face (the eye itself, or the head's centre).
//
// Stages (each a function of explicit inputs): billboard quad facing the view's point -> vertex stage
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
#include "view.h"

namespace folar {

inline constexpr int kTileSize = 64;
inline constexpr int kSubPixelBits = 8;
inline constexpr int kFragmentBatch = 8;

// The quad of a particle facing a point: corners C +- R right +- R up, counter-clockwise as seen
// from facing.position, right and up perpendicular to (facing.position - C) (facing.up as the
// hint). The quad's own axes are returned too: they are the classic particle shader's (u, v).
struct Billboard {
  std::array<Vec3d, 4> corners;
  Vec3d right, up;
};
Billboard billboardQuad(const Particle& particle, const CameraBasis& facing);
inline std::array<Vec3d, 4> billboardCorners(const Particle& particle, const CameraBasis& facing) {
  return billboardQuad(particle, facing).corners;
}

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

// A billboard through the vertex stage, near-plane and guard-band clipping and setup: the
// triangles the rasterizer covers (two, or a fan after clipping; none behind the eye).
std::vector<SetupTriangle> quadTriangles(const std::array<Vec3d, 4>& corners, const Projection& proj, double nearPlane);
// The same for a particle's quad facing the projection's own eye.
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

// Renders several views of the scene with FOLAR (the FOLAR math uses each view's eye) in one
// job: the tiles of all views are shared among the workers, each tile owned by one worker, so
// the bits do not depend on the thread count. One image per view.
std::vector<ImageF> renderFolarViews(const Scene& scene, const std::vector<View>& views, const FrameTables& tables,
                                     int threads, RenderStats* stats = nullptr);

// The classic particle fog (raster/particle_shader.h) through the same rasterizer, views and
// coloring: one image per view.
std::vector<ImageF> renderParticleViews(const Scene& scene, const std::vector<View>& views, const LsmSampler& lsm,
                                        int threads, RenderStats* stats = nullptr);

}  // namespace folar
