// The lookup tables the benchmarks read, built into or reused from the table cache
// ($FOLAR_CACHE_DIR, else ~/.cache/folar/lut-cache) without a log: the thesis defaults at
// sigma = 1 (raymap 512^2, LSM 256^2, ILSM 256^3), or whatever a request asks for.
#pragma once

#include <sstream>

#include "parallel.h"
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

}  // namespace folar::bench
