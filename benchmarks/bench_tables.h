// The lookup tables the benchmarks read, built into or reused from the table cache
// ($FOLAR_CACHE_DIR, else ~/.cache/folar/lut-cache) without a log: the thesis defaults at
// sigma = 1 (raymap 512^2, LSM 256^2, ILSM 256^3), or whatever a request asks for.
#pragma once

#include <sstream>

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

// The thesis tables with their samplers at sigma = 1, and the thesis variant's FOLAR scene on them
// with the thesis's laser (origin (-0.31, -0.252, 0), along +z): what the stage and fragment
// benchmarks share. Not copyable (the scene points at the samplers).
struct ThesisFolar {
  TableSet tables = thesisTables();
  RaymapSampler raymap{tables.raymap};
  LsmSampler lsm{tables.lsm, 1.0};
  IlsmSampler ilsm{tables.ilsm, 1.0};
  FolarScene scene = makeScene();

  ThesisFolar() = default;
  ThesisFolar(const ThesisFolar&) = delete;
  ThesisFolar& operator=(const ThesisFolar&) = delete;
  FrameTables frame() const { return {&raymap, &lsm, &ilsm}; }

 private:
  FolarScene makeScene() const {
    FolarScene s;
    s.sigma = 1.0f;
    s.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
    s.raymap = &raymap, s.lsm = &lsm, s.ilsm = &ilsm;
    return s;
  }
};

}  // namespace folar::bench
