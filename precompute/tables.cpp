#include "tables.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>

#include "errors.h"
#include "ilsm.h"
#include "lsm.h"
#include "output_files.h"
#include "printable.h"
#include "raymap.h"
#include "table_sizing.h"

namespace folar {

std::string cacheKey(const Attributes& identity) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (const auto& [k, v] : identity) {
    const std::string value = std::to_string(v.index()) + ":" + attributeText(v);  // type and value
    for (const std::string* s : {&k, &value}) {
      for (unsigned char c : *s) h = (h ^ c) * 1099511628211ull;
      h = (h ^ 0xffu) * 1099511628211ull;  // separator
    }
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

TableRequest tableRequestFor(const Scene& scene, int threads) {
  TableRequest request;
  request.raymap.fog = scene.fog;
  const TableResolutions t = resolvedTables(scene);  // the file's, or sized to the scene
  request.raymap.resolution = t.raymap;
  request.lsm.resolution = t.lsm;
  request.ilsm.resolution = t.ilsm;
  request.sigmas = {scene.sigma};
  request.threads = threads;
  request.quiet = true;
  return request;
}

namespace {

std::string environment(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : std::string();
}

}  // namespace

std::string defaultCacheSource() {
  for (const char* name : {"FOLAR_CACHE_DIR", "XDG_CACHE_HOME", "HOME"})
    if (!environment(name).empty()) return name;
  return {};
}

std::string defaultCacheDir() {
  const std::string source = defaultCacheSource();
  if (source == "FOLAR_CACHE_DIR") return environment("FOLAR_CACHE_DIR");
  if (source == "XDG_CACHE_HOME") return environment("XDG_CACHE_HOME") + "/folar/lut-cache";
  if (source == "HOME") return environment("HOME") + "/.cache/folar/lut-cache";
  return {};
}

namespace {

Attributes withSamples(Attributes a, const SigmaSamples& s) {
  a.emplace_back("sigma.samples", joinInts(s.indices));
  return a;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// A request's table files and the density samples its LSM and ILSM hold.
struct Layout {
  TableRequest r;
  SigmaSamples lsmSamples, ilsmSamples;
  std::string raymapPath, lsmPath, ilsmPath;
};

Layout layoutOf(const std::string& dir, const TableRequest& request) {
  Layout l;
  l.r = request;
  l.r.ilsm.lsm = l.r.lsm;
  l.lsmSamples = sigmaSamplesFor(l.r.sigmas, l.r.lsm.resolution);
  l.ilsmSamples = sigmaSamplesFor(l.r.sigmas, l.r.ilsm.resolution);
  l.raymapPath = dir + "/raymap-" + cacheKey(describe(l.r.raymap)) + ".exr";
  l.lsmPath = dir + "/lsm-" + cacheKey(withSamples(describe(l.r.lsm), l.lsmSamples)) + ".exr";
  l.ilsmPath = dir + "/ilsm-" + cacheKey(withSamples(describe(l.r.ilsm), l.ilsmSamples)) + ".exr";
  return l;
}

// The work estimates, in the time of one density evaluation of the ray-map build (about 40 ns on
// 2 cores of the machine measured; docs/reliability.md). The ray map's is its count of density
// evaluations: 6 of the 12 groups are computed (the others mirrored), the texels inside the unit
// disc (pi / 2.5^2 of the square) each take ceil(2 h / step) samples of a chord of half-length h,
// whose mean over the disc is 2/3.
int64_t raymapWork(const RaymapParams& p) {
  const double texels = 6.0 * double(p.resolution) * p.resolution * (3.14159265358979 / 6.25);
  return static_cast<int64_t>(texels * (4.0 / 3.0 / p.step + 0.5));
}
// One LSM sample (x, sigma) with the default cells (Nc 30, M 1) and H = 10 iterations: 6000, scaled
// by the cells and iterations; measured at 250 us on 2 cores for the two rows of one density (each
// row on both threads: what a render needs), against 40 ns per ray-map density evaluation. Rows
// built one per thread (a precompute of every density) take 40 us: six times less than counted.
double lsmSampleWork(const LsmParams& p) {
  const double cells = double(2 * p.cells + 1) * (2 * p.cells + 1) * (2 * p.layers + 1);
  return 6000.0 * (cells * p.iterations) / (61.0 * 61.0 * 3.0 * 10.0);
}
int64_t lsmWork(const LsmParams& p, size_t rows) {
  return static_cast<int64_t>(lsmSampleWork(p) * double(rows) * p.resolution);
}
// One ILSM entry (x, lambda) of a density slice with 10 trapezoid sub-steps, measured at 130-150
// ns on 2 cores: 4, scaled by the sub-steps; plus the LSM row of each slice (at the LSM's
// resolution) unless the LSM is built alongside at the same resolution and lends its rows.
int64_t ilsmWork(const IlsmParams& p, size_t slices, bool rowsLent) {
  const double entries = double(slices) * p.resolution * p.resolution;
  const double rows = rowsLent ? 0.0 : double(slices) * p.lsm.resolution;
  return static_cast<int64_t>(entries * 4.0 * p.subSteps / 10.0 + rows * lsmSampleWork(p.lsm));
}

// The folder's name in messages: the flag, or the variable the default came from.
std::string folderName(const std::string& dir, const std::string& flag) {
  const std::string source = defaultCacheSource();
  const std::string named = flag.empty() ? std::string("the table folder") : flag;
  if (!source.empty() && dir == defaultCacheDir()) return named + " (by default from $" + source + ")";
  return named;
}

}  // namespace

void checkTableFolder(const std::string& dir, const std::string& flag) {
  namespace fs = std::filesystem;
  if (dir.empty()) {
    const std::string name = flag.empty() ? std::string("the table folder") : flag;
    if (defaultCacheDir().empty())
      throw InputError(name +
                       ": no folder for the lookup tables: none of FOLAR_CACHE_DIR, XDG_CACHE_HOME and HOME "
                       "is set (folar does not fall back to a folder shared with other users); set one, or "
                       "give " +
                       (flag.empty() ? std::string("a folder") : flag + " DIR"));
    throw InputError(name + ": the folder name is empty; give a folder (the default is " + defaultCacheDir() +
                     ")");
  }
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (ec && status.type() != fs::file_type::not_found)
    throw InputError(folderName(dir, flag) + " " + dir + ": " + ec.message());
  if (fs::exists(status) && !fs::is_directory(status))
    throw InputError(folderName(dir, flag) + " " + dir + ": is a file, not a folder");
}

namespace {

void createFolder(const std::string& dir, const std::string& flag) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(folderName(dir, flag) + " " + dir + ": cannot create the folder: " + ec.message());
}

// The table at path if it loads and validates (said on log); nothing if it is missing or
// unusable (the reason said on log).
template <class Table, class Load>
std::optional<Table> tryLoad(const std::string& path, const char* what, std::ostream& log, Load load) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    Table t = load(path);
    log << "reusing " << what << " " << path << "\n";
    EntryLock::removeIfUnheld(path);  // the lock file of a builder killed after its rename
    return t;
  } catch (const std::exception& e) {
    log << "cached " << what << " unusable (" << printable(e.what(), kMessageBytes) << "); rebuilding\n";
    return std::nullopt;
  }
}

// Builds the table under its entry's lock, unless another process built it meanwhile.
template <class Table, class Load, class Build>
Table buildLocked(const std::string& path, const char* what, std::ostream& log, bool& reused, Load load,
                  Build build, void (*save)(const std::string&, const Table&)) {
  const EntryLock lock(path, [&] {
    log << "waiting for another process building " << what << " " << path << "\n";
    log.flush();
  });
  if (std::optional<Table> t = tryLoad<Table>(path, what, log, load)) {
    reused = true;
    return std::move(*t);
  }
  const auto start = std::chrono::steady_clock::now();
  Table t = build();
  save(path, t);
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f", secondsSince(start));
  log << "built " << what << " " << path << " in " << seconds << " s\n";
  reused = false;
  return t;
}

}  // namespace

