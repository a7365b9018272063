#include "view.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "errors.h"

namespace folar {

Projection makeProjection(const CameraBasis& camera, double fovYDeg, int width, int height) {
  Projection p;
  p.camera = camera;
  p.focal = 1.0 / std::tan(fovYDeg * std::numbers::pi / 360.0);
  p.aspect = double(width) / double(height);
  p.width = width;
  p.height = height;
  return p;
}

Projection makeProjection(const Scene& scene) {
  return makeProjection(scene.camera, scene.fovYDeg, scene.width, scene.height);
}

Projection makeFovProjection(const CameraBasis& camera, const EyeFov& fov, int width, int height) {
  const FovTangents t = fovTangents(fov);
  Projection p;
  p.camera = camera;
  p.focal = 2.0 / (t.up + t.down);
  p.aspect = t.aspect();
  p.shiftX = (t.right - t.left) / (t.up + t.down);
  p.shiftY = (t.up - t.down) / (t.up + t.down);
  p.width = width;
  p.height = height;
  return p;
}

ClipVertex Projection::toClip(const Vec3d& world) const {
  const Vec3d rel = world - Vec3d(camera.position);
  const double xv = dot(rel, Vec3d(camera.right)), yv = dot(rel, Vec3d(camera.up)),
               depth = dot(rel, Vec3d(camera.forward));
  // Without a shift the plain form, so a symmetric frustum keeps the mono bits (no -0 + 0).
  const double x = shiftX == 0 ? xv * focal : xv * focal - shiftX * depth;
  const double y = shiftY == 0 ? yv * focal : yv * focal - shiftY * depth;
  return {x / aspect, y, depth, world};
}

Vec3d Projection::pixelDirection(int px, int py) const {
  const double nx = (px + 0.5) / width * 2 - 1, ny = 1 - (py + 0.5) / height * 2;
  // The inverse of toClip: xv / depth = (nx aspect + shiftX) / focal, yv / depth = (ny + shiftY) / focal.
  return normalize(Vec3d(camera.forward) + Vec3d(camera.right) * ((nx * aspect + shiftX) / focal) +
                   Vec3d(camera.up) * ((ny + shiftY) / focal));
}

View monoView(const Scene& scene) { return {makeProjection(scene), scene.camera}; }

Vec3f eyePosition(const CameraBasis& head, double ipd, int side) {
  return Vec3f(Vec3d(head.position) + Vec3d(head.right) * (side * 0.5 * ipd));
}

std::array<View, 2> stereoViews(const Scene& scene) {
  if (!scene.stereo) throw InputError(scene.path + ": the scene has no stereo section");
  const StereoParams& st = *scene.stereo;
  const int width = st.width > 0 ? st.width : scene.width, height = st.height > 0 ? st.height : scene.height;
  std::array<View, 2> views;
  for (int e = 0; e < 2; ++e) {
    CameraBasis eye = scene.camera;
    eye.position = eyePosition(scene.camera, st.ipd, e == 0 ? -1 : 1);
    views[e].projection = st.fovLeft
                              ? makeFovProjection(eye, e == 0 ? *st.fovLeft : *st.fovRight, width, height)
                              : makeProjection(eye, scene.fovYDeg, width, height);
    views[e].facing = st.facing == BillboardFacing::Eye ? eye : scene.camera;
  }
  return views;
}

double backgroundDistance(const std::optional<Background>& bg, const Vec3d& eye, const Vec3d& dir) {
  if (!bg) return INFINITY;
  const double denom = dot(dir, bg->normal);
  if (denom == 0) return INFINITY;
  const double t = dot(bg->point - eye, bg->normal) / denom;
  return t > 0 ? t : INFINITY;
}

}  // namespace folar
