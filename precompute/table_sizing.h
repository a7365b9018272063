// Lookup tables sized to the scene ("tables": "auto", docs/scene-format.md): the smallest
// ray-mapped texture and light-model resolutions whose images stay within a stated bound of the
// thesis's tables (raymap 512^2, LSM 256^2, ILSM 256^3).
//
// The bound, measured by `folar reproduce` (report section "Tables sized to the scene"): against
// the same render with the thesis's tables, SSE(tau) and SSE(L) below 1e-3 (docs/method.md
// section 6) and the largest per-pixel difference of tau and of L below 1% of that image's
// largest value.
//
// The rule is a pure function of what the scene needs:
// - ray-mapped textures: the noise (amplitude alpha, frequency s0) sets the detail of tau that
//   bilinear texels must follow, N_noise = 64 (1 + alpha s0); a particle covering P pixels at most
//   cannot show more than a few texels per pixel, N_view = 8 P. N = min(N_noise, N_view), rounded
//   up on the grid kResolutionGrid and kept in [16, 512]. An eye inside a particle has no finite
//   footprint (N_view is unbounded).
// - the light models (LSM and ILSM, one resolution): their error is set by the x and lambda axes
//   (the density axis is interpolated only between the two samples around sigma and contributes
//   little), and grows with the density: 128 for sigma <= 5, 192 for sigma <= 50, else the
//   thesis's 256.
#pragma once

#include <array>
#include <string>

#include "scene.h"

namespace folar {

// Resolutions the rule chooses from (powers of two and 1.5 times powers of two).
inline constexpr std::array<int, 11> kResolutionGrid{16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512};

// What a scene asks of its tables.
struct TableNeeds {
  double footprintPx =
      0;  // largest particle diameter on screen over every view, pixels (+inf: an eye inside one)
  double alpha = 1, s0 = 1;  // the fog's noise amplitude and frequency
  double sigmaMax = 1;       // the largest density the scene renders
};

// The scene's needs: its particles' footprints in its views (the mono camera, or both eyes of a
// stereo scene), its fog's noise and its density.
TableNeeds tableNeeds(const Scene& scene);

// The rule above (pure; never larger than the thesis's tables).
TableResolutions sizeTables(const TableNeeds& needs);

// The resolutions a scene renders with: its own, or sizeTables(tableNeeds(scene)) when automatic.
TableResolutions resolvedTables(const Scene& scene);

// "raymap 96^2, LSM 128^2, ILSM 128^3" and, for automatic tables, what they were sized for.
std::string describeTables(const Scene& scene);

}  // namespace folar
