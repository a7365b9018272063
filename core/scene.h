// Scene files (docs/scene-format.md): JSON, validated strictly. Every error names the file, the
// JSON path and the allowed values, and is thrown before any output is written.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "coloring.h"
#include "density.h"
#include "errors.h"
#include "frames.h"

namespace folar {

// A scene file that cannot be rendered: the message names the file, the JSON path and what is allowed.
using SceneError = InputError;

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

// A field of view as four angles in degrees, each the extent from the view axis towards its side
// (OpenXR's XrFovf with angleLeft = -left and angleDown = -down). A scene file requires each in
// [-89, 89] with left + right >= 1 and up + down >= 1; an angle may be negative (a frustum
// entirely to one side of the axis).
struct EyeFov {
  double left, right, up, down;
};

// The tangents of a four-angle frustum's sides and its width / height ratio (square pixels).
struct FovTangents {
  double left, right, up, down;
  double aspect() const { return (left + right) / (up + down); }
};
FovTangents fovTangents(const EyeFov& fov);

// A mirrored copy for the other eye: left and right swapped.
inline EyeFov mirrored(const EyeFov& f) { return {f.right, f.left, f.up, f.down}; }

// The built-in "headset" preset (docs/scene-format.md): the left eye's angles; the right eye
// mirrors them. Illustrative of a consumer headset's per-eye field (about 94 x 96 degrees,
// wider towards the temple and downwards), not a measured profile of a particular device.
inline constexpr EyeFov kHeadsetFovLeftEye{50.0, 44.0, 46.0, 50.0};

enum class BillboardFacing { Center, Eye };

// Stereo rendering (docs/scene-format.md): the scene's camera is the head; the eyes sit at
// +-ipd/2 along its right vector with its axes. Without a field of view each eye uses the
// camera's own symmetric frustum and resolution, so ipd 0 gives each eye the mono image.
struct StereoParams {
  double ipd = 0.064;
  std::optional<EyeFov> fovLeft, fovRight;  // both or neither
  int width = 0, height = 0;                // per-eye resolution; 0: the camera's
  BillboardFacing facing = BillboardFacing::Center;
};

// The FOLAR fragment stage's two settings (docs/method.md section 4 steps 5 and 10): the chord midpoint M of
// step 5 (the fragment, as the thesis; or the exact midpoint C + v) and the attenuation of step 10 (the
// bounded scaled form exp(-sigma s lmax); or the thesis's exp(-sigma lmax)).
enum class MidpointMode { Fragment, Exact };
enum class AttenuationMode { Scaled, Thesis };

// Which FOLAR (docs/method.md section 8): the thesis's, or the plus variant, which weights the
// in-scattered light by the density at the quartiles of its weight along the lit range and
// attenuates it by the optical depth in front of them (it always uses the exact midpoint; the
// attenuation setting is the thesis variant's only).
enum class FolarVariant { Thesis, Plus };

struct FolarSettings {
  MidpointMode midpoint = MidpointMode::Fragment;
  AttenuationMode attenuation = AttenuationMode::Scaled;
  FolarVariant variant = FolarVariant::Thesis;
};

// Lookup-table resolutions: the thesis's 512 / 256 / 256, or sized to the scene (automatic: the
// renderer chooses them with precompute/table_sizing.h). A scene file without a "tables" section,
// or with "tables": "auto", is automatic; a scene made in code is not.
struct TableResolutions {
  int raymap = 512, lsm = 256, ilsm = 256;
  bool automatic = false;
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
  std::optional<StereoParams> stereo;
};

// Reads and validates a scene file; throws SceneError ("FILE: /json/path: problem; allowed ...").
Scene loadScene(const std::string& path);
// A scene file's bytes, read once (a render parses and records this text, not a second reading of
// a file that may have changed): a regular file of at most limits::kSceneFileBytes.
std::string readSceneText(const std::string& path);
// The same for JSON text (path is used in messages only).
Scene parseScene(const std::string& text, const std::string& path);

}  // namespace folar
