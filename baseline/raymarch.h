// The thesis's ray-casting baseline (docs/method.md section 5, thesis 3.5).
//
// Per pixel: samples at t_i = i * step along the ray from the eye, i = 0 .. floor(distance / step)
// (render distance 5, or the opaque background if nearer), accumulated in order of i:
// sigma_i = sum over particles of sigma * Density((x_i - C_j) / R_j);
// tau_i = tau_{i-1} + (sigma_{i-1} + sigma_i) / 2 * step; T_i = exp(-tau_i);
// L += sigma_i * L_sigma(x_i) * T_i * step, x_i = distance of the sample from the laser line, and
// no in-scatter where laser-space z < 0 (the laser is a half-line). Density is core/'s, the same
// code the FOLAR fragment stage calls.
#pragma once

#include "image_io.h"
#include "lut_sampling.h"
#include "progress.h"
#include "scene.h"
#include "view.h"

namespace folar {

struct RaymarchSettings {
  double step = 0.01;
  double renderDistance = 5.0;
  bool skipEmptySpace = true;  // same bits either way (tested); false marches every sample
  // > 0: refuse (InputError, before marching) a frame whose estimated density evaluations (samples
  // times particles) exceed it. progress, if given, advances by one per image row.
  int64_t workLimit = 0;
  Progress* progress = nullptr;
};

// An estimate of the density evaluations (a sample's position times each particle) a frame of
// these views costs, from the occupied samples of up to 64 x 64 rays per view (fewer with many
// particles: at most about 1e7 ray-particle tests) scaled to its pixels.
int64_t estimateRaymarchWork(const Scene& scene, const std::vector<View>& views,
                             const RaymarchSettings& settings);

// One ray's result.
struct MarchResult {
  float tau, L;
  int64_t evaluated;  // samples whose density was evaluated
};

// Marches one ray (unit direction dir from eye) through the scene's particles.
MarchResult marchRay(const Scene& scene, const LsmSampler& lsm, const Vec3d& eye, const Vec3d& dir,
                     double maxDistance, const RaymarchSettings& settings);

struct RaymarchStats {
  int64_t samples = 0;  // density samples evaluated (all particles at one position count once)
};

// Renders the scene by ray marching: the same channels as renderFolar (raw or realistic).
ImageF renderRaymarch(const Scene& scene, const LsmSampler& lsm, const RaymarchSettings& settings,
                      int threads, RaymarchStats* stats = nullptr);

// Renders several views (core/view.h; each marches from its own eye through its own
// pixels) in one job: the rows of all views are shared among the workers. One image per view.
std::vector<ImageF> renderRaymarchViews(const Scene& scene, const std::vector<View>& views,
                                        const LsmSampler& lsm, const RaymarchSettings& settings, int threads,
                                        RaymarchStats* stats = nullptr);

}  // namespace folar
