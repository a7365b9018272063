// folar: command-line front end. Each subcommand parses and validates its flags, then calls the
// libraries; nothing here computes anything the libraries do not.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "errors.h"
#include "density_image.h"
#include "image_compare.h"
#include "image_preview.h"
#include "pipeline.h"
#include "methods.h"
#include "raymarch.h"
#include "study.h"
#include "scene.h"
#include "image_io.h"
#include "lut.h"
#include "parallel.h"
#include "tables.h"

namespace {

// A CLI11 validator for a finite number in [lo, hi] (CLI::Range lets NaN through).
CLI::Validator finiteIn(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  const std::string text = range.str();
  return CLI::Validator(
      [lo, hi, text](std::string& s) -> std::string {
        double v = 0;
        try {
          size_t used = 0;
          v = std::stod(s, &used);
          if (used != s.size()) return "'" + s + "' is not a number; allowed range " + text;
        } catch (...) {
          return "'" + s + "' is not a number; allowed range " + text;
        }
        if (!std::isfinite(v) || v < lo || v > hi) return "value " + s + " is outside the allowed range " + text;
        return {};
      },
      "NUMBER in " + text);
}

void ensureParentFolder(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

struct DensitySliceOptions {
  std::string out = "build/out/density-slice.exr";
  std::string png = "build/out/density-slice.png";
  int resolution = 512;
  std::string plane = "xy";
  double alpha = 1.0, s0 = 1.0, intensity = 1.0;
  std::vector<double> v0{0.0, 0.0, 0.0};
  int threads = 0;
  bool noPng = false;
};

int runDensitySlice(const DensitySliceOptions& o) {
  folar::FogParams fog;
  fog.alpha = static_cast<float>(o.alpha);
  fog.s0 = static_cast<float>(o.s0);
  fog.intensity = static_cast<float>(o.intensity);
  fog.v0 = {static_cast<float>(o.v0[0]), static_cast<float>(o.v0[1]), static_cast<float>(o.v0[2])};
  const folar::SlicePlane plane = folar::parseSlicePlane(o.plane);
  const int threads = o.threads == 0 ? folar::defaultThreadCount() : o.threads;

  const auto start = std::chrono::steady_clock::now();
  const folar::ImageF image = folar::densitySlice(fog, plane, o.resolution, threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<float>& density = image.channels[0];
  const float maxDensity = *std::max_element(density.begin(), density.end());
  double sum = 0;
  for (float d : density) sum += d;

  std::ostringstream params;
  params.precision(9);
  params << "alpha=" << fog.alpha << " s0=" << fog.s0 << " v0=(" << fog.v0.x << "," << fog.v0.y << ","
         << fog.v0.z << ") intensity=" << fog.intensity << " plane=" << folar::slicePlaneName(plane)
         << " resolution=" << o.resolution;
  ensureParentFolder(o.out);
  folar::writeExr(o.out, image, {{"folar.kind", "density-slice"}, {"folar.parameters", params.str()},
                                 {"folar.channels", "R=Density G=Texture B=Distrib A=1"}});
  if (!o.noPng) {
    // PNG preview: density / max density of the image, linear 8-bit gray.
    std::vector<unsigned char> gray(density.size());
    for (size_t i = 0; i < density.size(); ++i) {
      const float t = maxDensity > 0 ? density[i] / maxDensity : 0.0f;
      gray[i] = static_cast<unsigned char>(std::lround(std::clamp(t, 0.0f, 1.0f) * 255.0f));
    }
    ensureParentFolder(o.png);
    folar::writePng(o.png, image.width, image.height, 1, gray);
  }
  std::printf("density slice %dx%d (%s), %d thread(s), %.1f ms\n", o.resolution, o.resolution,
              params.str().c_str(), threads, seconds * 1e3);
  std::printf("  density: max %.6g, mean %.6g\n", maxDensity, sum / static_cast<double>(density.size()));
  std::printf("  wrote %s (R=Density G=Texture B=Distrib)\n", o.out.c_str());
  if (!o.noPng) std::printf("  wrote %s (density / max, linear gray)\n", o.png.c_str());
  return 0;
}

struct PrecomputeOptions {
  std::string out = folar::defaultCacheDir();
  int raymapRes = 512, lsmRes = 256, ilsmRes = 256;
  std::vector<double> sigmas;
  double alpha = 1.0, s0 = 1.0;
  int threads = 0;
  bool quiet = false;
};

// Per-channel min, max, mean and non-finite count of an image.
void printChannelSummary(const folar::ImageF& img) {
  for (size_t c = 0; c < img.channels.size(); ++c) {
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    size_t finite = 0, nonFinite = 0;
    for (float v : img.channels[c]) {
      if (!std::isfinite(v)) {
        ++nonFinite;
        continue;
      }
      lo = std::min(lo, double(v)), hi = std::max(hi, double(v)), sum += v, ++finite;
    }
    std::printf("  %-8s min %-13.6g max %-13.6g mean %-13.6g non-finite %zu\n", img.channelNames[c].c_str(), lo, hi,
                finite ? sum / finite : NAN, nonFinite);
  }
}

void printTableSummary(const char* what, const std::string& path) {
  const folar::ImageF img = folar::readExr(path);
  std::printf("%s: %s (%dx%d, %zu channels)\n", what, path.c_str(), img.width, img.height, img.channels.size());
  printChannelSummary(img);
}

int runPrecompute(const PrecomputeOptions& o) {
  folar::TableRequest request;
  request.raymap.resolution = o.raymapRes;
  request.raymap.fog.alpha = static_cast<float>(o.alpha);
  request.raymap.fog.s0 = static_cast<float>(o.s0);
  request.lsm.resolution = o.lsmRes;
  request.ilsm.resolution = o.ilsmRes;
  request.sigmas = o.sigmas;
  request.threads = o.threads == 0 ? folar::defaultThreadCount() : o.threads;
  request.quiet = o.quiet;
  const auto start = std::chrono::steady_clock::now();
  const folar::TableSet set = folar::ensureTables(o.out, request, std::cout);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("tables ready in %.2f s with %d thread(s)%s\n", seconds, request.threads,
              o.sigmas.empty() ? " (every density)" : "");
  printTableSummary("raymap", set.raymapPath);
  printTableSummary("lsm", set.lsmPath);
  printTableSummary("ilsm", set.ilsmPath);
  return 0;
}

struct RenderOptions {
  std::string scene;
  std::string out, png;
  std::string eyesOut, anaglyph;  // stereo scenes only
  bool mono = false;              // render the head's mono view of a stereo scene
  std::string tablesDir = folar::defaultCacheDir();
  std::string coloring;  // empty: the scene's
  std::string method = "folar";
  double step = 0.01;
  int threads = 0;
};

// Columns [x0, x0 + w) of an RGB buffer of the given width.
std::vector<unsigned char> cropColumns(const std::vector<unsigned char>& rgb, int width, int height, int x0, int w) {
  std::vector<unsigned char> out(size_t(3) * w * height);
  for (int y = 0; y < height; ++y)
    std::copy_n(&rgb[3 * (size_t(y) * width + x0)], 3 * w, &out[3 * size_t(y) * w]);
  return out;
}

int runRender(const RenderOptions& o) {
  folar::Scene scene = folar::loadScene(o.scene);
  const bool stereo = scene.stereo.has_value() && !o.mono;
  if (!stereo && (!o.eyesOut.empty() || !o.anaglyph.empty()))
    throw folar::InputError(std::string(o.mono ? "--mono" : o.scene + " has no \"stereo\" section") +
                                ": --eyes-out and --anaglyph need a stereo render (docs/scene-format.md)");
  if (o.coloring == "raw") scene.coloring = folar::ColoringMode::Raw;
  if (o.coloring == "realistic") scene.coloring = folar::ColoringMode::Realistic;
  const folar::Method method = folar::parseMethod(o.method);
  const int threads = o.threads == 0 ? folar::defaultThreadCount() : o.threads;
  folar::TableRequest request;
  request.raymap.fog = scene.fog;
  request.raymap.resolution = scene.tables.raymap;
  request.lsm.resolution = scene.tables.lsm;
  request.ilsm.resolution = scene.tables.ilsm;
  request.sigmas = {scene.sigma};
  request.threads = threads;
  request.quiet = true;
  const folar::TableSet set = folar::ensureTables(o.tablesDir, request, std::cout);
  const folar::RaymapSampler raymap(set.raymap);
  const folar::LsmSampler lsm(set.lsm, scene.sigma);
  const folar::IlsmSampler ilsm(set.ilsm, scene.sigma);
  int64_t work = 0;
  const char* workName = method == folar::Method::Raymarch ? "density samples" : "fragments";
  std::vector<folar::View> views;
  if (stereo) {
    const auto eyes = folar::stereoViews(scene);
    views = {eyes[0], eyes[1]};
  } else {
    views = {folar::monoView(scene)};
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<folar::ImageF> images = folar::renderViews(scene, views, method, {&raymap, &lsm, &ilsm}, o.step, threads, &work);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The pair side by side, or the one mono image moved (not copied) out.
  const folar::ImageF image = stereo ? folar::sideBySide(images[0], images[1]) : std::move(images[0]);
  const bool realistic = scene.coloring == folar::ColoringMode::Realistic;
  const std::string channels = realistic ? "realistic RGBA" : "R=tau G=L B=ln L A=1";
  auto attributes = [&](const std::string& layout) {
    return folar::Attributes{{"folar.kind", "render"}, {"folar.method", o.method}, {"folar.scene", o.scene},
                             {"folar.channels", channels}, {"folar.layout", layout}};
  };
  const int eyeW = stereo ? images[0].width : image.width, eyeH = image.height;
  const std::string eyeSize = std::to_string(eyeW) + "x" + std::to_string(eyeH);
  ensureParentFolder(o.out);
  folar::writeExr(o.out, image, attributes(stereo ? "stereo side by side: left eye | right eye, each " + eyeSize : "mono"));
  std::vector<std::string> written = {o.out};
  // One preview of the pair, so both eyes share one normalisation.
  const std::vector<unsigned char> preview = folar::previewRgb(image, realistic);
  if (!o.png.empty()) {
    ensureParentFolder(o.png);
    folar::writePng(o.png, image.width, image.height, 3, preview);
    written.push_back(o.png);
  }
  if (stereo && !o.eyesOut.empty()) {
    ensureParentFolder(o.eyesOut + "-left.exr");
    for (int e = 0; e < 2; ++e) {
      const std::string name = o.eyesOut + (e == 0 ? "-left" : "-right");
      folar::writeExr(name + ".exr", images[e], attributes(e == 0 ? "left eye" : "right eye"));
      folar::writePng(name + ".png", eyeW, eyeH, 3, cropColumns(preview, image.width, eyeH, e * eyeW, eyeW));
      written.push_back(name + ".exr");
      written.push_back(name + ".png");
    }
  }
  if (stereo && !o.anaglyph.empty()) {
    ensureParentFolder(o.anaglyph);
    folar::writePng(o.anaglyph, eyeW, eyeH, 3, folar::anaglyphRgb(preview, image.width, eyeH));
    written.push_back(o.anaglyph);
  }
  std::printf("rendered %s with %s: %s%s, %lld %s, %d thread(s), %.1f ms per frame (%s coloring)\n", o.scene.c_str(),
              o.method.c_str(), stereo ? "two eyes of " : "", eyeSize.c_str(), static_cast<long long>(work), workName,
              threads, seconds * 1e3, realistic ? "realistic" : "raw");
  for (const std::string& w : written) std::printf("  wrote %s\n", w.c_str());
  return 0;
}

struct CompareOptions {
  std::string a, b;
  std::string channels;  // comma-separated; empty = all of A's
  double fail = 1e-6, failPercent = 0, hardFail = INFINITY;
  std::string diff, heatmap;
};

// Exit codes: 0 pass, 1 warning, 2 failure, 3 size or channel mismatch, 4 file error.
int runCompare(const CompareOptions& o) {
  folar::ImageF a, b;
  try {
    a = folar::readExr(o.a);
    b = folar::readExr(o.b);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "folar compare: file error: %s\n", e.what());
    return 4;
  }
  std::vector<std::string> names;
  if (o.channels.empty()) {
    names = a.channelNames;
  } else {
    std::stringstream list(o.channels);
    std::string item;
    while (std::getline(list, item, ',')) names.push_back(item);
  }
  if (a.channelNames.size() != b.channelNames.size() && o.channels.empty()) {
    std::fprintf(stderr, "folar compare: channel mismatch: %zu and %zu channels\n", a.channelNames.size(), b.channelNames.size());
    return 3;
  }
  folar::Comparison cmp;
  try {
    cmp = folar::compareImages(a, b, names, o.fail);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "folar compare: %s\n", e.what());
    return 3;
  }
  const double pixels = double(a.width) * a.height;
  std::printf("%s vs %s: %dx%d\n", o.a.c_str(), o.b.c_str(), a.width, a.height);
  bool hard = cmp.nonFinite > 0, over = false, tooMany = false;
  for (const auto& c : cmp.channels) {
    std::printf("  %-3s SSE %s (over %lld px)  RMSE %.6g  PSNR %.2f dB  mean abs %.6g  max abs %.6g at (%d, %d)  "
                "mean rel %.6g  SSIM %.5f  over %g: %lld (%.3f%%)\n",
                c.name.c_str(), c.sse.defined ? std::to_string(c.sse.value).c_str() : "undefined (constant channel)",
                static_cast<long long>(c.sse.count), c.rmse, c.psnr, c.meanAbs, c.maxAbs, c.maxX, c.maxY, c.meanRelative,
                c.ssim, o.fail, static_cast<long long>(c.overThreshold), 100.0 * c.overThreshold / pixels);
    hard |= c.maxAbs > o.hardFail;
    over |= c.overThreshold > 0;
    tooMany |= 100.0 * c.overThreshold / pixels > o.failPercent;
  }
  if (cmp.nonFinite) std::printf("  non-finite values: %lld (first: %s)\n", static_cast<long long>(cmp.nonFinite), cmp.firstNonFinite.c_str());
  if (!o.diff.empty() || !o.heatmap.empty()) {
    folar::ImageF diff;
    const std::vector<unsigned char> heat = folar::differenceHeatmap(a, b, names, &diff);
    if (!o.diff.empty()) folar::writeExr(o.diff, diff, {{"folar.kind", "compare-diff"}});
    if (!o.heatmap.empty()) folar::writePng(o.heatmap, a.width, a.height, 3, heat);
  }
  if (hard || tooMany) {
    std::printf("FAILURE\n");
    return 2;
  }
  if (over) {
    std::printf("WARNING\n");
    return 1;
  }
  std::printf("PASS\n");
  return 0;
}

int runLutInfo(const std::string& path) {
  folar::Attributes attrs;
  const folar::ImageF img = folar::readExr(path, &attrs);
  std::printf("%s: %dx%d, %zu channels\n", path.c_str(), img.width, img.height, img.channels.size());
  for (const auto& [k, v] : attrs) std::printf("  %s = %s\n", k.c_str(), v.c_str());
  printChannelSummary(img);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"folar: reference implementation of FOLAR (foggy-laser rendering on billboard particles)"};
  app.require_subcommand(1);

  DensitySliceOptions slice;
  CLI::App* sliceCmd = app.add_subcommand(
      "density-slice", "Write the fog spheroid's density on a plane through its centre (OpenEXR + PNG)");
  sliceCmd->add_option("--out", slice.out, "OpenEXR output path")->capture_default_str();
  sliceCmd->add_option("--png", slice.png, "PNG preview path")->capture_default_str();
  sliceCmd->add_flag("--no-png", slice.noPng, "Do not write the PNG preview");
  sliceCmd->add_option("--res", slice.resolution, "Image width and height in pixels")
      ->check(CLI::Range(1, 16384))
      ->capture_default_str();
  sliceCmd->add_option("--plane", slice.plane, "Slice plane through the centre")
      ->check(CLI::IsMember({"xy", "xz", "yz"}))
      ->capture_default_str();
  sliceCmd->add_option("--alpha", slice.alpha, "Noise amplitude (0 = no noise)")
      ->check(finiteIn(0, 100))
      ->capture_default_str();
  sliceCmd->add_option("--s0", slice.s0, "Noise frequency scale")->check(finiteIn(1e-6, 1e4))->capture_default_str();
  sliceCmd->add_option("--v0", slice.v0, "Noise offset x y z")->expected(3)->check(finiteIn(-1e4, 1e4));
  sliceCmd->add_option("--intensity", slice.intensity, "Peak density at the centre")
      ->check(finiteIn(0, 1e6))
      ->capture_default_str();
  sliceCmd->add_option("--threads", slice.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();

  PrecomputeOptions pre;
  CLI::App* preCmd = app.add_subcommand(
      "precompute", "Build (or reuse from the cache folder) the ray-mapped textures and both light scattering models");
  preCmd->add_option("--out", pre.out, "Cache folder for the tables")->capture_default_str();
  preCmd->add_option("--raymap-res", pre.raymapRes, "Ray-mapped texture width and height")
      ->check(CLI::Range(4, 4096))
      ->capture_default_str();
  preCmd->add_option("--lsm-res", pre.lsmRes, "Light Scattering Model samples per axis")
      ->check(CLI::Range(4, 2048))
      ->capture_default_str();
  preCmd->add_option("--ilsm-res", pre.ilsmRes, "Integrated model samples per axis")
      ->check(CLI::Range(4, 512))
      ->capture_default_str();
  preCmd->add_option("--sigma", pre.sigmas, "Fog densities the scene uses (default: every density)")
      ->check(finiteIn(0.01, 100));
  preCmd->add_option("--alpha", pre.alpha, "Noise amplitude of the fog spheroid")->check(finiteIn(0, 100))->capture_default_str();
  preCmd->add_option("--s0", pre.s0, "Noise frequency scale")->check(finiteIn(1e-6, 1e4))->capture_default_str();
  preCmd->add_option("--threads", pre.threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 256))->capture_default_str();
  preCmd->add_flag("--quiet", pre.quiet, "No progress lines on stderr");

  RenderOptions render;
  CLI::App* renderCmd = app.add_subcommand("render", "Render a scene file (FOLAR, ray-march or classic particle fog; mono or stereo; OpenEXR, optional PNG)");
  renderCmd->add_option("SCENE", render.scene, "Scene file (JSON, docs/scene-format.md)")->required();
  renderCmd->add_option("--out", render.out, "OpenEXR output path")->required();
  renderCmd->add_option("--png", render.png, "PNG preview path");
  renderCmd->add_option("--threads", render.threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 256))->capture_default_str();
  renderCmd->add_option("--coloring", render.coloring, "Override the scene's coloring")->check(CLI::IsMember({"raw", "realistic"}));
  renderCmd->add_option("--tables-dir", render.tablesDir, "Lookup-table cache folder")->capture_default_str();
  renderCmd->add_option("--eyes-out", render.eyesOut, "Stereo scenes: also write PREFIX-left/-right .exr and .png");
  renderCmd->add_option("--anaglyph", render.anaglyph, "Stereo scenes: also write a red-cyan anaglyph PNG");
  renderCmd->add_flag("--mono", render.mono, "Render a stereo scene's head (camera) view only");
  renderCmd->add_option("--method", render.method, "Rendering method (particle: classic billboard particle fog)")
      ->check(CLI::IsMember({"folar", "raymarch", "particle"}))
      ->capture_default_str();
  renderCmd->add_option("--step", render.step, "Ray-march step (world units)")->check(finiteIn(1e-4, 1))->capture_default_str();

