#include "vertex_stage.h"

namespace folar {

Billboard billboardQuad(const Particle& particle, const CameraBasis& facing) {
  const Vec3d c(particle.center);
  const double radius = 0.5 * particle.size;
  Vec3d n = Vec3d(facing.position) - c;
  const double len = length(n);
  n = len > 0 ? n / len : -Vec3d(facing.forward);
  Vec3d right = cross(Vec3d(facing.up), n);
  if (length(right) < 1e-9) right = Vec3d(facing.right);  // eye straight above or below the centre
  right = normalize(right);
  const Vec3d up = cross(n, right);
  return {{c - right * radius - up * radius, c + right * radius - up * radius,
           c + right * radius + up * radius, c - right * radius + up * radius},
          right,
          up};
}

std::array<ClipVertex, 4> quadClipVertices(const std::array<Vec3d, 4>& corners, const Projection& proj) {
  std::array<ClipVertex, 4> cv;
  for (int i = 0; i < 4; ++i) cv[i] = proj.toClip(corners[i]);
  return cv;
}

}  // namespace folar
