#include "cli_util.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "errors.h"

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
          if (used != s.size()) return "'" + s + "' is not a number; allowed range " + text;
        } catch (...) {
          return "'" + s + "' is not a number; allowed range " + text;
        }
        if (!std::isfinite(v) || v < lo || v > hi) return "value " + s + " is outside the allowed range " + text;
        return {};
      },
      "NUMBER in " + text);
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
    throw InputError(flag + " " + path + ": writes " + ext.substr(1) + " files; give a name ending in " + ext);
}

void ensureParentFolder(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

void printChannelSummary(const ImageF& img) {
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

}  // namespace folar::cli
