// What a rendered OpenEXR carries so that a reader can trust it without the command line (as pbrt's
// images do): the scene (its file's text), the camera matrices, the table files, the method and
// coloring; and, unless the image must be reproducible bit for bit (a golden set), the folar
// version and commit, the instruction set and the render time.
#pragma once

#include <string>
#include <vector>

#include "image_io.h"
#include "scene.h"
#include "view.h"

namespace folar::cli {

struct RenderInfo {
  std::string sceneText, scenePath, method, layout;
  ColoringMode coloring = ColoringMode::Raw;
  std::vector<std::string> tables;  // table file names (their cache keys)
  std::vector<View> views;          // one, or the two eyes
  double nearPlane = 0.01;
  std::string isa;
  double renderMs = 0;
};

// World to camera (x right, y up, z toward the viewer: the camera looks along -z) and world to
// NDC (x, y in [-1, 1] over the image, z = -1 at the near plane and 1 at infinity) of a view, as
// OpenEXR's m44f (Imath's convention: row vectors, p' = p M, translation in the last row).
Matrix44f worldToCamera(const View& view);
Matrix44f worldToNdc(const View& view, double nearPlane);

// The header attributes: folar.kind, folar.method, folar.coloring, folar.channels, folar.layout,
// folar.scene (path), folar.sceneJson, folar.tables, worldToCamera and worldToNDC (the first view;
// folar.right.* for a second eye), and unless reproducible: folar.version, folar.isa,
// folar.renderMs.
Attributes renderAttributes(const RenderInfo& info, bool reproducible);

}  // namespace folar::cli
