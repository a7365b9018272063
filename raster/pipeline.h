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
//   shade         the fragment stage on a batch, dispatched per instruction set (shade.h:
//                 folar_shader.h and particle_shader.h compiled once per set)
//   blend         raw: add tau and L, resolve ln L; realistic: premultiplied over, back to front
//
// Each tile is owned by one worker from clear to resolve, so every pixel sees its fragments in
// the same order for any thread count, and neither the batch size nor the instruction set changes
// any bit (each lane is a pure function of its own fragment). No mipmaps, derivatives or 2x2 quads: the
// tables are read at level 0.
#pragma once

#include <cstdint>
#include <vector>

#include "binning.h"
#include "image_io.h"
#include "isa.h"
#include "lut_sampling.h"
#include "progress.h"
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

// How the rasterizer runs: the instruction set of the fragment kernels (raster/shade.h; Auto = the
// active set, core/isa.h). Scalar runs every fragment through the float reference shader, the
// "fast path off" switch; every set gives its bits (tested on the golden scenes). workLimit > 0
// refuses (InputError, before any shading or binning) a frame whose estimated fragments exceed it;
// progress, if given, advances by one per tile rendered (its total must be frameTiles(views)).
struct RasterSettings {
  Isa isa = Isa::Auto;
  int64_t workLimit = 0;
  Progress* progress = nullptr;
  int64_t maxBinEntries = kMaxBinEntries;  // binning.h; smaller only in tests of the fallback
};

// The number of tiles a frame of these views has (for a Progress over them).
int64_t frameTiles(const std::vector<View>& views);

// An upper estimate of the fragments a frame shades: per triangle after setup, the smaller of its
// area and its bounding box in pixels (the depth test can only remove some).
int64_t estimateFragments(const ViewGeometry& geometry);

// Renders the scene with FOLAR. Channels R, G, B, A: raw coloring (tau, L, ln L, 1) or realistic.
ImageF renderFolar(const Scene& scene, const FrameTables& tables, int threads, RenderStats* stats = nullptr,
                   const RasterSettings& settings = {});

// Renders several views of the scene with FOLAR (the FOLAR math uses each view's eye) in one
// job: the tiles of all views are shared among the workers, each tile owned by one worker, so
// the bits do not depend on the thread count. One image per view.
std::vector<ImageF> renderFolarViews(const Scene& scene, const std::vector<View>& views,
                                     const FrameTables& tables, int threads, RenderStats* stats = nullptr,
                                     const RasterSettings& settings = {});

// The classic particle fog (raster/particle_shader.h) through the same rasterizer, views and
// coloring: one image per view.
std::vector<ImageF> renderParticleViews(const Scene& scene, const std::vector<View>& views,
                                        const LsmSampler& lsm, int threads, RenderStats* stats = nullptr,
                                        const RasterSettings& settings = {});

}  // namespace folar
