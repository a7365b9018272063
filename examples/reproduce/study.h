// The thesis's study end to end (folar reproduce): the thesis's claims against this run, both
// methods on the thesis's scenes, the SSE of docs/method.md section 6 against the step-0.01 march
// and a converged one, timing sweeps of scenes A and B at the thesis's sizes, speed against
// accuracy, failure maps of both methods, the head-motion experiment, tables sized to the scene,
// the limitations, and a report a person can read without opening anything else. One file per report section
// (study_context.h lists them).
#pragma once

#include <iosfwd>
#include <string>

#include "scene.h"

namespace folar {

struct StudyOptions {
  std::string out;               // report folder
  std::string scenesDir;         // examples/scenes
  std::string tablesDir;         // lookup-table cache
  int size = 128;                // image width and height of the scene renders
  double convergedStep = 0.001;  // the converged reference's step
  double budgetSeconds = 90;     // for the timing sweeps
  bool full = false;             // thesis sizes: 512^2 renders, sweeps up to 3000^2
  TableResolutions tables;       // lookup-table resolutions
  int threads = 1;
  std::string plotScript;                    // chart script (python3 + matplotlib); empty: no charts
  int timingFrames = 5;                      // frames per timing (median, min, max)
  int mapDirections = 320;                   // failure map: view directions on a Fibonacci sphere
  int mapSize = 32;                          // failure map: image width and height
  double rollStepDeg = 15, rollMaxDeg = 90;  // head roll
  double ipd = 0.064;                        // stereo eyes
};

// Writes DIR/report.md and DIR/report.html (the same report, images embedded), the CSV files of
// its sections, their charts (when the plot script runs) and DIR/images/*; progress on log.
void runStudy(const StudyOptions& options, std::ostream& log);

}  // namespace folar
