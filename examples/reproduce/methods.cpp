#include "methods.h"

#include <stdexcept>

#include "errors.h"

namespace folar {

Method parseMethod(const std::string& name) {
  if (name == "folar") return Method::Folar;
  if (name == "raymarch") return Method::Raymarch;
  if (name == "particle") return Method::Particle;
  throw InputError("unknown method \"" + name + "\"; allowed: folar, raymarch, particle");
}

const char* methodName(Method method) {
  switch (method) {
    case Method::Folar:
      return "folar";
    case Method::Raymarch:
      return "raymarch";
    case Method::Particle:
      return "particle";
  }
  return "?";
}

int64_t estimateWork(const Scene& scene, const std::vector<View>& views, Method method, double step) {
  if (method == Method::Raymarch) {
    RaymarchSettings settings;
    settings.step = step;
    return estimateRaymarchWork(scene, views, settings);
  }
  int64_t total = 0;
  for (const View& v : views) total += estimateFragments(setupView(scene, v));
  return total;
}

std::vector<ImageF> renderViews(const Scene& scene, const std::vector<View>& views, Method method,
                                const FrameTables& tables, double step, int threads, int64_t* work,
                                const RenderControl& control) {
  if (method == Method::Raymarch) {
    RaymarchSettings settings;
    settings.step = step;
    settings.workLimit = control.workLimit;
    int64_t rows = 0;
    for (const View& v : views) rows += v.projection.height;
    Progress progress("ray-march", rows, !control.progress);
    settings.progress = &progress;
    RaymarchStats stats;
    std::vector<ImageF> images = renderRaymarchViews(scene, views, *tables.lsm, settings, threads, &stats);
    if (work) *work = stats.samples;
    return images;
  }
  RasterSettings settings;
  settings.workLimit = control.workLimit;
  Progress progress(methodName(method), frameTiles(views), !control.progress);
  settings.progress = &progress;
  RenderStats stats;
  std::vector<ImageF> images =
      method == Method::Folar ? renderFolarViews(scene, views, tables, threads, &stats, settings)
                              : renderParticleViews(scene, views, *tables.lsm, threads, &stats, settings);
  if (work) *work = stats.fragments;
  return images;
}

std::array<ImageF, 2> renderStereo(const Scene& scene, Method method, const FrameTables& tables, double step,
                                   int threads, int64_t* work) {
  const std::array<View, 2> eyes = stereoViews(scene);
  std::vector<ImageF> images = renderViews(scene, {eyes[0], eyes[1]}, method, tables, step, threads, work);
  return {std::move(images[0]), std::move(images[1])};
}

}  // namespace folar
