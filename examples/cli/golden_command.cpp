// folar golden: a self-contained golden set for checking a port (docs/porting.md): the scene files
// (every number in round-trip form), the images (FOLAR raw and realistic, the ray-march
// reference; stereo scenes as both eyes side by side), the tables or the command that builds them,
// manifest.json (per file: sha256, what it is, the scene and tables it came from; the tolerance
// tiers a port should use) and a README. tests/golden is such a set (--no-tables).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_util.h"
#include "commands.h"
#include "errors.h"
#include "golden_set.h"
#include "image_io.h"
#include "lut.h"
#include "lut_sampling.h"
#include "methods.h"
#include "output_files.h"
#include "parallel.h"
#include "render_metadata.h"
#include "version.h"
#include "view.h"

namespace folar::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string vec(const Vec3d& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }

// A built-in golden scene: the thesis's Group 1-3 view (docs/method.md section 6) at sigma 1, in
// mono or through the headset preset's eyes, with FOLAR's thesis variant or (the "-plus" scenes)
// its plus variant (docs/method.md section 8).
struct GoldenSpec {
  std::string group;
  Vec3d view, up;
  bool stereo, plus = false;
};
const GoldenSpec kGoldenScenes[] = {
    {"group1-sigma1", {0, -0.851, -0.526}, {0, -0.526, -0.851}, false},
    {"group1-sigma1-stereo-headset", {0, -0.851, -0.526}, {0, -0.526, -0.851}, true},
    {"group2-sigma1", {0.577, -0.577, 0.577}, {0.408, 0.816, 0.408}, false},
    {"group3-sigma1", {0, 0, -1}, {0, 1, 0}, false},
    {"group1-sigma1-plus", {0, -0.851, -0.526}, {0, -0.526, -0.851}, false, true},
    {"group2-sigma1-plus", {0.577, -0.577, 0.577}, {0.408, 0.816, 0.408}, false, true},
    {"group3-sigma1-plus", {0, 0, -1}, {0, 1, 0}, false, true}};

// The scene file of a spec: every number written so that it reads back to the same double (the
// camera 1.73 from the particle along -normalize(view), as the thesis places it).
std::string sceneText(const GoldenSpec& g, int size, int tables) {
  const Vec3d position = normalize(g.view) * -1.73;
  const std::string n = std::to_string(size), t = std::to_string(tables);
  std::string s = "{\n";
  s += "  \"camera\": {\"position\": " + vec(position) + ", \"direction\": " + vec(g.view) + ",\n";
  s += "             \"up\": " + vec(g.up) + ", \"fov_y_deg\": 60, \"width\": " + n + ", \"height\": " + n +
       ", \"near\": 0.01},\n";
  s += "  \"fog\": {\"sigma\": 1, \"alpha\": 1, \"s0\": 1, \"v0\": [0, 0, 0], \"intensity\": 1, \"color\": "
       "[0.800000012, "
       "0.800000012, 0.800000012], \"opacity\": 1},\n";
  s += "  \"laser\": {\"origin\": [-0.31, -0.252, 0], \"direction\": [0, 0, 1], \"color\": [1, 0.100000001, "
       "0.100000001]},\n";
  s += "  \"particles\": [{\"center\": [0, 0, 0], \"size\": 2}],\n";
  s += "  \"coloring\": \"raw\",\n";
  s += g.plus ? "  \"folar\": {\"variant\": \"plus\"},\n"
              : "  \"folar\": {\"midpoint\": \"fragment\", \"attenuation\": \"scaled\"},\n";
  if (g.stereo)
    s += "  \"stereo\": {\"ipd\": 0.064, \"fov_deg\": \"headset\", \"width\": " + n + ", \"height\": " + n +
         ", \"billboard_facing\": \"eye\"},\n";
  s += "  \"tables\": {\"raymap_res\": " + t + ", \"lsm_res\": " + t + ", \"ilsm_res\": " + t + "}\n}\n";
  return s;
}

// The tolerance tiers a port should use (docs/porting.md measures them on llvmpipe): "exact" for a
// port that interpolates in the shader in the reference's order (the same bits), "port" for an
// engine's hardware filtering and rasterization (per channel: tau, L, ln L).
json tiers() {
  return {{"exact", {{"fail", 0.0}, {"warn", 0.0}}},
          {"port",
           {{"fail", 1e-6},
            {"warn", 1e-6},
            {"failpercent", 1.0},
            {"warnpercent", 5.0},
            {"channels",
             {{"R", {{"failrelative", 1e-3}, {"warnrelative", 1e-4}}},
              {"G", {{"failrelative", 5e-2}, {"warnrelative", 2e-3}, {"fail", 1e-4}}},
              {"B", {{"fail", 5e-2}, {"warn", 2e-3}}},
              {"A", {{"fail", 0.0}}}}}}}};
}

