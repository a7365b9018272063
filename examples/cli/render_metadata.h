// What a rendered OpenEXR carries so that a reader can trust it without the command line (as pbrt's
// images do): the scene (the text the render parsed, read once), the camera matrices, the table
// files, the method and coloring; and, unless the image must be reproducible bit for bit (a golden
// set), the scene text's SHA-256, the render id its other files share, the folar version and
// commit, the instruction set and the render time.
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
  std::string renderId;  // renderId() of the render (not in a reproducible header)
};

// The most of a scene's text a header holds as folar.sceneJson; a longer text is left out, and the
// header says so and how long it was (folar.sceneSha256 still identifies it).
inline constexpr size_t kHeaderSceneBytes = size_t(1) << 20;

// The id every file of one render carries (OpenEXR attribute and PNG text chunk folar.renderId):
// the first 128 bits of the SHA-256 of the scene text, the method, the coloring, the views' count
// and the image's channels and pixels, in hex. Two renders share an id only if they rendered the
// same text the same way to the same bits, so a pair whose ids differ is not one render's.
std::string renderId(const RenderInfo& info, const ImageF& image);
// The hex SHA-256 of bytes.
std::string sha256Hex(const std::string& bytes);

// World to camera (x right, y up, z toward the viewer: the camera looks along -z) and world to
// NDC (x, y in [-1, 1] over the image, z = -1 at the near plane and 1 at infinity) of a view, as
// OpenEXR's m44f (Imath's convention: row vectors, p' = p M, translation in the last row).
Matrix44f worldToCamera(const View& view);
Matrix44f worldToNdc(const View& view, double nearPlane);

// The header attributes: folar.kind, folar.method, folar.coloring, folar.channels, folar.layout,
// folar.scene (path), folar.sceneJson (or, for a text over kHeaderSceneBytes,
// folar.sceneJsonOmitted), folar.tables, worldToCamera and worldToNDC (the first view;
// folar.right.* for a second eye), and unless reproducible: folar.sceneSha256, folar.renderId,
// folar.version, folar.isa, folar.renderMs.
Attributes renderAttributes(const RenderInfo& info, bool reproducible);

}  // namespace folar::cli
