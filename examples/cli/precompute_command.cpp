// folar precompute and folar lut-info: build (or reuse) the lookup tables; print a table file.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli_util.h"
#include "commands.h"
#include "image_io.h"
#include "parallel.h"
#include "printable.h"

namespace folar::cli {

namespace {

void printTableSummary(std::ostream& log, const char* what, const std::string& path) {
  const ImageF img = readExr(path);
  log << what << ": " << path << " (" << img.width << "x" << img.height << ", " << img.channels.size()
      << " channels)\n";
  printChannelSummary(log, img);
}

}  // namespace

CLI::App* PrecomputeCommand::add(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "precompute",
      "Build (or reuse from the cache folder) the ray-mapped textures and both light scattering models");
  cmd->add_option("--out", out, "Cache folder for the tables")->capture_default_str();
  cmd->add_option("--raymap-res", raymapRes, "Ray-mapped texture width and height")
      ->check(rangeOf(limits::kRaymapResolution))
      ->capture_default_str();
  cmd->add_option("--lsm-res", lsmRes, "Light Scattering Model samples per axis")
      ->check(rangeOf(limits::kLsmResolution))
      ->capture_default_str();
  cmd->add_option("--ilsm-res", ilsmRes, "Integrated model samples per axis")
      ->check(rangeOf(limits::kIlsmResolution))
      ->capture_default_str();
  cmd->add_option("--sigma", sigmas, "Fog densities the scene uses (default: every density)")
      ->check(finiteIn(limits::kSigma));
  cmd->add_option("--alpha", alpha, "Noise amplitude of the fog spheroid")
      ->check(finiteIn(limits::kNoiseAlpha))
      ->capture_default_str();
  cmd->add_option("--s0", s0, "Noise frequency scale")
      ->check(finiteIn(limits::kNoiseScale))
      ->capture_default_str();
  addThreadsOption(*cmd, threads);
  addCommonOptions(*cmd, common, true);
  return cmd;
}

int PrecomputeCommand::run() const {
  TableRequest request;
  request.raymap.resolution = raymapRes;
  request.raymap.fog.alpha = static_cast<float>(alpha);
  request.raymap.fog.s0 = static_cast<float>(s0);
  request.lsm.resolution = lsmRes;
  request.ilsm.resolution = ilsmRes;
  request.sigmas = sigmas;
  request.threads = resolveThreads(threads);
  request.quiet = common.verbosity == 0;
  request.folderFlag = "--out";
  const std::string isa = common.applyIsa();
  std::ostream& log = common.info();
  const auto start = std::chrono::steady_clock::now();
  const TableSet set = ensureTables(out, request, log);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char line[160];
  std::snprintf(line, sizeof line, "tables ready in %.2f s with %d thread(s), isa %s%s\n", seconds,
                request.threads, isa.c_str(), sigmas.empty() ? " (every density)" : "");
  log << line;
  printTableSummary(log, "raymap", set.raymapPath);
  printTableSummary(log, "lsm", set.lsmPath);
  printTableSummary(log, "ilsm", set.ilsmPath);
  return 0;
}

CLI::App* LutInfoCommand::add(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("lut-info", "Print a table file's header and per-channel statistics");
  cmd->add_option("FILE", path, "An OpenEXR table file")->required();
  addCommonOptions(*cmd, common, false);
  return cmd;
}

int LutInfoCommand::run() const {
  Attributes attrs;
  const ImageF img = readExr(path, &attrs);
  std::ostream& log = common.info();
  log << path << ": " << img.width << "x" << img.height << ", " << img.channels.size() << " channels\n";
  // Names and values are the file's bytes: escaped, so that a header cannot drive the terminal.
  for (const auto& [k, v] : attrs)
    log << "  " << printable(k) << " = " << printable(attributeText(v), kMessageBytes) << "\n";
  printChannelSummary(log, img);
  return 0;
}

}  // namespace folar::cli