std::vector<std::string> tableFiles(const std::string& dir, const TableRequest& request) {
  const Layout l = layoutOf(dir, request);
  return {l.raymapPath, l.lsmPath, l.ilsmPath};
}

std::vector<std::string> renderInputs(const std::string& scene, const std::string& dir,
                                      const TableRequest& request) {
  std::vector<std::string> inputs = tableFiles(dir, request);
  inputs.insert(inputs.begin(), {scene, dir});
  return inputs;
}

TableSet ensureTables(const std::string& dir, const TableRequest& request, std::ostream& log,
                      const BuildCheck& beforeBuilding) {
  checkTableFolder(dir, request.folderFlag);
  const Layout l = layoutOf(dir, request);
  const TableRequest& r = l.r;
  TableSet set;
  set.raymapPath = l.raymapPath, set.lsmPath = l.lsmPath, set.ilsmPath = l.ilsmPath;
  const char *raymapWhat = "ray-mapped textures", *lsmWhat = "light scattering model",
             *ilsmWhat = "integrated light scattering model";
  auto loadRaymapFile = [&](const std::string& p) { return loadRaymap(p, r.raymap); };
  auto loadLsmFile = [&](const std::string& p) { return loadLsm(p, r.lsm, l.lsmSamples.indices); };
  auto loadIlsmFile = [&](const std::string& p) { return loadIlsm(p, r.ilsm, l.ilsmSamples.indices); };

  // What the cache holds already.
  std::optional<RaymapTable> raymap = tryLoad<RaymapTable>(set.raymapPath, raymapWhat, log, loadRaymapFile);
  std::optional<LsmTable> lsm = tryLoad<LsmTable>(set.lsmPath, lsmWhat, log, loadLsmFile);
  std::optional<IlsmTable> ilsm = tryLoad<IlsmTable>(set.ilsmPath, ilsmWhat, log, loadIlsmFile);
  set.raymapReused = raymap.has_value(), set.lsmReused = lsm.has_value(), set.ilsmReused = ilsm.has_value();

  // What is left to build, seen (and possibly refused) before any of it is built.
  std::vector<TableBuild> builds;
  const std::string n = std::to_string(r.raymap.resolution), m = std::to_string(r.lsm.resolution),
                    k = std::to_string(r.ilsm.resolution);
  if (!raymap) builds.push_back({"raymap " + n + "^2 x 12 groups", raymapWork(r.raymap)});
  if (!lsm)
    builds.push_back({"LSM " + m + "^2, " + std::to_string(l.lsmSamples.indices.size()) + " density rows",
                      lsmWork(r.lsm, l.lsmSamples.indices.size())});
  if (!ilsm)
    builds.push_back(
        {"ILSM " + k + "^3, " + std::to_string(l.ilsmSamples.indices.size()) + " density slices",
         ilsmWork(r.ilsm, l.ilsmSamples.indices.size(), !lsm && r.ilsm.resolution == r.lsm.resolution)});
  if (!builds.empty()) {
    if (beforeBuilding) beforeBuilding(builds);
    createFolder(dir, request.folderFlag);
  }

  if (!raymap)
    raymap = buildLocked<RaymapTable>(
        set.raymapPath, raymapWhat, log, set.raymapReused, loadRaymapFile,
        [&] {
          Progress progress("raymap", int64_t(12) * r.raymap.resolution * r.raymap.resolution, r.quiet);
          return buildRaymap(r.raymap, {r.threads, &progress});
        },
        saveRaymap);
  // The 2D model's rows in double, kept for the integrated model when the axes coincide.
  std::map<double, LsmRow> rows;
  if (!lsm)
    lsm = buildLocked<LsmTable>(
        set.lsmPath, lsmWhat, log, set.lsmReused, loadLsmFile,
        [&] {
          Progress progress("lsm", static_cast<int64_t>(l.lsmSamples.indices.size()), r.quiet);
          return buildLsm(r.lsm, l.lsmSamples, {r.threads, &progress}, &rows);
        },
        saveLsm);
  if (!ilsm)
    ilsm = buildLocked<IlsmTable>(
        set.ilsmPath, ilsmWhat, log, set.ilsmReused, loadIlsmFile,
        [&] {
          Progress progress("ilsm", static_cast<int64_t>(l.ilsmSamples.indices.size()) * r.ilsm.resolution,
                            r.quiet);
          return buildIlsm(r.ilsm, l.ilsmSamples, {r.threads, &progress}, &rows);
        },
        saveIlsm);
  set.raymap = std::move(*raymap);
  set.lsm = std::move(*lsm);
  set.ilsm = std::move(*ilsm);
  set.lsm.source = set.lsmPath;
  set.ilsm.source = set.ilsmPath;
  return set;
}

}  // namespace folar
