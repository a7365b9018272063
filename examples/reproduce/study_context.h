// What the sections of `folar reproduce` share: the options, the thesis's scenes, the tables and
// their samplers per density, the report folder, and one way to render a scene with a method.
#pragma once

#include <chrono>
#include <iosfwd>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lut_sampling.h"
#include "methods.h"
#include "study.h"
#include "tables.h"

namespace folar::study {

// A part of the report: its markdown, the CSV files it writes (name in the report folder, text
// with a header row) and the charts drawn from them (plot_study.py KIND CSV PNG).
struct CsvFile {
  std::string name, text;
};
struct Chart {
  std::string kind, csv, png;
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

struct StudyContext {
  const StudyOptions& options;
  std::ostream& log;
  std::chrono::steady_clock::time_point start;
  int size;                                             // render size of the thesis scenes
  std::vector<std::pair<std::string, Scene>> scenes;  // groups 1-5 by name, at `size`
  Scene benchA, benchB;                                 // the benchmark scenes, as loaded
  TableRequest request;                                 // the tables of every density used
  TableSet tables;
  RaymapSampler raymap;
  Samplers samplers;
  std::map<std::string, ImageF> convergedOf;  // groups 1-3 at sigma 1: the converged march

  StudyContext(const StudyOptions& o, std::ostream& log);
  // One view of the scene with the method (step: the ray-march's), with the study's tables.
  ImageF render(const Scene& scene, Method method, double step = 0.01) const;
  ImageF render(const Scene& scene, const Samplers& s, Method method, double step = 0.01) const;
  const Scene* scene(const std::string& name) const;  // nullptr if the folder lacks it
  std::string path(const std::string& file) const;     // inside the report folder
  std::string imagePath(const std::string& file) const;
  double elapsed() const;
};

// The report's sections, in order.
Section sseSection(StudyContext& c);             // SSE against step 0.01 and converged; images
Section timingSection(StudyContext& c);          // frame-time sweeps of scenes A and B
Section speedAccuracySection(StudyContext& c);   // FOLAR variants and ray-march steps against time
Section failureMapSection(StudyContext& c);      // FOLAR's error over view directions
Section headMotionSection(StudyContext& c);      // head roll and stereo eyes

}  // namespace folar::study
