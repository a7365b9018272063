// GL raster mode, the FOLAR billboard vertex stage as an engine writes it: the quad's corner (the
// host's billboardQuad, rounded to float) to clip space with the view's projection
// (raster/pipeline.cpp Projection::toClip, in float), world position and the particle's centre and
// radius as varyings (the thesis's v2f). GL clips at the near plane (z = w - 2 near gives
// z_ndc = -1 at w = near) and rasterizes with its own rule.
layout(location = 0) in vec3 aCorner;
layout(location = 1) in vec4 aCentreRadius;
uniform vec3 uCamPosition, uCamRight, uCamUp, uCamForward;
uniform float uFocal, uAspect, uShiftX, uShiftY, uNear;
out vec3 vWorld;
flat out vec4 vCentreRadius;
void main() {
  precise vec3 rel = vec3(aCorner.x - uCamPosition.x, aCorner.y - uCamPosition.y, aCorner.z - uCamPosition.z);
  float xv = dot3(rel, uCamRight), yv = dot3(rel, uCamUp), depth = dot3(rel, uCamForward);
  precise float x = xv * uFocal - uShiftX * depth;
  precise float y = yv * uFocal - uShiftY * depth;
  precise float z = depth - 2.0 * uNear;
  gl_Position = vec4(x / uAspect, y, z, depth);
  vWorld = aCorner;
  vCentreRadius = aCentreRadius;
}
