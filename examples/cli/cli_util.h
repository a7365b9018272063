// Helpers the folar subcommands share: flag validators, output folders, summaries.
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

#include "image_io.h"
#include "input_limits.h"

namespace folar::cli {

// A CLI11 validator for a finite number in [lo, hi] (CLI::Range lets NaN through).
CLI::Validator finiteIn(double lo, double hi);
inline CLI::Validator finiteIn(limits::Range<double> r) { return finiteIn(r.lo, r.hi); }
// An integer flag's range, from the project's limits.
inline CLI::Range rangeOf(limits::Range<int> r) { return CLI::Range(r.lo, r.hi); }

// What every subcommand takes: -q (only errors), -v (also what is reused or built, and timings),
// and on the commands that render or build tables --isa (the kernels' instruction set).
struct CommonOptions {
  int verbosity = 1;  // 0 quiet, 1 normal, 2 verbose
  std::string isa = "auto";
  std::ostream& info() const;    // the normal output (a null stream with -q)
  std::ostream& detail() const;  // only with -v
  // Applies --isa (refusing a set the CPU lacks, naming what it lacks); returns the set in use.
  std::string applyIsa() const;
};
void addCommonOptions(CLI::App& cmd, CommonOptions& options, bool isa);

// --threads N (0 = all cores), checked against limits::kThreads.
CLI::Option* addThreadsOption(CLI::App& cmd, int& threads);

// Refuses (InputError naming the flag) a path whose extension is not ext (compared without case):
// an output flag writes one format, never another's bytes under its name.
void requireExtension(const std::string& flag, const std::string& path, const std::string& ext);

// Seconds as milliseconds with one decimal ("12.3").
std::string formatMs(double seconds);

// Creates the folder a file will be written into.
void ensureParentFolder(const std::string& path);

// Per-channel min, max, mean and non-finite count of an image, one line each.
void printChannelSummary(std::ostream& log, const ImageF& img);

}  // namespace folar::cli
