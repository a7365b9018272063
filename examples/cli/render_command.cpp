// folar render: a scene file with FOLAR, the ray-march or the classic particle fog, mono or stereo.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli_util.h"
#include "commands.h"
#include "errors.h"
#include "image_preview.h"
#include "lut_sampling.h"
#include "methods.h"
#include "output_files.h"
#include "parallel.h"
#include "render_metadata.h"
#include "table_sizing.h"
#include "view.h"

namespace folar::cli {

namespace {

// Columns [x0, x0 + w) of an RGB buffer of the given width.
std::vector<unsigned char> cropColumns(const std::vector<unsigned char>& rgb, int width, int height, int x0,
                                       int w) {
  std::vector<unsigned char> out(size_t(3) * w * height);
  for (int y = 0; y < height; ++y)
    std::copy_n(&rgb[3 * (size_t(y) * width + x0)], 3 * w, &out[3 * size_t(y) * w]);
  return out;
}

const char* workUnit(Method m) { return m == Method::Raymarch ? " density evaluations" : " fragments"; }

// Refuses a render whose frame, with the tables it must build, is estimated over the work limit.
void checkWork(const std::string& scene, Method m, int64_t frame, const std::vector<TableBuild>& builds,
               int64_t limit) {
  if (limit <= 0) return;
  int64_t total = frame;
  std::string tables;
  for (const TableBuild& b : builds) {
    total += b.work;
    tables += (tables.empty() ? "" : ", ") + b.what + ": about " + std::to_string(b.work);
  }
  if (total <= limit) return;
  const std::string frameText = std::string(m == Method::Raymarch ? "evaluate the density" : "shade") +
                                " about " + std::to_string(frame) +
                                (m == Method::Raymarch ? " times" : " fragments");
  throw InputError(scene + ": this render would " + frameText +
                   (builds.empty() ? std::string()
                                   : " and build the tables it lacks (" + tables +
                                         " units of work, each the time of a density evaluation), about " +
                                         std::to_string(total) + " in all") +
                   ", more than the work limit of " + std::to_string(limit) +
                   " (docs/reliability.md); raise it with --work-limit N, or 0 for none");
}

}  // namespace

CLI::App* RenderCommand::add(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("render",
                                     "Render a scene file (FOLAR, ray-march or classic particle fog; mono or "
                                     "stereo; OpenEXR, optional PNG)");
  cmd->add_option("SCENE", scene, "Scene file (JSON, docs/scene-format.md)")->required();
  cmd->add_option("--out", out, "OpenEXR output path")->required();
  cmd->add_option("--png", png, "PNG preview path");
  addThreadsOption(*cmd, threads);
  cmd->add_option("--coloring", coloring, "Override the scene's coloring")
      ->check(CLI::IsMember({"raw", "realistic"}));
  cmd->add_option("--tables-dir", tablesDir, "Lookup-table cache folder")->capture_default_str();
  cmd->add_option("--eyes-out", eyesOut, "Stereo scenes: also write PREFIX-left/-right .exr and .png");
  cmd->add_option("--anaglyph", anaglyph, "Stereo scenes: also write a red-cyan anaglyph PNG");
  cmd->add_flag("--mono", mono, "Render a stereo scene's head (camera) view only");
  cmd->add_option("--method", method, "Rendering method (particle: classic billboard particle fog)")
      ->check(CLI::IsMember({"folar", "raymarch", "particle"}))
      ->capture_default_str();
  cmd->add_option("--step", step, "Ray-march step (world units)")
      ->check(finiteIn(limits::kMarchStep))
      ->capture_default_str();
  cmd->add_option(
         "--work-limit", workLimit,
         "Refuse a frame estimated to shade more fragments (ray-march: density evaluations); 0 = no limit")
      ->check(CLI::Range(int64_t(0), int64_t(1) << 62))
      ->capture_default_str();
  addCommonOptions(*cmd, common, true);
  return cmd;
}

int RenderCommand::run() const {
  // The scene's text, read once: what is rendered and what the header records.
  const std::string sceneText = readSceneText(scene);
  Scene s = parseScene(sceneText, scene);
  const bool stereo = s.stereo.has_value() && !mono;
  if (!stereo && (!eyesOut.empty() || !anaglyph.empty()))
    throw InputError(std::string(mono ? "--mono" : scene + " has no \"stereo\" section") +
                     ": --eyes-out and --anaglyph need a stereo render (docs/scene-format.md)");
  if (coloring == "raw") s.coloring = ColoringMode::Raw;
  if (coloring == "realistic") s.coloring = ColoringMode::Realistic;
  const Method m = parseMethod(method);
  const int workers = resolveThreads(threads);
  TableRequest request = tableRequestFor(s, workers);
  request.folderFlag = "--tables-dir";
  checkTableFolder(tablesDir, request.folderFlag);
  // Every output, checked before any work against the scene, the table folder and the tables this
  // render reads (built or not yet), and against each other.
  OutputFiles outputs(renderInputs(scene, tablesDir, request));
  requireExtension("--out", out, ".exr");
  outputs.claim("--out", out);
  if (!png.empty()) {
    requireExtension("--png", png, ".png");
    outputs.claim("--png", png);
  }
  if (stereo && !eyesOut.empty())
    for (const char* eye : {"-left", "-right"}) {
      outputs.claim("--eyes-out", eyesOut + eye + ".exr");
      outputs.claim("--eyes-out", eyesOut + eye + ".png");
    }
  if (stereo && !anaglyph.empty()) {
    requireExtension("--anaglyph", anaglyph, ".png");
    outputs.claim("--anaglyph", anaglyph);
  }
  const std::string isa = common.applyIsa();
  std::vector<View> views;
  if (stereo) {
    const auto eyes = stereoViews(s);
    views = {eyes[0], eyes[1]};
  } else {
    views = {monoView(s)};
  }
  // The work, estimated before the tables are built or anything is rendered; the tables' own
  // building counted once the cache has been looked at.
  const int64_t estimate = estimateWork(s, views, m, step);
  checkWork(scene, m, estimate, {}, workLimit);
  common.info() << "tables: " << describeTables(s) << "\n";  // sized to the scene unless the file sets them
  const TableSet set = ensureTables(
      tablesDir, request, common.info(),
      [&](const std::vector<TableBuild>& builds) { checkWork(scene, m, estimate, builds, workLimit); });
  const RaymapSampler raymap(set.raymap);
  const LsmSampler lsm(set.lsm, s.sigma);
  const IlsmSampler ilsm(set.ilsm, s.sigma);
  int64_t work = 0;
  const auto start = std::chrono::steady_clock::now();
  std::vector<ImageF> images = renderViews(s, views, m, {&raymap, &lsm, &ilsm}, step, workers, &work,
                                           RenderControl{workLimit, common.verbosity > 0});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The pair side by side, or the one mono image moved (not copied) out.
  const ImageF image = stereo ? sideBySide(images[0], images[1]) : std::move(images[0]);
  const bool realistic = s.coloring == ColoringMode::Realistic;
  // What the image carries (render_metadata.h): the scene text, camera matrices, tables, version,
  // instruction set, render time, and the render id every file of this render shares.
  RenderInfo info;
  info.sceneText = sceneText;
  info.scenePath = scene;
  info.method = method;
  info.coloring = s.coloring;
  info.tables = {std::filesystem::path(set.raymapPath).filename().string(),
                 std::filesystem::path(set.lsmPath).filename().string(),
                 std::filesystem::path(set.ilsmPath).filename().string()};
  info.views = views;
  info.nearPlane = s.nearPlane;
  info.isa = isa;
  info.renderMs = seconds * 1e3;
  info.renderId = renderId(info, image);
  const PngText pngText = {{kRenderIdKey, info.renderId}};
  auto attributes = [&](const std::string& layout, const std::vector<View>& shown) {
    RenderInfo shownInfo = info;
    shownInfo.layout = layout;
    shownInfo.views = shown;
    return renderAttributes(shownInfo, false);
  };
  const int eyeW = stereo ? images[0].width : image.width, eyeH = image.height;
  const std::string eyeSize = std::to_string(eyeW) + "x" + std::to_string(eyeH);
  outputs.writeExr(
      out, image,
      attributes(stereo ? "stereo side by side: left eye | right eye, each " + eyeSize : "mono", views));
  // One preview of the pair, so both eyes share one normalisation.
  const std::vector<unsigned char> preview = previewRgb(image, realistic);
  if (!png.empty()) outputs.writePng(png, image.width, image.height, 3, preview, pngText);
  if (stereo && !eyesOut.empty()) {
    for (int e = 0; e < 2; ++e) {
      const std::string name = eyesOut + (e == 0 ? "-left" : "-right");
      outputs.writeExr(name + ".exr", images[e], attributes(e == 0 ? "left eye" : "right eye", {views[e]}));
      outputs.writePng(name + ".png", eyeW, eyeH, 3, cropColumns(preview, image.width, eyeH, e * eyeW, eyeW),
                       pngText);
    }
  }
  if (stereo && !anaglyph.empty())
    outputs.writePng(anaglyph, eyeW, eyeH, 3, anaglyphRgb(preview, image.width, eyeH), pngText);
  outputs.commit();
  std::ostream& log = common.info();
  log << "rendered " << scene << " with " << method << ": " << (stereo ? "two eyes of " : "") << eyeSize
      << ", " << work << workUnit(m) << ", " << workers << " thread(s), isa " << isa << ", "
      << formatMs(seconds) << " ms per frame (" << (realistic ? "realistic" : "raw") << " coloring)\n";
  for (const std::string& w : outputs.paths()) log << "  wrote " << w << "\n";
  return 0;
}

}  // namespace folar::cli