// Puts a written set in place so that a reader never sees a manifest that does not describe the
// files beside it: the old manifest goes first (a reader then finds no manifest and refuses),
// then every file is renamed into place, then the files the old manifest listed and the new one
// does not are removed (files the set never listed, such as a HISTORY.md, stay), and the new
// manifest comes last.
void replaceSet(const std::string& out, OutputFiles& files, OutputFiles& manifest, const json& newFiles) {
  const fs::path old = fs::path(out) / "manifest.json";
  std::vector<std::string> stale;
  if (fs::exists(old)) {
    try {
      const GoldenManifest previous = readManifest(old.string());
      for (const auto& [path, entry] : previous.files) {
        bool kept = path == "README.md";
        for (const json& f : newFiles) kept = kept || f["path"] == path;
        if (!kept) stale.push_back(path);
      }
    } catch (const InputError&) {
      // Not a manifest this version can read: its files are left alone.
    }
    fs::remove(old);
  }
  files.commit();
  for (const std::string& path : stale) {
    std::error_code ec;
    if (fs::is_regular_file(fs::path(out) / path, ec)) fs::remove(fs::path(out) / path, ec);
  }
  manifest.commit();
}

}  // namespace

CLI::App* GoldenCommand::add(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("golden", "Write a self-contained golden set for checking a port (docs/porting.md)");
  cmd->add_option("--out", out, "Folder of the golden set")->required();
  cmd->add_option("--size", size, "Image width and height of the built-in scenes")
      ->check(CLI::Range(8, 1024))
      ->capture_default_str();
  cmd->add_option("--tables-res", tablesRes, "Table resolution (all three) of the built-in scenes")
      ->check(rangeOf(limits::kIlsmResolution))
      ->capture_default_str();
  cmd->add_option("--scenes", scenes,
                  "Scene files to use instead of the built-in Groups 1-3 (copied as they are)");
  cmd->add_flag("--no-tables", noTables,
                "Write the command that builds the tables instead of the table files");
  addThreadsOption(*cmd, threads);
  addCommonOptions(*cmd, common, true);
  return cmd;
}

