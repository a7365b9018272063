// Vertex stage: a particle's billboard facing a point, and its corners in clip space.
//
// The thesis's billboard (thesis 3.4.1) is a square of side 2R centred on the particle, facing
// the eye (or, in stereo, the head's centre): right and up are perpendicular to the direction from
// the centre to the point it faces, with the facing camera's up vector as the hint. Its corners go
// to clip space through the view's projection; the fragment stage's varyings (the world position)
// travel with them.
#pragma once

#include <array>

#include "scene.h"
#include "view.h"

namespace folar {

// The quad of a particle facing a point: corners C +- R right +- R up, counter-clockwise as seen
// from facing.position, right and up perpendicular to (facing.position - C) (facing.up as the
// hint). The quad's own axes are returned too: they are the classic particle shader's (u, v).
struct Billboard {
  std::array<Vec3d, 4> corners;
  Vec3d right, up;
};
Billboard billboardQuad(const Particle& particle, const CameraBasis& facing);
inline std::array<Vec3d, 4> billboardCorners(const Particle& particle, const CameraBasis& facing) {
  return billboardQuad(particle, facing).corners;
}

// The quad's corners through the projection: clip positions with their world positions.
std::array<ClipVertex, 4> quadClipVertices(const std::array<Vec3d, 4>& corners, const Projection& proj);

}  // namespace folar
