// folar golden: a self-contained golden set for checking a port (docs/porting.md): the scene files
// (every number in round-trip form), the images (FOLAR raw and realistic, the ray-march
// reference; stereo scenes as both eyes side by side), each image's per-pixel ranges for the port
// tier, the tables or the command that builds them, the changes of the bits (CHANGES.md),
// manifest.json (per file: sha256, what it is, the scene and tables it came from, the version that
// last changed it; the tolerance tiers a port should use) and a README. tests/golden is such a
// set (--no-tables).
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
#include "port_tier.h"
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

// The thesis's common scene (docs/method.md section 6): one particle of size 2 at the origin, the
// laser from (-0.31, -0.252, 0) along +z.
const char* const kThesisParticle = R"([{"center": [0, 0, 0], "size": 2}])";
const char* const kThesisLaser =
    R"({"origin": [-0.31, -0.252, 0], "direction": [0, 0, 1], "color": [1, 0.100000001, 0.100000001]})";

// A built-in golden scene: the thesis's common scene seen along a Group 1-3 view (docs/method.md
// section 6) at sigma 1, in mono or through the headset preset's eyes, with FOLAR's thesis variant
// or its plus variant (docs/method.md section 8); or a scene beyond it that shows one thing a port
// must get right (what).
struct GoldenSpec {
  std::string group;
  Vec3d view, up;
  bool stereo = false, plus = false;
  double distance = 1.73;  // of the camera from the origin, along -view
  double sigma = 1;
  std::string particles = kThesisParticle, laser = kThesisLaser;
  std::string background;  // a "background" object, or none
  bool thesisAttenuation = false;
  const char* what = "";
};
constexpr Vec3d kGroup1View{0, -0.851, -0.526}, kGroup1Up{0, -0.526, -0.851};
constexpr Vec3d kGroup2View{0.577, -0.577, 0.577}, kGroup2Up{0.408, 0.816, 0.408};
constexpr Vec3d kGroup3View{0, 0, -1}, kGroup3Up{0, 1, 0};
// The built-in scenes, in the set's order.
const std::vector<GoldenSpec>& goldenScenes() {
  static const std::vector<GoldenSpec> specs = [] {
    std::vector<GoldenSpec> v;
    auto add = [&](const char* group, const Vec3d& view, const Vec3d& up,
                   const char* what = "") -> GoldenSpec& {
      GoldenSpec g;
      g.group = group, g.view = view, g.up = up, g.what = what;
      v.push_back(g);
      return v.back();
    };
    add("group1-sigma1", kGroup1View, kGroup1Up);
    add("group1-sigma1-stereo-headset", kGroup1View, kGroup1Up).stereo = true;
    add("group2-sigma1", kGroup2View, kGroup2Up);
    add("group3-sigma1", kGroup3View, kGroup3Up);
    add("group1-sigma1-plus", kGroup1View, kGroup1Up).plus = true;
    add("group2-sigma1-plus", kGroup2View, kGroup2Up).plus = true;
    add("group3-sigma1-plus", kGroup3View, kGroup3Up).plus = true;
    add("group1-inside-sigma1", kGroup1View, kGroup1Up,
        "the eye inside the particle: the enclosing quad and form (docs/method.md section 7.10)")
        .distance = 0.5;
    GoldenSpec& insidePlus = add("group1-inside-sigma1-plus", kGroup1View, kGroup1Up,
                                 "the eye inside the particle with the plus variant");
    insidePlus.plus = true, insidePlus.distance = 0.5;
    add("group2-background-sigma1", kGroup2View, kGroup2Up,
        "a background plane through the particle: the depth test, the lit range cut at the plane, the "
        "realistic "
        "background colour (docs/method.md sections 4 step 6 and 7.7)")
        .background =
        R"({"point": [0, -0.2, 0], "normal": [-0.408, 0.908, 0.092], "color": [0.1, 0.2, 0.3]})";
    add("group1-overlap-sigma1", kGroup1View, kGroup1Up,
        "four overlapping particles of different sizes: billboard edges, the back-to-front order, blending")
        .particles = R"([{"center": [0, 0, 0], "size": 2}, {"center": [0.3, 0.1, -0.2], "size": 1.2}, )"
                     R"({"center": [-0.4, 0, 0.3], "size": 0.8}, {"center": [0.5, -0.3, 0.1], "size": 0.9}])";
    GoldenSpec& scaled =
        add("group1-sigma2.5-radius1.5", kGroup1View, kGroup1Up,
            "sigma 2.5 (between two density samples) and radius 1.5: tau = sigma R tau_n and "
            "every normalisation by R (docs/method.md sections 1 and 4 step 4)");
    scaled.distance = 2.595, scaled.sigma = 2.5, scaled.particles = R"([{"center": [0, 0, 0], "size": 3}])";
    scaled.laser =
        R"({"origin": [-0.465, -0.378, 0], "direction": [0, 0, 1], "color": [1, 0.100000001, 0.100000001]})";
    add("group3-sigma10", kGroup3View, kGroup3Up,
        "dense fog seen along the laser: lit ranges on one side of the laser's nearest point whose increase "
        "of "
        "the ILSM is small, where Q must be the non-negative increase with expm1 (docs/method.md sections 4 "
        "step "
        "10 and 7.4)")
        .sigma = 10;
    add("group3-thesis-attenuation-sigma1", kGroup3View, kGroup3Up,
        "the thesis's attenuation exp(-sigma lambda_max) (docs/method.md section 4 step 10)")
        .thesisAttenuation = true;
    add("group1-grazing-laser-sigma1", kGroup1View, kGroup1Up,
        "a laser grazing the particle, 0.85 R from its centre and not along z: the laser frame's rotation, "
        "chords "
        "that barely reach the beam, the half-line's origin outside the fog")
        .laser =
        R"({"origin": [-1.3, -0.43, -0.733], "direction": [1, 0.02, -0.01], "color": [1, 0.100000001, 0.100000001]})";
    return v;
  }();
  return specs;
}

