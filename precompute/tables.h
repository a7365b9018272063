// The table set a scene needs, built or reused from a cache folder.
//
// Each table is cached as <dir>/<kind>-<key>.exr, key = 64-bit FNV-1a hash (hex) of the header
// attributes that identify it (its parameters, and for LSM and ILSM the density samples), so
// changing a density rebuilds only the tables that depend on it. Files are written atomically; a
// cached file is validated on load, and an unusable one is rebuilt (and said so). A table is built
// under a lock on its entry (.<kind>-<key>.exr.lock beside it), so processes that need the same
// missing table build it once: the others wait, then load it.
#pragma once

#include <cstdint>
#include <functional>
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
  bool quiet = false;      // no progress lines
  std::string folderFlag;  // the flag that named the folder, for messages ("--tables-dir"); may be empty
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
// the working directory, nor a folder shared with other users such as /tmp): "" when none of the
// three is set, which ensureTables refuses naming them. Every command and benchmark takes
// --tables-dir (benchmarks: FOLAR_CACHE_DIR) to use another.
std::string defaultCacheDir();
// The variable defaultCacheDir() came from ("FOLAR_CACHE_DIR", "XDG_CACHE_HOME", "HOME"; "" if none).
std::string defaultCacheSource();

// The three table files a request reads (dir/<kind>-<key>.exr: ray-mapped textures, LSM, ILSM),
// whether they exist yet or not: inputs no output may overwrite.
std::vector<std::string> tableFiles(const std::string& dir, const TableRequest& request);
// What a render reads, for OutputFiles: the scene file, the table folder and its table files.
std::vector<std::string> renderInputs(const std::string& scene, const std::string& dir,
                                      const TableRequest& request);

// A table ensureTables is about to build (missing from the cache, or unusable): what it is, with
// its size, and its estimated work in the units of a render's --work-limit: the time of one
// density evaluation of the ray-map build (docs/reliability.md gives the measurements).
struct TableBuild {
  std::string what;  // "raymap 512^2 x 12 groups"
  int64_t work = 0;
};
// Sees the tables to be built before any of them is (it may throw to refuse the work).
using BuildCheck = std::function<void(const std::vector<TableBuild>&)>;

// Refuses (InputError naming flag, or the variable the default folder came from) a table folder
// that cannot be one: an empty name, a file, a symbolic link loop. Nothing is created.
void checkTableFolder(const std::string& dir, const std::string& flag);

// Builds or reuses every table of the request in dir (created when a table is built); reports
// each step on log. Refuses (InputError naming request.folderFlag, or the variable the default
// folder came from) an empty dir, a dir that is a file or a symbolic link loop, or one that
// cannot be created.
TableSet ensureTables(const std::string& dir, const TableRequest& request, std::ostream& log,
                      const BuildCheck& beforeBuilding = {});

}  // namespace folar
