// Views: what one image is rendered for (an eye, its projection and the point its billboards
// face), shared by the rasterizer and the ray-march.
//
// A projection maps world points to clip space (the rasterizer's vertex stage) and pixels to world
// rays (the ray-march, the background plane); both use the same camera basis and frustum, so the
// two methods see the same pixels. Symmetric frusta come from a vertical field of view; asymmetric
// ones from four angles (OpenXR's XrFovf), as a headset's eyes have.
#pragma once

#include <array>
#include <optional>

#include "frames.h"
#include "scene.h"
#include "vec3.h"

namespace folar {

// A vertex in clip space (x, y, w; w = view depth) with its world position.
struct ClipVertex {
  double x, y, w;
  Vec3d world;
};

// Clip-space projection of a world point for a camera: with view-space coordinates (xv, yv, depth)
// along (right, up, forward), clip x = (xv focal - shiftX depth) / aspect, y = yv focal - shiftY
// depth, w = depth. A symmetric frustum has focal = 1 / tan(fov_y / 2), aspect = W / H and no
// shift; an asymmetric one (four angles, as OpenXR's XrFovf) comes from makeFovProjection.
struct Projection {
  CameraBasis camera;
  double focal;   // 1 / tan(fov_y / 2); 2 / (tan up + tan down) for four angles
  double aspect;  // width / height; (tan left + tan right) / (tan up + tan down) for four angles
  double shiftX = 0, shiftY = 0;  // (tan right - tan left), (tan up - tan down), over (tan up + tan down)
  int width, height;
  ClipVertex toClip(const Vec3d& world) const;
  // Unit direction of the ray from the eye through pixel (px, py)'s centre (row 0 at the top).
  Vec3d pixelDirection(int px, int py) const;
};

// The symmetric projection of a camera (vertical field of view in degrees, square pixels); the
// scene's own camera through the scene's.
Projection makeProjection(const CameraBasis& camera, double fovYDeg, int width, int height);
Projection makeProjection(const Scene& scene);
// The projection of a camera through a frustum given by four angles (degrees; EyeFov).
Projection makeFovProjection(const CameraBasis& camera, const EyeFov& fov, int width, int height);

// What one image is rendered for: the eye (its projection's camera: the eye's position, the
// head's axes) and the basis the billboards face (position and up hint).
struct View {
  Projection projection;
  CameraBasis facing;
};

// The scene's camera as one view (billboards face it).
View monoView(const Scene& scene);

// The position of an eye: the head's position + side * ipd / 2 * the head's right vector, side -1
// for the left eye and +1 for the right, in double, stored as float.
Vec3f eyePosition(const CameraBasis& head, double ipd, int side);

// The two eyes of a scene with a stereo section, left then right (throws std::invalid_argument
// without one). Each eye's projection comes from its four angles or, without them, the camera's
// field of view and the per-eye resolution; billboards face the head's centre or each eye.
std::array<View, 2> stereoViews(const Scene& scene);

// Distance along the unit ray (eye, dir) to the opaque background plane; +inf without one, or
// when the plane is behind the eye or parallel to the ray.
double backgroundDistance(const std::optional<Background>& background, const Vec3d& eye, const Vec3d& dir);

}  // namespace folar
