// The three rendering methods behind one call, for tests that loop over them (the CLI's own
// dispatcher lives with the application, examples/reproduce/methods.h, which tests do not include).
#pragma once

#include <array>
#include <vector>

#include "pipeline.h"
#include "raymarch.h"

namespace folar::test {

enum class Method { Folar, Raymarch, Particle };
inline const char* methodName(Method m) {
  return m == Method::Folar ? "folar" : m == Method::Raymarch ? "raymarch" : "particle";
}

inline std::vector<ImageF> renderViews(const Scene& scene, const std::vector<View>& views, Method method,
                                       const FrameTables& tables, double step, int threads) {
  switch (method) {
    case Method::Folar:
      return renderFolarViews(scene, views, tables, threads);
    case Method::Particle:
      return renderParticleViews(scene, views, *tables.lsm, threads);
    case Method::Raymarch:
      break;
  }
  RaymarchSettings settings;
  settings.step = step;
  return renderRaymarchViews(scene, views, *tables.lsm, settings, threads);
}

inline std::array<ImageF, 2> renderStereo(const Scene& scene, Method method, const FrameTables& tables,
                                          double step, int threads) {
  const std::array<View, 2> eyes = stereoViews(scene);
  std::vector<ImageF> images = renderViews(scene, {eyes[0], eyes[1]}, method, tables, step, threads);
  return {std::move(images[0]), std::move(images[1])};
}

}  // namespace folar::test
