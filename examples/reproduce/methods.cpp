#include "methods.h"

#include "errors.h"

#include <stdexcept>

namespace folar {

Method parseMethod(const std::string& name) {
  if (name == "folar") return Method::Folar;
  if (name == "raymarch") return Method::Raymarch;
  if (name == "particle") return Method::Particle;
  throw InputError("unknown method \"" + name + "\"; allowed: folar, raymarch, particle");
}

const char* methodName(Method method) {
  switch (method) {
    case Method::Folar: return "folar";
    case Method::Raymarch: return "raymarch";
    case Method::Particle: return "particle";
  }
  return "?";
}

std::vector<ImageF> renderViews(const Scene& scene, const std::vector<View>& views, Method method,
                                const FrameTables& tables, double step, int threads, int64_t* work) {
  if (method == Method::Raymarch) {
    RaymarchSettings settings;
    settings.step = step;
    RaymarchStats stats;
    std::vector<ImageF> images = renderRaymarchViews(scene, views, *tables.lsm, settings, threads, &stats);
    if (work) *work = stats.samples;
    return images;
  }
  RenderStats stats;
  std::vector<ImageF> images = method == Method::Folar ? renderFolarViews(scene, views, tables, threads, &stats)
                                                       : renderParticleViews(scene, views, *tables.lsm, threads, &stats);
  if (work) *work = stats.fragments;
  return images;
}

std::array<ImageF, 2> renderStereo(const Scene& scene, Method method, const FrameTables& tables, double step, int threads,
                                   int64_t* work) {
  const std::array<View, 2> eyes = stereoViews(scene);
  std::vector<ImageF> images = renderViews(scene, {eyes[0], eyes[1]}, method, tables, step, threads, work);
  return {std::move(images[0]), std::move(images[1])};
}

}  // namespace folar
