// Scene files (docs/scene-format.md): JSON, validated strictly. Every error names the file, the
// JSON path and the allowed values, and is thrown before any output is written.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "coloring.h"
#include "density.h"
#include "folar_shader.h"
#include "frames.h"

namespace folar {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Particle {
  Vec3f center;
  float size = 2.0f;  // billboard width; the spheroid radius R is size / 2
};

// An opaque plane behind (or through) the fog: it hides what lies beyond it and ends the rays
// (eq. 33's r_bg).
struct Background {
  Vec3d point, normal;
  Vec3f color{0, 0, 0};
};

enum class ColoringMode { Raw, Realistic };

struct TableResolutions {
  int raymap = 512, lsm = 256, ilsm = 256;
};

struct Scene {
  std::string path;
  // camera
  CameraBasis camera;
  double fovYDeg = 60.0;
  int width = 512, height = 512;
  double nearPlane = 0.01;
  // fog
  double sigma = 1.0;
  FogParams fog;
  RealisticParams realistic;  // fog colour and opacity, laser colour
  // laser
  LaserFrame laser;
  std::vector<Particle> particles;
  ColoringMode coloring = ColoringMode::Raw;
  FolarSettings folar;
  std::optional<Background> background;
  TableResolutions tables;
};

// Reads and validates a scene file; throws SceneError ("FILE: /json/path: problem; allowed ...").
Scene loadScene(const std::string& path);
// The same for JSON text (path is used in messages only).
Scene parseScene(const std::string& text, const std::string& path);

}  // namespace folar