int GoldenCommand::run() const {
  const std::string isa = common.applyIsa();
  const int workers = resolveThreads(threads);
  std::ostream& log = common.info();
  // The scene files: the built-in specs, or the given files as they are.
  std::vector<std::pair<std::string, std::string>> sceneFiles;  // name, text
  if (scenes.empty()) {
    for (const GoldenSpec& g : kGoldenScenes)
      sceneFiles.emplace_back(g.group + "-" + std::to_string(size), sceneText(g, size, tablesRes));
  } else {
    for (const std::string& path : scenes)
      sceneFiles.emplace_back(fs::path(path).stem().string(), readFileBytes(path));
  }
  // Every output claimed before any work (inputs: the given scene files).
  OutputFiles outputs(scenes);
  std::vector<std::string> claimed;
  auto claim = [&](const std::string& relative) {
    const std::string p = (fs::path(out) / relative).string();
    outputs.claim("--out", p);
    claimed.push_back(relative);
    return p;
  };
  struct Job {
    std::string name, scenePath, text;
    Scene scene;
  };
  std::vector<Job> jobs;
  for (const auto& [name, text] : sceneFiles) {
    Job j{name, claim(name + ".json"), text, parseScene(text, name + ".json")};
    jobs.push_back(std::move(j));
  }
  const std::string readmePath = claim("README.md");
  // The manifest is claimed apart and put in place last (after every file it describes).
  OutputFiles manifestOutput(scenes);
  const std::string manifestPath = (fs::path(out) / "manifest.json").string();
  manifestOutput.claim("--out", manifestPath);
  json files = json::array();
  json tableInfo = json::object(), tableChecksums = json::object();
  std::string tablesDir = (fs::path(out) / "tables").string();
  if (noTables) tablesDir = defaultCacheDir();
  for (Job& j : jobs) {
    outputs.writeText(j.scenePath, j.text);
    files.push_back({{"path", j.name + ".json"}, {"kind", "scene"}, {"description", "the scene file"}});
    const TableRequest request = tableRequestFor(j.scene, workers);
    const TableSet set = ensureTables(tablesDir, request, common.detail());
    const RaymapSampler raymap(set.raymap);
    const LsmSampler lsm(set.lsm, j.scene.sigma);
    const IlsmSampler ilsm(set.ilsm, j.scene.sigma);
    const std::vector<std::string> keys = {fs::path(set.raymapPath).filename().string(),
                                           fs::path(set.lsmPath).filename().string(),
                                           fs::path(set.ilsmPath).filename().string()};
    tableInfo[j.name] = {
        {"files", keys},
        {"command", "folar precompute --out tables --raymap-res " +
                        std::to_string(request.raymap.resolution) + " --lsm-res " +
                        std::to_string(request.lsm.resolution) + " --ilsm-res " +
                        std::to_string(request.ilsm.resolution) + " --sigma " + num(j.scene.sigma)}};
    for (const std::string& p : {set.raymapPath, set.lsmPath, set.ilsmPath})
      tableChecksums[fs::path(p).filename().string()] = dataChecksum(readExr(p));
    // The tables are written by ensureTables into the set's tables/ (atomically, as any cache).
    if (!noTables)
      for (const std::string& k : keys)
        if (std::find(claimed.begin(), claimed.end(), "tables/" + k) == claimed.end()) {
          claimed.push_back("tables/" + k);
          files.push_back({{"path", "tables/" + k},
                           {"kind", "table"},
                           {"description", "lookup table (docs/lut-format.md)"}});
        }
    std::vector<View> views;
    if (j.scene.stereo) {
      const auto eyes = stereoViews(j.scene);
      views = {eyes[0], eyes[1]};
    } else {
      views = {monoView(j.scene)};
    }
    struct Variant {
      std::string suffix, description;
      Method method;
      ColoringMode coloring;
    };
    const Variant variants[] = {
        {"", "FOLAR, raw coloring (R = tau, G = L, B = ln L, A = 1)", Method::Folar, ColoringMode::Raw},
        {"-realistic", "FOLAR, realistic coloring (premultiplied RGBA)", Method::Folar,
         ColoringMode::Realistic},
        {"-raymarch", "the ray-march reference (step 0.01), raw coloring", Method::Raymarch,
         ColoringMode::Raw}};
    for (const Variant& v : variants) {
      Scene s = j.scene;
      s.coloring = v.coloring;
      std::vector<ImageF> images = renderViews(s, views, v.method, {&raymap, &lsm, &ilsm}, 0.01, workers);
      const ImageF image = views.size() == 2 ? sideBySide(images[0], images[1]) : std::move(images[0]);
      const std::string file = j.name + v.suffix + ".exr";
      const std::string path = claim(file);
      RenderInfo info;
      info.sceneText = j.text;
      info.scenePath = j.name + ".json";
      info.method = methodName(v.method);
      info.coloring = v.coloring;
      info.layout = views.size() == 2 ? "stereo side by side: left eye | right eye" : "mono";
      info.tables = keys;
      info.views = views;
      info.nearPlane = s.nearPlane;
      outputs.writeExr(path, image, renderAttributes(info, /*reproducible=*/true));
      files.push_back({{"path", file},
                       {"kind", "image"},
                       {"description", v.description + (views.size() == 2 ? ", both eyes side by side" : "")},
                       {"scene", j.name + ".json"},
                       {"method", methodName(v.method)},
                       {"tables", keys}});
      log << "golden " << file << "\n";
    }
  }
  // README of the set.
  std::ostringstream readme;
  readme
      << "# A golden set of folar\n\n"
      << "Made by `folar golden" << (noTables ? " --no-tables" : "") << " --size " << size << " --tables-res "
      << tablesRes << "` (the version and commit are in manifest.json). For each scene file `NAME.json`:\n\n"
      << "- `NAME.exr`: FOLAR, raw coloring (R = tau, G = L, B = ln L, -inf where L = 0, A = 1);\n"
      << "- `NAME-realistic.exr`: FOLAR, realistic coloring (premultiplied RGBA);\n"
      << "- `NAME-raymarch.exr`: the ray-march reference (step 0.01), raw coloring.\n\n"
      << "Scenes named `*-plus` render FOLAR's plus variant (`\"folar\": {\"variant\": \"plus\"}`, "
         "docs/method.md "
         "section 8 of the source); the others its thesis variant. The GLSL port renders the thesis variant "
         "only.\n\n"
      << "Stereo scenes hold both eyes side by side (left | right). Every image carries its scene, camera "
         "matrices and table files in its header. `manifest.json` lists each file with its SHA-256 and the "
         "tolerance tiers a port should meet: `exact` (the same bits, for a port that interpolates in the "
         "shader in the reference's order) and `port` (hardware filtering and rasterization).\n\n"
      << "To check a port: render each scene with it, then\n\n"
      << "    folar compare --manifest manifest.json --tier port PORT/NAME.exr ...\n\n"
      << (noTables
              ? "The tables are not in the set; build them with the command in manifest.json (`tables`), "
                "e.g. `folar precompute --out tables --raymap-res 64 --lsm-res 64 --ilsm-res 64 --sigma 1`.\n"
              : "The tables used are in `tables/` (docs/lut-format.md).\n");
  outputs.writeText(readmePath, readme.str());
  // Hashes of everything but the manifest and README, once written (the temporaries hold them).
  for (json& f : files) {
    const std::string p = (fs::path(out) / f["path"].get<std::string>()).string();
    f["sha256"] = sha256Of(f["kind"] == "table" ? p : outputs.temporaryOf(p));
  }
  const json manifest = {{"generator", std::string("folar ") + kFolarVersion + " (" + kFolarCommit + ")"},
                         {"isa", isa},
                         {"size", size},
                         {"tables", tableInfo},
                         {"tableChecksums", tableChecksums},
                         {"tiers", tiers()},
                         {"files", files}};
  manifestOutput.writeText(manifestPath, manifest.dump(2) + "\n");
  replaceSet(out, outputs, manifestOutput, files);
  log << "wrote " << out << ": " << files.size() << " files and manifest.json\n";
  return 0;
}

}  // namespace folar::cli
