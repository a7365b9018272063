// The table set a scene needs, built or reused from a cache folder.
//
// Each table is cached as <dir>/<kind>-<key>.exr, key = 64-bit FNV-1a hash (hex) of the header
// attributes that identify it (its parameters, and for LSM and ILSM the density samples), so
// changing a density rebuilds only the tables that depend on it. Files are written atomically; a
// cached file is validated on load, and an unusable one is rebuilt (and said so).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "build_options.h"
#include "lut.h"
#include "scene.h"

namespace folar {

struct TableRequest {
  RaymapParams raymap;
  LsmParams lsm;
  IlsmParams ilsm;             // ilsm.lsm is set from lsm by ensureTables
  std::vector<double> sigmas;  // densities the scene uses; empty = the whole density axis
  int threads = 1;
  bool quiet = false;  // no progress lines
};

struct TableSet {
  RaymapTable raymap;
  LsmTable lsm;
  IlsmTable ilsm;
  std::string raymapPath, lsmPath, ilsmPath;
  bool raymapReused = false, lsmReused = false, ilsmReused = false;
};

// The tables a scene needs: its fog's ray-mapped textures, its table resolutions, its density.
TableRequest tableRequestFor(const Scene& scene, int threads);

std::string cacheKey(const Attributes& identity);
// The table cache used when no folder is given: $FOLAR_CACHE_DIR if set, else
// $XDG_CACHE_HOME/folar/lut-cache, else $HOME/.cache/folar/lut-cache (never a path relative to
// the working directory). Every command and benchmark takes --tables-dir (benchmarks:
// FOLAR_CACHE_DIR) to use another.
std::string defaultCacheDir();

// Builds or reuses every table of the request in dir (created if missing); reports each step on log.
TableSet ensureTables(const std::string& dir, const TableRequest& request, std::ostream& log);

}  // namespace folar
