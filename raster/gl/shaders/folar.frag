// The FOLAR fragment stage's entry point: the fragment's world position and background distance
// (exact raster mode: the CPU's perspective-correct interpolation in double at the pixel centre and
// its depth test; GL raster mode: the interpolated varying, float), then folarFragment and the
// coloring. Raw: (tau, L, 0, 0), blended One One; B = ln L is taken by resolve.frag. Realistic:
// the premultiplied colour, blended One OneMinusSrcAlpha (dst = C + (1 - C.a) dst).
uniform vec3 uEye;          // the view's eye, float (View::projection.camera.position)
uniform bool uRealistic;
uniform bool uHasBackground;
out vec4 outColor;

#ifdef FOLAR_RASTER_EXACT
uniform dvec3 uEyeD;        // the same eye, widened to double as the CPU does
uniform dvec3 uBgPoint, uBgNormal;
uniform int uHeight;
flat in int vTriangle;

// core/view.cpp backgroundDistance, double: false for +inf (no plane, parallel, or behind).
bool backgroundDistanceD(dvec3 eye, dvec3 dir, out double t) {
  precise double denom = dir.x * uBgNormal.x + dir.y * uBgNormal.y + dir.z * uBgNormal.z;
  if (!uHasBackground || denom == 0.0LF) return false;
  precise dvec3 rel = dvec3(uBgPoint.x - eye.x, uBgPoint.y - eye.y, uBgPoint.z - eye.z);
  precise double num = rel.x * uBgNormal.x + rel.y * uBgNormal.y + rel.z * uBgNormal.z;
  t = num / denom;
  return t > 0.0LF;
}

void main() {
  SetupTriangle tri = triangles[vTriangle];
  // raster/setup.h coverage(): edge functions at the pixel centre, fixed point, with the CPU's tie rule.
  int px = int(gl_FragCoord.x), py = uHeight - 1 - int(gl_FragCoord.y);
  int64_t cx = (int64_t(px) << 8) + 128l, cy = (int64_t(py) << 8) + 128l;
  int64_t e[3];
  for (int i = 0; i < 3; ++i) {
    int a = (i + 1) % 3, b = (i + 2) % 3;
    e[i] = (tri.x[b] - tri.x[a]) * (cy - tri.y[a]) - (tri.y[b] - tri.y[a]) * (cx - tri.x[a]);
    bool includeZero = ((tri.y.w >> i) & 1l) != 0l;
    if (e[i] < 0l || (e[i] == 0l && !includeZero)) discard;
  }
  // raster/setup.h interpolateWorld(): sum b_i P_i / w_i over sum b_i / w_i, b_i = e_i / area, in double.
  precise dvec3 num = dvec3(0.0LF);
  precise double den = 0.0LF;
  for (int i = 0; i < 3; ++i) {
    precise double b = double(e[i]) / double(tri.x.w) / tri.vertex[i].w;
    num = dvec3(num.x + tri.vertex[i].x * b, num.y + tri.vertex[i].y * b, num.z + tri.vertex[i].z * b);
    den += b;
  }
  precise dvec3 world = dvec3(num.x / den, num.y / den, num.z / den);
  precise dvec3 toFrag = dvec3(world.x - uEyeD.x, world.y - uEyeD.y, world.z - uEyeD.z);
  precise double distance = sqrt(toFrag.x * toFrag.x + toFrag.y * toFrag.y + toFrag.z * toFrag.z);
  double bg;
  bool hit = backgroundDistanceD(uEyeD, dvec3(toFrag.x / distance, toFrag.y / distance, toFrag.z / distance), bg);
  if (hit && distance > bg) discard;  // depth test: behind the opaque background
  vec3 fragment = vec3(float(world.x), float(world.y), float(world.z));
  vec3 centre = tri.centreRadius.xyz;
  float radius = tri.centreRadius.w;
  float bgDistance = hit ? float(bg) : kInf;
#else
uniform vec3 uBgPoint, uBgNormal;
in vec3 vWorld;
flat in vec4 vCentreRadius;

void main() {
  vec3 fragment = vWorld;
  vec3 centre = vCentreRadius.xyz;
  float radius = vCentreRadius.w;
  precise vec3 toFrag = vec3(fragment.x - uEye.x, fragment.y - uEye.y, fragment.z - uEye.z);
  float distance = length3(toFrag);
  float bgDistance = kInf;
  if (uHasBackground) {
    precise vec3 dir = vec3(toFrag.x / distance, toFrag.y / distance, toFrag.z / distance);
    float denom = dot3(dir, uBgNormal);
    precise vec3 rel = vec3(uBgPoint.x - uEye.x, uBgPoint.y - uEye.y, uBgPoint.z - uEye.z);
    precise float t = dot3(rel, uBgNormal) / denom;
    if (denom != 0.0 && t > 0.0) bgDistance = t;
  }
  if (distance > bgDistance) discard;
#endif
  vec2 raw = folarFragment(uEye, fragment, centre, radius, bgDistance);
  outColor = uRealistic ? realisticColor(raw.x, raw.y) : vec4(raw.x, raw.y, 0.0, 0.0);
}
