// The folar subcommands: each holds its options, registers them on the app (add) and runs (run).
// main.cpp dispatches to the one the user named; nothing here computes what the libraries do.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli_util.h"
#include "input_limits.h"
#include "scene.h"
#include "study.h"
#include "tables.h"

namespace folar::cli {

struct DensitySliceCommand {
  CommonOptions common;
  std::string out = "build/out/density-slice.exr";
  std::string png = "build/out/density-slice.png";
  int resolution = 512;
  std::string plane = "xy";
  double alpha = 1.0, s0 = 1.0, intensity = 1.0;
  std::vector<double> v0{0.0, 0.0, 0.0};
  int threads = 0;
  bool noPng = false;
  CLI::App* add(CLI::App& app);
  int run() const;
};

struct PrecomputeCommand {
  CommonOptions common;
  std::string out = defaultCacheDir();
  int raymapRes = 512, lsmRes = 256, ilsmRes = 256;
  std::vector<double> sigmas;
  double alpha = 1.0, s0 = 1.0;
  int threads = 0;
  CLI::App* add(CLI::App& app);
  int run() const;
};

struct RenderCommand {
  CommonOptions common;
  std::string scene;
  std::string out, png;
  std::string eyesOut, anaglyph;  // stereo scenes only
  bool mono = false;              // render the head's mono view of a stereo scene
  std::string tablesDir = defaultCacheDir();
  std::string coloring;  // empty: the scene's
  std::string method = "folar";
  double step = 0.01;
  int threads = 0;
  int64_t workLimit = limits::kDefaultWorkLimit;
  CLI::App* add(CLI::App& app);
  int run() const;
};

// Exit codes: 0 pass, 1 warning, 2 failure, 3 size or channel mismatch, 4 file error.
struct CompareCommand {
  CommonOptions common;
  std::vector<std::string> images;  // reference and image, or (--manifest) the images to check
  std::string channels;             // comma-separated; empty = all of the reference's
  std::string manifest, tier = "port";
  std::string tablesDir;  // with --manifest: the port's tables, checked by data checksum
  // Threshold items: "NUMBER" for every channel or "CHANNEL=NUMBER" (image_compare.h Tolerance).
  std::vector<std::string> fail, failRelative, warn, warnRelative, hardFail, hardWarn;
  double failPercent = 0, warnPercent = 0;
  int64_t allowFailures = 0;
  bool json = false;
  std::string diff, heatmap;
  std::string preview;  // the PNG written with the (last) image: must carry its render id
  CLI::App* add(CLI::App& app);
  int run() const;
};

struct ReproduceCommand {
  CommonOptions common;
  StudyOptions study;
  int threads = 0;
  CLI::Option* plotScriptOption = nullptr;
  ReproduceCommand();
  CLI::App* add(CLI::App& app);
  int run();
};

struct GoldenCommand {
  CommonOptions common;
  std::string out;
  int size = 64, tablesRes = 64;
  std::vector<std::string> scenes;
  bool noTables = false;
  int threads = 0;
  CLI::App* add(CLI::App& app);
  int run() const;
};

struct LutInfoCommand {
  CommonOptions common;
  std::string path;
  CLI::App* add(CLI::App& app);
  int run() const;
};

}  // namespace folar::cli
