#include "frames.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "errors.h"

namespace folar {

namespace {

Vec3f toFloat(const Vec3d& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Validate a direction-like vector and return it normalised.
Vec3d unitOrThrow(const Vec3d& v, const char* what) {
  if (!finite(v)) throw InputError(std::string(what) + " " + describe(v) + " is not finite");
  const double len = length(v);
  if (!(len > 0.0)) throw InputError(std::string(what) + " is the zero vector");
  return v / len;
}

}  // namespace

std::string describe(const Vec3d& v) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

CameraBasis makeCameraBasis(const Vec3d& position, const Vec3d& direction, const Vec3d& upHint) {
  if (!finite(position)) throw InputError("camera position " + describe(position) + " is not finite");
  const Vec3d forward = unitOrThrow(direction, "camera direction");
  const Vec3d hint = unitOrThrow(upHint, "camera up hint");
  // Gram-Schmidt: remove the hint's component along forward.
  const Vec3d upRaw = hint - forward * dot(hint, forward);
  const double sinAngle = length(upRaw);
  if (!(sinAngle > 1e-6))
    throw InputError("camera up hint " + describe(upHint) + " is parallel to the view direction " +
                     describe(direction) + "; it must make an angle with it");
  const Vec3d up = upRaw / sinAngle;
  const Vec3d right = cross(forward, up);
  return {toFloat(position), toFloat(forward), toFloat(up), toFloat(right)};
}

LaserFrame makeLaserFrame(const Vec3d& origin, const Vec3d& direction) {
  if (!finite(origin)) throw InputError("laser origin " + describe(origin) + " is not finite");
  const Vec3d n = unitOrThrow(direction, "laser direction");
  // Duff, Burgess, Christensen, Hery, Kensler, Liani, Villemin: "Building an Orthonormal Basis,
  // Revisited" (JCGT 6(1), 2017), listing 3. For n = +z it gives ex = +x, ey = +y.
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  const Vec3d ex{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  const Vec3d ey{b, sign + n.y * n.y * a, -n.y};
  return {toFloat(origin), toFloat(ex), toFloat(ey), toFloat(n)};
}

}  // namespace folar
