// What the sections of `folar reproduce` share: the options, the thesis's scenes, the tables and
// their samplers per density, the report folder, one way to render a scene with a method, and the
// findings each section measures for the claims table.
#pragma once

#include <array>
#include <chrono>
#include <cmath>
#include <iosfwd>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "lut_sampling.h"
#include "methods.h"
#include "study.h"
#include "study_analysis.h"
#include "tables.h"

namespace folar::study {

// A part of the report: its markdown, the CSV files it writes (name in the report folder, text
// with a header row) and the charts drawn from them (plot_study.py KIND CSV... PNG ARGS...).
struct CsvFile {
  std::string name, text;
};
struct Chart {
  std::string kind;
  std::vector<std::string> csv;  // inputs, in the report folder
  std::string png;
  std::vector<std::string> args;  // extra arguments after the PNG
};
struct Section {
  std::string markdown;
  std::vector<CsvFile> csv;
  std::vector<Chart> charts;
};

// The samplers of one table set: the ray-mapped textures, and the light scattering models at
// each density the study uses.
struct Samplers {
  const RaymapSampler* raymap;
  std::map<double, LsmSampler> lsm;
  std::map<double, IlsmSampler> ilsm;
  FrameTables at(double sigma) const { return {raymap, &lsm.at(sigma), &ilsm.at(sigma)}; }
};

// SSE of the three raw channels (tau, L, ln L); NaN where undefined.
using Sse3 = std::array<double, 3>;

// One method's summary over a failure map.
struct MapSummary {
  int cases = 0, failing = 0;  // cases, and those with SSE(L) >= kFailSse
  double medianTau = NAN, medianL = NAN;
  double p90L = NAN, maxL = NAN;         // 90th percentile (study_analysis.h's percentile) and largest SSE(L)
  double medianLnL = NAN, p90LnL = NAN;  // the same for SSE(ln L), over the cases where it is defined
  double maxAngleFailing = NAN;          // largest view-laser angle among failing view directions
  double minAngleOk = NAN;               // smallest view-laser angle among the others
};
inline constexpr double kFailSse = 1.0;  // SSE(L) >= 1: correlation 0.5 or less

// The report's names of FOLAR's two variants (scene.folar.variant; both render with Method::Folar).
inline constexpr const char* kFolarLabel = "FOLAR";      // the thesis variant, default settings
inline constexpr const char* kPlusLabel = "FOLAR plus";  // the plus variant

// The scene with FOLAR's variant set (the only way the study selects a variant: the scene's own
// setting, as a scene file's "folar": {"variant": ...} does).
inline Scene withVariant(Scene scene, FolarVariant variant) {
  scene.folar.variant = variant;
  return scene;
}

// What the sections measured, for the claims table and the limitations (study.cpp).
struct Findings {
  // Groups 1-3 (every density): FOLAR vs step 0.01, FOLAR vs converged, step 0.01 vs converged.
  std::map<std::string, Sse3> sseStep, sseConverged, sseMarch;
  // The same scenes with FOLAR's plus variant (docs/method.md section 8): vs step 0.01, vs converged.
  std::map<std::string, Sse3> sseStepPlus, sseConvergedPlus;
  std::map<std::string, BeamMetrics> beamFolar, beamConverged;
  // User-study proxy: mean 8-bit display difference of image pairs (thesis test sets).
  std::map<std::string, double> displayDiff;
  // Frame times: (method, scene, size).
  std::map<std::tuple<std::string, std::string, int>, Timing> timing;
  Timing stereoMono, stereoEyes;
  int stereoSize = 0;
  double marchSamplesPerPixelA = NAN;
  // Failure maps (method label -> summary; kFolarLabel and kPlusLabel the two variants), overlapping
  // particles.
  std::map<std::string, MapSummary> viewMap, laserMap;
  double viewSphereFailFraction = NAN;     // thesis attenuation: share of view directions failing
  std::map<std::string, Sse3> overlap;     // "one particle" / "two overlapping": FOLAR vs converged
  Sse3 referenceStep{NAN, NAN, NAN};       // converged vs half its step at the map size, Group 1
  Sse3 referenceStepLarge{NAN, NAN, NAN};  // the same at the report's render size
  std::map<std::string, Sse3>
      referenceStepOf;  // groups 1-3 at sigma 1, the report's size (group1: referenceStepLarge)
  double referenceHalfStep = NAN;
  std::map<std::string, double> nearParallelMedianL;  // laser placements within 10 degrees of the view
  double group3ThesisL = NAN, group3DefaultL = NAN;   // Group 3 at the report's size, SSE(L) vs converged
  double mapCoreFraction = NAN;                       // mean share of beam-core pixels in the view map
  // Head motion.
  double folarRollTauMin = NAN, folarRollTauMax = NAN, classicRollTauFirst = NAN, classicRollTauLast = NAN;
  double folarDiffTau = NAN, classicDiffTau = NAN;
  // Tables sized to the scene.
  int autoRaymap = 0, autoLight = 0, rulePasses = 0, ruleCases = 0;
  double autoWorstRelTau = NAN, autoWorstRelL = NAN, buildFullSeconds = NAN, buildAutoSeconds = NAN;
  double memoryFullBytes = NAN, memoryAutoBytes = NAN;
  std::string ruleFailures;  // the cases where the rule's choice missed the bound
};

struct StudyContext {
  const StudyOptions& options;
  std::ostream& log;
  std::chrono::steady_clock::time_point start;
  int size;                                           // render size of the thesis scenes
  std::vector<std::pair<std::string, Scene>> scenes;  // groups 1-5 by name, at `size`
  Scene benchA, benchB;                               // the benchmark scenes, as loaded
  TableRequest request;                               // the tables of every density used
  TableSet tables;
  RaymapSampler raymap;
  Samplers samplers;
  std::map<std::string, ImageF> convergedOf;  // groups 1-3 (every density): the converged march
  Findings findings;

  StudyContext(const StudyOptions& o, std::ostream& log);
  // One view of the scene with the method (step: the ray-march's), with the study's tables.
  ImageF render(const Scene& scene, Method method, double step = 0.01) const;
  ImageF render(const Scene& scene, const Samplers& s, Method method, double step = 0.01) const;
  const Scene* scene(const std::string& name) const;  // nullptr if the folder lacks it
  std::string path(const std::string& file) const;    // inside the report folder
  std::string imagePath(const std::string& file) const;
  double elapsed() const;
};

// The report's sections, in order of measurement (study.cpp puts the claims table first).
Section sseSection(StudyContext& c);            // SSE against step 0.01 and converged; images; beam
Section timingSection(StudyContext& c);         // frame-time sweeps of scenes A and B, stereo
Section speedAccuracySection(StudyContext& c);  // FOLAR variants and ray-march steps against time
Section failureMapSection(StudyContext& c);     // both methods over view, laser angle and offset
Section plusTargetsSection(StudyContext& c);    // the plus variant against its design targets
Section headMotionSection(StudyContext& c);     // head roll and stereo eyes, against the converged march
Section tableSizeSection(StudyContext& c);      // tables sized to the scene: error against resolution
Section claimsSection(StudyContext& c);         // the thesis's claims against the findings
Section limitationsSection(StudyContext& c);    // what limits these measurements, measured

}  // namespace folar::study
