// The lookup tables the benchmarks read, built into or reused from the table cache
// ($FOLAR_CACHE_DIR, else ~/.cache/folar/lut-cache) without a log: the thesis defaults at
// sigma = 1 (raymap 512^2, LSM 256^2, ILSM 256^3), or whatever a request asks for.
#pragma once

#include <sstream>
#include <utility>

#include "folar_shader.h"
#include "lut_sampling.h"
#include "parallel.h"
#include "pipeline.h"
#include "tables.h"

namespace folar::bench {

inline TableSet cachedTables(TableRequest request) {
  request.quiet = true;
  std::ostringstream log;
  return ensureTables(defaultCacheDir(), request, log);
}

inline TableSet thesisTables() {
  TableRequest request;
  request.sigmas = {1.0};
  request.threads = defaultThreadCount();
  return cachedTables(request);
}

// A table set and its samplers at one fog density. Not copyable (the samplers read the set).
struct Samplers {
  TableSet tables;
  RaymapSampler raymap{tables.raymap};
  LsmSampler lsm;
  IlsmSampler ilsm;

  Samplers(TableSet set, double sigma)
      : tables(std::move(set)), lsm(tables.lsm, sigma), ilsm(tables.ilsm, sigma) {}
  Samplers(const Samplers&) = delete;
  Samplers& operator=(const Samplers&) = delete;
  FrameTables frame() const { return {&raymap, &lsm, &ilsm}; }
};

// The thesis tables with their samplers at sigma = 1, and the thesis variant's FOLAR scene on them
// with the thesis's laser (origin (-0.31, -0.252, 0), along +z): what the stage and fragment
// benchmarks share.
struct ThesisFolar : Samplers {
  FolarScene scene;

  ThesisFolar() : Samplers(thesisTables(), 1.0) {
    scene.sigma = 1.0f;
    scene.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
    scene.raymap = &raymap, scene.lsm = &lsm, scene.ilsm = &ilsm;
  }
};

}  // namespace folar::bench
