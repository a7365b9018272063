// The software rasterizer: billboard particles through a GPU-like pipeline into a float RGBA
// framebuffer, shaded by the FOLAR fragment stage or the classic particle fog.
//
// A frame renders one or more views (the mono camera, or a head's two eyes): each view has its
// eye and projection and the point its billboards face (the eye itself, or the head's centre).
// The stages, each a function of explicit inputs with its own header (docs/architecture.md):
//
//   vertex_stage  particle -> billboard quad facing the view's point -> clip vertices
//   clip          near plane and guard band -> triangles (a fan per clipped half of the quad)
//   setup         fixed point (8 sub-pixel bits), edge planes, bounding box; particles back to front
//   binning       per 64 x 64 tile, the triangles that can touch it, in submission order
//   rasterize     a tile's triangles -> fragment batches (world position, background distance)
//   shade         the fragment stage on a batch's lanes (folar_shader.h, particle_shader.h)
//   blend         raw: add tau and L, resolve ln L; realistic: premultiplied over, back to front
//
// Each tile is owned by one worker from clear to resolve, so every pixel sees its fragments in
// the same order for any thread count, and the batch width does not change any bit (each lane is
// a pure function of its own fragment). No mipmaps, derivatives or 2x2 quads: the tables are read
// at level 0.
#pragma once

#include <cstdint>
#include <vector>

#include "image_io.h"
#include "lut_sampling.h"
#include "raster_limits.h"
#include "scene.h"
#include "setup.h"
#include "vertex_stage.h"
#include "view.h"

namespace folar {

// The tables a frame samples.
struct FrameTables {
  const RaymapSampler* raymap;
  const LsmSampler* lsm;
  const IlsmSampler* ilsm;
};

struct RenderStats {
  int64_t fragments = 0;  // fragments shaded (after the background depth test)
};

// How the rasterizer runs: the fragment batch width (lanes shaded at once). 1 is the scalar path,
// every fragment through the float reference shader; kFragmentBatch the vector path. Both give
// the same bits (tested on the golden scenes).
struct RasterSettings {
  int batchWidth = kFragmentBatch;  // 1 or kFragmentBatch
};

// Renders the scene with FOLAR. Channels R, G, B, A: raw coloring (tau, L, ln L, 1) or realistic.
ImageF renderFolar(const Scene& scene, const FrameTables& tables, int threads, RenderStats* stats = nullptr,
                   const RasterSettings& settings = {});

// Renders several views of the scene with FOLAR (the FOLAR math uses each view's eye) in one
// job: the tiles of all views are shared among the workers, each tile owned by one worker, so
// the bits do not depend on the thread count. One image per view.
std::vector<ImageF> renderFolarViews(const Scene& scene, const std::vector<View>& views, const FrameTables& tables,
                                     int threads, RenderStats* stats = nullptr, const RasterSettings& settings = {});

// The classic particle fog (raster/particle_shader.h) through the same rasterizer, views and
// coloring: one image per view.
std::vector<ImageF> renderParticleViews(const Scene& scene, const std::vector<View>& views, const LsmSampler& lsm,
                                        int threads, RenderStats* stats = nullptr, const RasterSettings& settings = {});

}  // namespace folar