// The scene file of a spec: every number written so that it reads back to the same double (the
// camera at `distance` from the particle along -normalize(view), as the thesis places it).
std::string sceneText(const GoldenSpec& g, int size, int tables) {
  const Vec3d position = normalize(g.view) * -g.distance;
  const std::string n = std::to_string(size), t = std::to_string(tables);
  std::string s = "{\n";
  s += "  \"camera\": {\"position\": " + vec(position) + ", \"direction\": " + vec(g.view) + ",\n";
  s += "             \"up\": " + vec(g.up) + ", \"fov_y_deg\": 60, \"width\": " + n + ", \"height\": " + n +
       ", \"near\": 0.01},\n";
  s += "  \"fog\": {\"sigma\": " + num(g.sigma) +
       ", \"alpha\": 1, \"s0\": 1, \"v0\": [0, 0, 0], \"intensity\": 1, \"color\": "
       "[0.800000012, "
       "0.800000012, 0.800000012], \"opacity\": 1},\n";
  s += "  \"laser\": " + g.laser + ",\n";
  s += "  \"particles\": " + g.particles + ",\n";
  if (!g.background.empty()) s += "  \"background\": " + g.background + ",\n";
  s += "  \"coloring\": \"raw\",\n";
  s += g.plus ? "  \"folar\": {\"variant\": \"plus\"},\n"
              : std::string("  \"folar\": {\"midpoint\": \"fragment\", \"attenuation\": \"") +
                    (g.thesisAttenuation ? "thesis" : "scaled") + "\"},\n";
  if (g.stereo)
    s += "  \"stereo\": {\"ipd\": 0.064, \"fov_deg\": \"headset\", \"width\": " + n + ", \"height\": " + n +
         ", \"billboard_facing\": \"eye\"},\n";
  s += "  \"tables\": {\"raymap_res\": " + t + ", \"lsm_res\": " + t + ", \"ilsm_res\": " + t + "}\n}\n";
  return s;
}

