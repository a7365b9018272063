// The head-motion experiment of `folar reproduce` (the reason FOLAR exists): a head roll and
// stereo eyes, FOLAR and the classic particle fog each against the ray-march of the same pose.
#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "pipeline.h"

namespace folar {

struct HeadMotionOptions {
  std::string out;         // report folder: writes head_roll.csv/.png, stereo.csv/.png, images/
  std::string plotScript;  // chart script; empty: no charts
  int threads = 1;
  double rollStepDeg = 15, rollMaxDeg = 90;
  double ipd = 0.064;
  double step = 0.01;  // the ray-march's
};

// The head rolled by `degrees` about its view axis, to the right (up turns towards right).
CameraBasis rolledHead(const CameraBasis& head, double degrees);

// Runs both parts and returns the report's markdown section. rollScene: Group 1 (raw); stereo
// scenes: groups 1-3 (raw), each at the report's size; tables for their density.
std::string runHeadMotion(const HeadMotionOptions& options, const Scene& rollScene,
                          const std::vector<std::pair<std::string, Scene>>& stereoScenes, const FrameTables& tables,
                          std::ostream& log);

}  // namespace folar
