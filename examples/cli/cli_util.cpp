#include "cli_util.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "errors.h"
#include "isa.h"
#include "printable.h"

namespace folar::cli {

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
          if (used != s.size()) return "'" + printable(s) + "' is not a number; allowed range " + text;
        } catch (...) {
          return "'" + printable(s) + "' is not a number; allowed range " + text;
        }
        if (!std::isfinite(v) || v < lo || v > hi)
          return "value " + printable(s) + " is outside the allowed range " + text;
        return {};
      },
      "NUMBER in " + text);
}

namespace {
std::ostream& nullStream() {
  static std::ostream null(nullptr);
  return null;
}
}  // namespace

std::ostream& CommonOptions::info() const { return verbosity >= 1 ? std::cout : nullStream(); }
std::ostream& CommonOptions::detail() const { return verbosity >= 2 ? std::cout : nullStream(); }

std::string CommonOptions::applyIsa() const {
  setIsa(parseIsa(isa));
  return isaName(activeIsa());
}

void addCommonOptions(CLI::App& cmd, CommonOptions& options, bool isa) {
  cmd.add_flag_callback(
      "-q,--quiet", [&options] { options.verbosity = 0; }, "Print only errors");
  cmd.add_flag_callback(
      "-v,--verbose", [&options] { options.verbosity = 2; }, "Also print what is reused or built");
  if (isa)
    cmd.add_option("--isa", options.isa,
                   "Instruction set of the per-fragment kernels (default: the best this CPU has)")
        ->check(CLI::IsMember({"auto", "scalar", "sse4", "avx2", "avx512"}))
        ->capture_default_str();
}

CLI::Option* addThreadsOption(CLI::App& cmd, int& threads) {
  return cmd.add_option("--threads", threads, "Worker threads (0 = all cores)")
      ->check(rangeOf(limits::kThreads))
      ->capture_default_str();
}

void requireExtension(const std::string& flag, const std::string& path, const std::string& ext) {
  if (path.empty()) throw InputError(flag + ": the output path is empty");
  std::string got = std::filesystem::path(path).extension().string();
  for (char& ch : got) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (got != ext)
    throw InputError(flag + " " + path + ": writes " + ext.substr(1) + " files; give a name ending in " +
                     ext);
}

std::string formatMs(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", seconds * 1e3);
  return buf;
}

void ensureParentFolder(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

void printChannelSummary(std::ostream& log, const ImageF& img) {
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
    char line[200];
    std::snprintf(line, sizeof line, "  %-8s min %-13.6g max %-13.6g mean %-13.6g non-finite %zu\n",
                  img.channelNames[c].c_str(), lo, hi, finite ? sum / finite : NAN, nonFinite);
    log << line;
  }
}

}  // namespace folar::cli