// The tolerance tiers a port should use (docs/porting.md, "The port tier", measures them): "exact"
// for a port that interpolates in the shader in the reference's order (the same bits), "port" for
// an engine's port: every pixel inside its range (NAME.ranges.exr) up to the margins.
json tiers() {
  return {{"exact", {{"fail", 0.0}, {"warn", 0.0}}},
          {"port",
           {{"kind", "ranges"},
            {"jitter", kRangeJitter},
            {"offsets", std::size(kRangeOffsets)},
            {"rangeMargin", kPortTierMargins.rangeMargin},
            {"relative", kPortTierMargins.relative},
            {"absolute", kPortTierMargins.absolute},
            {"allowedPixels", kPortTierMargins.allowedPixels}}}};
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
        bool kept = path == "README.md" || path == "CHANGES.md";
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

std::string readmeText(bool builtIn, bool noTables, int size, int tablesRes) {
  std::ostringstream r;
  r << "# A golden set of folar\n\n"
    << "Made by `folar golden" << (noTables ? " --no-tables" : "") << " --size " << size << " --tables-res "
    << tablesRes << "` (the version and commit are in manifest.json). For each scene file `NAME.json`:\n\n"
    << "- `NAME.exr`: FOLAR, raw coloring (R = tau, G = L, B = ln L, -inf where L = 0, A = 1);\n"
    << "- `NAME-realistic.exr`: FOLAR, realistic coloring (premultiplied RGBA);\n"
    << "- `NAME-raymarch.exr`: the ray-march reference (step 0.01), raw coloring;\n"
    << "- `IMAGE.ranges.exr` for each of them: per channel C, `C.lo` and `C.hi`, the least and the greatest "
       "value of the reference rendered with every pixel's fragments at nine points within 1/32 pixel of its "
       "centre, unbounded in the channels made from L where those points' rays pass on both sides of the "
       "laser "
       "(the port tier).\n\n";
  if (builtIn) {
    r << "Scenes named `*-plus` render FOLAR's plus variant (`\"folar\": {\"variant\": \"plus\"}`, "
         "docs/method.md section 8 of the source); the others its thesis variant. Beyond the thesis's Groups "
         "1-3 (docs/method.md section 6), each scene shows one thing a port must get right:\n\n";
    std::string list;
    for (const GoldenSpec& g : goldenScenes())
      if (*g.what)
        list += std::string(list.empty() ? "" : ";\n") + "- `" + g.group + "-" + std::to_string(size) +
                "`: " + g.what;
    r << list << ".\n\n";
  }
  r << "Stereo scenes hold both eyes side by side (left | right). Every image carries its scene, camera "
       "matrices and table files in its header. `manifest.json` lists each file with its SHA-256, the "
       "version "
       "of the bits that last changed it (`since`; CHANGES.md says what changed and why) and the tolerance "
       "tiers a port should meet: `exact` (the same bits, for a port that interpolates in the shader in the "
       "reference's order) and `port` (an engine's port: each pixel within its range up to the margins; "
       "docs/porting.md, \"The port tier\").\n\n"
    << "To check a port: render each scene with it (the realistic image with the scene's coloring set to "
       "realistic), then\n\n"
    << "    folar compare --manifest manifest.json --tier port PORT/NAME.exr ...\n\n"
    << "It checks each golden file it uses against the manifest's SHA-256 first. "
    << (noTables
            ? "The tables are not in the set; build them with the command in manifest.json (`tables`), "
              "e.g. `folar precompute --out tables --raymap-res 64 --lsm-res 64 --ilsm-res 64 --sigma 1`, "
              "and give `--tables-dir tables` to compare to have them checked against the manifest's "
              "data checksums.\n"
            : "The tables used are in `tables/` (docs/lut-format.md).\n");
  return r.str();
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
  cmd->add_option("--scenes", scenes, "Scene files to use instead of the built-in ones (copied as they are)");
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
  struct SceneFile {
    std::string group, name, text;  // group: the name without the size (the changelog's)
  };
  std::vector<SceneFile> sceneFiles;
  if (scenes.empty()) {
    for (const GoldenSpec& g : goldenScenes())
      sceneFiles.push_back({g.group, g.group + "-" + std::to_string(size), sceneText(g, size, tablesRes)});
  } else {
    for (const std::string& path : scenes) {
      const std::string name = fs::path(path).stem().string();
      sceneFiles.push_back({name, name, readFileBytes(path)});
    }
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
    SceneFile file;
    std::string scenePath;
    Scene scene;
  };
  std::vector<Job> jobs;
  for (const SceneFile& f : sceneFiles)
    jobs.push_back({f, claim(f.name + ".json"), parseScene(f.text, f.name + ".json")});
  const std::string readmePath = claim("README.md"), changesPath = claim("CHANGES.md");
  // The manifest is claimed apart and put in place last (after every file it describes).
  OutputFiles manifestOutput(scenes);
  const std::string manifestPath = (fs::path(out) / "manifest.json").string();
  manifestOutput.claim("--out", manifestPath);
  json files = json::array();
  json tableInfo = json::object(), tableChecksums = json::object();
  std::string tablesDir = (fs::path(out) / "tables").string();
  if (noTables) tablesDir = defaultCacheDir();
  for (Job& j : jobs) {
    const std::string& name = j.file.name;
    outputs.writeText(j.scenePath, j.file.text);
    files.push_back({{"path", name + ".json"},
                     {"kind", "scene"},
                     {"description", "the scene file"},
                     {"since", changedSince(j.file.group, "scene")}});
    const TableRequest request = tableRequestFor(j.scene, workers);
    const TableSet set = ensureTables(tablesDir, request, common.detail());
    const RaymapSampler raymap(set.raymap);
    const LsmSampler lsm(set.lsm, j.scene.sigma);
    const IlsmSampler ilsm(set.ilsm, j.scene.sigma);
    const std::vector<std::string> keys = {fs::path(set.raymapPath).filename().string(),
                                           fs::path(set.lsmPath).filename().string(),
                                           fs::path(set.ilsmPath).filename().string()};
    tableInfo[name] = {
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
      std::string suffix, kind, description;
      Method method;
      ColoringMode coloring;
    };
    const Variant variants[] = {{"", "raw", "FOLAR, raw coloring (R = tau, G = L, B = ln L, A = 1)",
                                 Method::Folar, ColoringMode::Raw},
                                {"-realistic", "realistic", "FOLAR, realistic coloring (premultiplied RGBA)",
                                 Method::Folar, ColoringMode::Realistic},
                                {"-raymarch", "raymarch", "the ray-march reference (step 0.01), raw coloring",
                                 Method::Raymarch, ColoringMode::Raw}};
    for (const Variant& v : variants) {
      Scene s = j.scene;
      s.coloring = v.coloring;
      // The image (its fragments at the pixel centres, the first offset) and its range samples.
      std::vector<ImageF> samples;
      for (const PixelOffset& o : kRangeOffsets) {
        std::vector<View> shifted;
        for (const View& view : views) shifted.push_back(shiftedView(view, o.dx, o.dy));
        std::vector<ImageF> images = renderViews(s, shifted, v.method, {&raymap, &lsm, &ilsm}, 0.01, workers);
        samples.push_back(views.size() == 2 ? sideBySide(images[0], images[1]) : std::move(images[0]));
      }
      const std::string file = name + v.suffix + ".exr", rangesFile = name + v.suffix + ".ranges.exr";
      RenderInfo info;
      info.sceneText = j.file.text;
      info.scenePath = name + ".json";
      info.method = methodName(v.method);
      info.coloring = v.coloring;
      info.layout = views.size() == 2 ? "stereo side by side: left eye | right eye" : "mono";
      info.tables = keys;
      info.views = views;
      info.nearPlane = s.nearPlane;
      outputs.writeExr(claim(file), samples[0], renderAttributes(info, /*reproducible=*/true));
      PixelRanges ranges = rangeOf(samples);
      unboundLaserCrossings(ranges, laserCrossings(views, j.scene.laser), v.coloring == ColoringMode::Raw);
      outputs.writeExr(
          claim(rangesFile), packRanges(ranges),
          {{"folar.kind", "port-tier ranges"},
           {"folar.image", file},
           {"folar.ranges",
            "per channel C: C.lo and C.hi, the least and the greatest value over the image rendered "
            "with every pixel's fragments at 9 points within 1/32 pixel of its centre (the centre, "
            "the corners and the edge midpoints of that square); -inf and +inf where the rays of "
            "that square pass on both sides of the laser's line, in every channel made from L"}});
      const int since = changedSince(j.file.group, v.kind);
      files.push_back({{"path", file},
                       {"kind", "image"},
                       {"description", v.description + (views.size() == 2 ? ", both eyes side by side" : "")},
                       {"scene", name + ".json"},
                       {"method", methodName(v.method)},
                       {"coloring", v.coloring == ColoringMode::Raw ? "raw" : "realistic"},
                       {"ranges", rangesFile},
                       {"tables", keys},
                       {"since", since}});
      files.push_back({{"path", rangesFile},
                       {"kind", "ranges"},
                       {"description", "the port tier's per-pixel ranges of " + file},
                       {"image", file},
                       {"since", changedSince(j.file.group, "ranges")}});
      log << "golden " << file << "\n";
    }
  }
  outputs.writeText(readmePath, readmeText(scenes.empty(), noTables, size, tablesRes));
  outputs.writeText(changesPath, changesText());
  // Hashes of everything but the manifest and README, once written (the temporaries hold them).
  for (json& f : files) {
    const std::string p = (fs::path(out) / f["path"].get<std::string>()).string();
    f["sha256"] = sha256Of(f["kind"] == "table" ? p : outputs.temporaryOf(p));
  }
  json changes = json::array();
  for (const GoldenChange& c : goldenChanges())
    changes.push_back({{"version", c.version},
                       {"date", c.date},
                       {"scenes", c.scenes},
                       {"kinds", c.kinds},
                       {"what", c.what}});
  const json manifest = {{"schema", kManifestSchema},
                         {"bits", goldenBitsVersion()},
                         {"changes", changes},
                         {"generator", std::string("folar ") + kFolarVersion + " (" + kFolarCommit + ")"},
                         {"isa", isa},
                         {"size", size},
                         {"tables", tableInfo},
                         {"tableChecksums", tableChecksums},
                         {"tiers", tiers()},
                         {"files", files}};
  manifestOutput.writeText(manifestPath, manifest.dump(2) + "\n");
  replaceSet(out, outputs, manifestOutput, files);
  log << "wrote " << out << ": " << files.size() << " files, README.md, CHANGES.md and manifest.json\n";
  return 0;
}

}  // namespace folar::cli
