// parallelFor: run body(begin, end) over [0, count) in chunks on a fixed number of threads.
//
// Each index is handled exactly once by a pure function of the index, so results are the same
// bits for any thread count; only which thread runs a chunk varies. threads <= 1 runs inline.
#pragma once

#include <cstdint>
#include <functional>

namespace folar {

// Number of threads to use when the user asks for 0 ("all cores").
int defaultThreadCount();
// The thread count a user asked for: 0 means defaultThreadCount().
inline int resolveThreads(int requested) { return requested == 0 ? defaultThreadCount() : requested; }

void parallelFor(int64_t count, int64_t chunk, int threads,
                 const std::function<void(int64_t begin, int64_t end)>& body);

}  // namespace folar
