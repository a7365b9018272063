// Coordinate frames: the camera basis and laser space (docs/method.md sections 0 and 4 step 5).
//
// Both are set up once per frame in double and stored as float for the per-fragment path.
#pragma once

#include <string>

#include "vec3.h"

namespace folar {

// "(x, y, z)" with 9 significant digits, for messages.
std::string describe(const Vec3d& v);

// Camera basis: forward = normalize(direction); up = the up hint Gram-Schmidt orthogonalised
// against forward (as Unity's LookRotation does); right = forward x up (world is right-handed,
// y up; image row 0 at the top, column 0 at the left).
struct CameraBasis {
  Vec3f position, forward, up, right;
};

// Throws std::invalid_argument naming the offending vector when the direction or the hint is
// zero or not finite, or the hint is parallel to the direction (angle below 1e-6 rad).
CameraBasis makeCameraBasis(const Vec3d& position, const Vec3d& direction, const Vec3d& upHint);

// Laser space: a rigid transform taking the laser's origin to 0 and its direction to +z.
// The x and y axes come from the branch-free orthonormal basis of Duff et al. (JCGT 2017),
// a pure function of the direction; a laser already along +z gets the identity rotation.
struct LaserFrame {
  Vec3f origin;
  Vec3f ex, ey, ez;  // laser-space axes in world space (rows of the rotation)

  template <class F>
  Vec3T<F> pointToLaser(const Vec3T<F>& p) const {
    const Vec3T<F> q = p - Vec3T<F>(origin);
    return dirToLaser(q);
  }
  template <class F>
  Vec3T<F> dirToLaser(const Vec3T<F>& v) const {
    return {dot(v, Vec3T<F>(ex)), dot(v, Vec3T<F>(ey)), dot(v, Vec3T<F>(ez))};
  }
};

// Throws std::invalid_argument when the direction is zero or not finite, or the origin is not finite.
LaserFrame makeLaserFrame(const Vec3d& origin, const Vec3d& direction);

}  // namespace folar
