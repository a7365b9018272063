// Realistic coloring's first pass: the background plane's colour (alpha 1) where the pixel
// centre's ray meets it, nothing elsewhere (core/view.cpp: Projection::pixelDirection and
// backgroundDistance, in double, so the same pixels are painted).
uniform dvec3 uEyeD, uForwardD, uRightD, uUpD, uBgPoint, uBgNormal;
uniform double uFocalD, uAspectD, uShiftXD, uShiftYD;
uniform int uWidth, uHeight;
uniform vec3 uBgColor;
out vec4 outColor;
void main() {
  int px = int(gl_FragCoord.x), py = uHeight - 1 - int(gl_FragCoord.y);
  precise double nx = (double(px) + 0.5LF) / double(uWidth) * 2.0LF - 1.0LF;
  precise double ny = 1.0LF - (double(py) + 0.5LF) / double(uHeight) * 2.0LF;
  precise double sx = (nx * uAspectD + uShiftXD) / uFocalD, sy = (ny + uShiftYD) / uFocalD;
  precise dvec3 ray = dvec3(uForwardD.x + uRightD.x * sx + uUpD.x * sy, uForwardD.y + uRightD.y * sx + uUpD.y * sy,
                            uForwardD.z + uRightD.z * sx + uUpD.z * sy);
  precise double len = sqrt(ray.x * ray.x + ray.y * ray.y + ray.z * ray.z);
  precise dvec3 dir = dvec3(ray.x / len, ray.y / len, ray.z / len);
  precise double denom = dir.x * uBgNormal.x + dir.y * uBgNormal.y + dir.z * uBgNormal.z;
  if (denom == 0.0LF) discard;
  precise dvec3 rel = dvec3(uBgPoint.x - uEyeD.x, uBgPoint.y - uEyeD.y, uBgPoint.z - uEyeD.z);
  precise double t = (rel.x * uBgNormal.x + rel.y * uBgNormal.y + rel.z * uBgNormal.z) / denom;
  if (!(t > 0.0LF)) discard;
  outColor = vec4(uBgColor, 1.0);
}
