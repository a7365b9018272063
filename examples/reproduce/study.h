// The thesis's study end to end (folar reproduce): both methods on the thesis's scenes, the SSE
// of SPEC section 6 against the step-0.01 march and a converged one, timing sweeps of scenes A and
// B, and a report a person can read without opening anything else.
#pragma once

#include <iosfwd>
#include <string>

#include "scene.h"

namespace folar {

struct StudyOptions {
  std::string out;                         // report folder
  std::string scenesDir;                   // examples/scenes
  std::string tablesDir;                   // lookup-table cache
  int size = 128;                          // image width and height of the scene renders
  double convergedStep = 0.001;            // the converged reference's step
  double budgetSeconds = 60;               // for the timing sweeps
  bool full = false;                       // thesis sizes: 512^2 renders, sweeps up to 3000^2
  TableResolutions tables;                 // lookup-table resolutions
  int threads = 1;
  std::string plotScript;                  // chart script (python3 + matplotlib); empty: no charts
  int mapDirections = 200;                 // failure map: view directions on a Fibonacci sphere
  int mapSize = 32;                        // failure map: image width and height
};

// Writes DIR/report.md, DIR/sse.csv, DIR/timing.csv, DIR/speed_accuracy.csv (and .png when the
// plot script runs) and DIR/images/*.{exr,png}; progress on log.
void runStudy(const StudyOptions& options, std::ostream& log);

}  // namespace folar
