// GL raster mode, the FOLAR billboard vertex stage as an engine writes it: the quad's corner
// C + sx R right + sy R up in float (the particle's centre, radius and the quad's axes from the
// host's set-up stage, raster/setup.h setupView), to clip space with the view's projection
// (core/view.h Projection::toClip, in float), world position and the particle's centre and radius
// as varyings (the thesis's v2f). GL clips at the near plane (z = w - 2 near gives z_ndc = -1 at
// w = near) and rasterizes with its own rule.
layout(location = 0) in vec2 aCornerSign;
layout(location = 1) in vec4 aCentreRadius;
layout(location = 2) in vec3 aRight;
layout(location = 3) in vec3 aUp;
uniform vec3 uCamPosition, uCamRight, uCamUp, uCamForward;
uniform float uFocal, uAspect, uShiftX, uShiftY, uNear;
out vec3 vWorld;
flat out vec4 vCentreRadius;
void main() {
  precise float sr = aCornerSign.x * aCentreRadius.w, su = aCornerSign.y * aCentreRadius.w;
  precise vec3 corner = vec3(aCentreRadius.x + aRight.x * sr + aUp.x * su, aCentreRadius.y + aRight.y * sr + aUp.y * su,
                             aCentreRadius.z + aRight.z * sr + aUp.z * su);
  precise vec3 rel = vec3(corner.x - uCamPosition.x, corner.y - uCamPosition.y, corner.z - uCamPosition.z);
  float xv = dot3(rel, uCamRight), yv = dot3(rel, uCamUp), depth = dot3(rel, uCamForward);
  precise float x = xv * uFocal - uShiftX * depth;
  precise float y = yv * uFocal - uShiftY * depth;
  precise float z = depth - 2.0 * uNear;
  gl_Position = vec4(x / uAspect, y, z, depth);
  vWorld = corner;
  vCentreRadius = aCentreRadius;
}
