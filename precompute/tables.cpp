#include "tables.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <ostream>

#include "ilsm.h"
#include "lsm.h"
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

std::string defaultCacheDir() {
  auto env = [](const char* name) {
    const char* v = std::getenv(name);
    return v && *v ? std::string(v) : std::string();
  };
  if (const std::string dir = env("FOLAR_CACHE_DIR"); !dir.empty()) return dir;
  if (const std::string xdg = env("XDG_CACHE_HOME"); !xdg.empty()) return xdg + "/folar/lut-cache";
  if (const std::string home = env("HOME"); !home.empty()) return home + "/.cache/folar/lut-cache";
  return std::filesystem::temp_directory_path().string() + "/folar-lut-cache";
}

namespace {

Attributes withSamples(Attributes a, const SigmaSamples& s) {
  a.emplace_back("sigma.samples", joinInts(s.indices));
  return a;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Reuse path if it loads and validates; otherwise build, save and return the new table.
template <class Table, class Load, class Build>
Table reuseOrBuild(const std::string& path, const char* what, std::ostream& log, bool& reused, Load load,
                   Build build, void (*save)(const std::string&, const Table&)) {
  if (std::filesystem::exists(path)) {
    try {
      Table t = load(path);
      log << "reusing " << what << " " << path << "\n";
      reused = true;
      return t;
    } catch (const std::exception& e) {
      log << "cached " << what << " unusable (" << e.what() << "); rebuilding\n";
    }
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

TableSet ensureTables(const std::string& dir, const TableRequest& request, std::ostream& log) {
  std::filesystem::create_directories(dir);
  TableRequest r = request;
  r.ilsm.lsm = r.lsm;
  const SigmaSamples lsmSamples = sigmaSamplesFor(r.sigmas, r.lsm.resolution);
  const SigmaSamples ilsmSamples = sigmaSamplesFor(r.sigmas, r.ilsm.resolution);
  TableSet set;
  set.raymapPath = dir + "/raymap-" + cacheKey(describe(r.raymap)) + ".exr";
  set.lsmPath = dir + "/lsm-" + cacheKey(withSamples(describe(r.lsm), lsmSamples)) + ".exr";
  set.ilsmPath = dir + "/ilsm-" + cacheKey(withSamples(describe(r.ilsm), ilsmSamples)) + ".exr";

  set.raymap = reuseOrBuild<RaymapTable>(
      set.raymapPath, "ray-mapped textures", log, set.raymapReused,
      [&](const std::string& p) { return loadRaymap(p, r.raymap); },
      [&] {
        Progress progress("raymap", int64_t(12) * r.raymap.resolution * r.raymap.resolution, r.quiet);
        return buildRaymap(r.raymap, {r.threads, &progress});
      },
      saveRaymap);

  // The 2D model's rows in double, kept for the integrated model when the axes coincide.
  std::map<double, LsmRow> rows;
  set.lsm = reuseOrBuild<LsmTable>(
      set.lsmPath, "light scattering model", log, set.lsmReused,
      [&](const std::string& p) { return loadLsm(p, r.lsm, lsmSamples.indices); },
      [&] {
        Progress progress("lsm", static_cast<int64_t>(lsmSamples.indices.size()), r.quiet);
        return buildLsm(r.lsm, lsmSamples, {r.threads, &progress}, &rows);
      },
      saveLsm);

  set.ilsm = reuseOrBuild<IlsmTable>(
      set.ilsmPath, "integrated light scattering model", log, set.ilsmReused,
      [&](const std::string& p) { return loadIlsm(p, r.ilsm, ilsmSamples.indices); },
      [&] {
        Progress progress("ilsm", static_cast<int64_t>(ilsmSamples.indices.size()) * r.ilsm.resolution,
                          r.quiet);
        return buildIlsm(r.ilsm, ilsmSamples, {r.threads, &progress}, &rows);
      },
      saveIlsm);
  set.lsm.source = set.lsmPath;
  set.ilsm.source = set.ilsmPath;
  return set;
}

}  // namespace folar
