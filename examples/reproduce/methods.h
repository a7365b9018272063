// The three rendering methods behind one call, for the CLI, the study and the benchmarks:
// FOLAR, the ray-march baseline and the classic particle fog, each for one or several views.
#pragma once

#include <string>
#include <vector>

#include "pipeline.h"
#include "raymarch.h"

namespace folar {

enum class Method { Folar, Raymarch, Particle };

// "folar", "raymarch", "particle"; parseMethod throws std::invalid_argument naming the allowed ones.
Method parseMethod(const std::string& name);
const char* methodName(Method method);

// Limits and feedback for a render: a work limit (FOLAR and particle fragments, or the
// ray-march's density evaluations; 0 = none) checked before any shading, and a progress line.
struct RenderControl {
  int64_t workLimit = 0;
  bool progress = false;
};

// An estimate of a render's work, in the units of RenderControl::workLimit (no tables needed).
int64_t estimateWork(const Scene& scene, const std::vector<View>& views, Method method, double step);

// Renders the views with the method (step: the ray-march's). work counts FOLAR's and the
// particle shader's fragments, or the ray-march's density samples.
std::vector<ImageF> renderViews(const Scene& scene, const std::vector<View>& views, Method method,
                                const FrameTables& tables, double step, int threads, int64_t* work = nullptr,
                                const RenderControl& control = {});

// The scene's two eyes (stereoViews) rendered in one job, left then right.
std::array<ImageF, 2> renderStereo(const Scene& scene, Method method, const FrameTables& tables, double step,
                                   int threads, int64_t* work = nullptr);

}  // namespace folar
