// Helpers the folar subcommands share: flag validators, output folders, summaries.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "image_io.h"
#include "input_limits.h"

namespace folar::cli {

// A CLI11 validator for a finite number in [lo, hi] (CLI::Range lets NaN through).
CLI::Validator finiteIn(double lo, double hi);
inline CLI::Validator finiteIn(limits::Range<double> r) { return finiteIn(r.lo, r.hi); }
// An integer flag's range, from the project's limits.
inline CLI::Range rangeOf(limits::Range<int> r) { return CLI::Range(r.lo, r.hi); }

// --threads N (0 = all cores), checked against limits::kThreads.
CLI::Option* addThreadsOption(CLI::App& cmd, int& threads);

// Refuses (InputError naming the flag) a path whose extension is not ext (compared without case):
// an output flag writes one format, never another's bytes under its name.
void requireExtension(const std::string& flag, const std::string& path, const std::string& ext);

// Creates the folder a file will be written into.
void ensureParentFolder(const std::string& path);

// Per-channel min, max, mean and non-finite count of an image, one line each.
void printChannelSummary(const ImageF& img);

}  // namespace folar::cli
