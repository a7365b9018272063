// Helpers shared by the parts of `folar reproduce` (study.cpp, head_motion.cpp): number
// formatting, atomic text files and the chart script.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "child_process.h"
#include "image_io.h"
#include "output_files.h"

namespace folar::study {

inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline std::string fmt(double v, const char* format = "%.4f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// fmt, or "undefined" for a number that is not finite (NaN: not measured or not defined).
inline std::string num(double v, const char* format = "%.4f") {
  return std::isfinite(v) ? fmt(v, format) : std::string("undefined");
}

// Writes a text file atomically.
inline void writeText(const std::string& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& temp) {
    std::ofstream out(temp);
    out << text;
    if (!out) throw std::runtime_error(path + ": cannot write");
  });
}

// Runs `python3 plotScript kind csv... png args...` (a child process: Ctrl-C stops it and folar,
// core/child_process.h); returns an empty note on success, else what went wrong.
inline std::string drawChart(const std::string& plotScript, const std::string& kind,
                             const std::vector<std::string>& csvPaths, const std::string& pngPath,
                             const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"/usr/bin/python3", plotScript, kind};
  argv.insert(argv.end(), csvPaths.begin(), csvPaths.end());
  argv.push_back(pngPath);
  argv.insert(argv.end(), args.begin(), args.end());
  const int code = runChild(argv);
  if (code == 0) return {};
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  return "The chart was not drawn (`" + command + "` exited with " + std::to_string(code) +
         "; its messages are above).";
}

}  // namespace folar::study