  CompareOptions cmpOpt;
  CLI::App* compareCmd = app.add_subcommand("compare", "Compare two OpenEXR images (exit 0 pass, 1 warning, 2 failure, 3 mismatch, 4 file error)");
  compareCmd->add_option("A", cmpOpt.a, "Reference image")->required();
  compareCmd->add_option("B", cmpOpt.b, "Image to compare")->required();
  compareCmd->add_option("--channels", cmpOpt.channels, "Comma-separated channels (default: all)");
  compareCmd->add_option("--fail", cmpOpt.fail, "Absolute difference that counts a pixel as differing")->check(finiteIn(0, 1e30))->capture_default_str();
  compareCmd->add_option("--failpercent", cmpOpt.failPercent, "Percent of differing pixels allowed before failure")->check(finiteIn(0, 100))->capture_default_str();
  compareCmd->add_option("--hardfail", cmpOpt.hardFail, "Any difference above this fails")->check(CLI::PositiveNumber);
  compareCmd->add_option("--diff", cmpOpt.diff, "Write |A - B| per channel as OpenEXR");
  compareCmd->add_option("--heatmap", cmpOpt.heatmap, "Write a PNG heat map of the largest difference");

  folar::StudyOptions study;
  study.out = "build/out/reproduce";
  study.scenesDir = "examples/scenes";
  study.tablesDir = folar::defaultCacheDir();
  study.plotScript = "examples/reproduce/plot_study.py";
  int studyThreads = 0;
  CLI::App* reproduceCmd = app.add_subcommand("reproduce", "Both methods on the thesis's scenes: SSE, frame times, report.md");
  reproduceCmd->add_option("--out", study.out, "Report folder")->capture_default_str();
  reproduceCmd->add_option("--scenes", study.scenesDir, "Folder of the thesis's scene files")->capture_default_str();
  reproduceCmd->add_option("--plot-script", study.plotScript, "Chart script (python3 + matplotlib)")->capture_default_str();
  reproduceCmd->add_option("--tables-dir", study.tablesDir, "Lookup-table cache folder")->capture_default_str();
  reproduceCmd->add_option("--size", study.size, "Render width and height")->check(CLI::Range(8, 4096))->capture_default_str();
  reproduceCmd->add_option("--budget", study.budgetSeconds, "Seconds for the timing sweeps")->check(finiteIn(0, 36000))->capture_default_str();
  reproduceCmd->add_option("--converged-step", study.convergedStep, "Step of the converged ray-march")->check(finiteIn(1e-4, 0.01))->capture_default_str();
  reproduceCmd->add_option("--map-directions", study.mapDirections, "Failure map: view directions")->check(CLI::Range(0, 100000))->capture_default_str();
  reproduceCmd->add_option("--map-size", study.mapSize, "Failure map: image size")->check(CLI::Range(4, 1024))->capture_default_str();
  reproduceCmd->add_flag("--full", study.full, "The thesis's sizes (512^2 renders, sweeps to 3000^2)");
  reproduceCmd->add_option("--raymap-res", study.tables.raymap, "Ray-mapped texture resolution")->check(CLI::Range(4, 4096))->capture_default_str();
  reproduceCmd->add_option("--lsm-res", study.tables.lsm, "LSM resolution")->check(CLI::Range(4, 2048))->capture_default_str();
  reproduceCmd->add_option("--ilsm-res", study.tables.ilsm, "ILSM resolution")->check(CLI::Range(4, 512))->capture_default_str();
  reproduceCmd->add_option("--threads", studyThreads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 256))->capture_default_str();

  std::string infoPath;
  CLI::App* infoCmd = app.add_subcommand("lut-info", "Print a table file's header and per-channel statistics");
  infoCmd->add_option("FILE", infoPath, "An OpenEXR table file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*sliceCmd) return runDensitySlice(slice);
    if (*preCmd) return runPrecompute(pre);
    if (*infoCmd) return runLutInfo(infoPath);
    if (*renderCmd) return runRender(render);
    if (*compareCmd) return runCompare(cmpOpt);
    if (*reproduceCmd) {
      study.threads = studyThreads == 0 ? folar::defaultThreadCount() : studyThreads;
      folar::runStudy(study, std::cout);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "folar: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
