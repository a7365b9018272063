#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace folar {

Progress::Progress(std::string label, int64_t total, bool quiet)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      quiet_(quiet || !::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      lastPrint_(start_) {}

Progress::~Progress() { finish(); }

void Progress::advance(int64_t units) {
  const int64_t done = done_ += units;
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_ || now - lastPrint_ < std::chrono::milliseconds(250)) return;
  lastPrint_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0) return;
  printed_ = true;
  const double fraction = static_cast<double>(done) / static_cast<double>(total_);
  const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  std::fprintf(stderr, "\r%s: %3.0f%% (%.1f s left)   ", label_.c_str(), 100 * fraction, left);
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (quiet_ || !printed_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r%s: 100%% (%.1f s)          \n", label_.c_str(), elapsed);
}

}  // namespace folar
