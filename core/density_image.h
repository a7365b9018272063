// The fog spheroid's density on a plane through its centre, as an image (folar density-slice).
#pragma once

#include <string>

#include "density.h"
#include "image_io.h"

namespace folar {

enum class SlicePlane { XY, XZ, YZ };

// Parses "xy", "xz" or "yz"; throws std::invalid_argument otherwise.
SlicePlane parseSlicePlane(const std::string& name);
const char* slicePlaneName(SlicePlane plane);

// Pixel (c, r) of an N x N slice sits at a = ((c+0.5)/N - 0.5)*2.5, b = (0.5 - (r+0.5)/N)*2.5
// (the framing of the ray-mapped textures, docs/method.md section 3.1: the unit spheroid spans 80% of the
// width), at v = (a, b, 0) for XY, (a, 0, b) for XZ and (0, a, b) for YZ. Channels R = Density, G = Texture,
// B = Distrib, A = 1. Evaluated 8 lanes at a time; identical bits for any thread count.
ImageF densitySlice(const FogParams& fog, SlicePlane plane, int resolution, int threads);

}  // namespace folar
