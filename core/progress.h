// Progress: a thread-safe "label: 45% (3.2 s left)" line on stderr for long work, drawn only when
// stderr is a terminal (a log file gets no carriage returns) and only once the work has run for a
// second (quick work prints nothing).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace folar {

class Progress {
 public:
  // quiet: print nothing. Lines are redrawn in place (\r) at most every 0.25 s.
  Progress(std::string label, int64_t total, bool quiet);
  ~Progress();
  void advance(int64_t units);
  void finish();

 private:
  std::string label_;
  int64_t total_;
  bool quiet_;
  std::atomic<int64_t> done_{0};
  std::chrono::steady_clock::time_point start_, lastPrint_;
  std::mutex mutex_;
  bool finished_ = false, printed_ = false;
};

}  // namespace folar
