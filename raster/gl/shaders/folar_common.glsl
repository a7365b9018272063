// The FOLAR fragment stage in GLSL 4.30 core: a line-by-line port of raster/folar_shader.h and
// the functions it calls (core/lanes.h, core/cg.h, core/vec3.h, core/elementary.h, core/noise.h,
// core/density.h, core/icosahedron.h, core/frames.h, core/lut_sampling.h, core/coloring.h).
// Each function has the name of the C++ function it mirrors and keeps its order of operations,
// so that on an IEEE-exact implementation (Mesa llvmpipe) it returns the C++ float bits.
//
// Rules kept throughout (docs/porting.md):
//  - every float result that is a sum of products is declared `precise`: without it a compiler
//    may contract a*b + c into one fused multiply-add, or rewrite (1-f)a + f b as a + f(b-a)
//    (Mesa's flrp lowering), and either changes bits;
//  - no GLSL builtin whose rounding is unspecified: dot, length, normalize, mix, clamp, min, max,
//    exp, log, atan are written out (the builtins are allowed to be inexact or to fuse);
//    +, -, *, /, sqrt, floor, abs, comparisons and bit casts are the only float operations used;
//  - constants are written as the float the C++ code rounds them to (9 significant digits), not
//    as the double literal the C++ source spells.
//
// The host (glsl/gl_renderer.cpp) prepends "#version 430 core" and the #defines of the
// filtering mode (FOLAR_FILTER_EXACT or FOLAR_FILTER_HARDWARE); the uniforms below are the
// frame's FolarScene.

// ---- Frame inputs (FolarScene, FogParams, LaserFrame, the samplers' per-density set-up) ----
uniform float uSigma;           // FolarScene::sigma
uniform float uFogAlpha, uFogS0, uFogIntensity;
uniform vec3 uFogV0;
uniform vec3 uLaserOrigin, uLaserEx, uLaserEy, uLaserEz;
uniform bool uMidpointExact;    // FolarSettings::midpoint == Exact
uniform bool uAttenuationThesis;
// Tables: ray-mapped textures (RG = tau, r; one layer per group), LSM rows (R, N x S), ILSM (R = ln L, N x N x S).
uniform sampler2DArray uRaymap;
uniform sampler2D uLsm;
uniform sampler3D uIlsm;
uniform int uRaymapN, uLsmN, uIlsmN;
uniform int uLsmSlotLo, uLsmSlotHi, uLsmSlots;     // the density rows around sigma, and how many rows the texture has
uniform float uLsmWeight;                           // fv: the upper row's weight
uniform int uIlsmSlotLo, uIlsmSlotHi, uIlsmSlots;
uniform float uIlsmWeight;

// ---- core/lanes.h and core/cg.h ----
const float kInf = uintBitsToFloat(0x7f800000u);
const float kNaN = uintBitsToFloat(0x7fc00000u);
// NaN test on the bits (a compiler may fold x != x to false).
bool isNaN(float x) { return (floatBitsToUint(x) & 0x7fffffffu) > 0x7f800000u; }
// IEEE minNum/maxNum: if exactly one operand is NaN, the other is returned (GLSL min/max leave NaN undefined).
float minLane(float a, float b) { return (b < a || isNaN(a)) ? b : a; }
float maxLane(float a, float b) { return (a < b || isNaN(a)) ? b : a; }
float absLane(float x) { return uintBitsToFloat(floatBitsToUint(x) & 0x7fffffffu); }
vec3 absLane(vec3 a) { return vec3(absLane(a.x), absLane(a.y), absLane(a.z)); }
float copySign(float a, float b) {
  return uintBitsToFloat((floatBitsToUint(a) & 0x7fffffffu) | (floatBitsToUint(b) & 0x80000000u));
}
float cgClamp(float x, float a, float b) { return maxLane(a, minLane(b, x)); }
// (1 - f) a + f b, exact at f = 0 and 1; `precise` keeps the compiler from using a + f (b - a).
float cgLerp(float a, float b, float f) {
  precise float r = (1.0 - f) * a + f * b;
  return r;
}
float cgStep(float edge, float x) { return x >= edge ? 1.0 : 0.0; }

// ---- core/vec3.h: fixed order, ((x x' + y y') + z z'), division by the length ----
float dot3(vec3 a, vec3 b) {
  precise float r = a.x * b.x + a.y * b.y + a.z * b.z;
  return r;
}
vec3 cross3(vec3 a, vec3 b) {
  precise vec3 r = vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
  return r;
}
float length3(vec3 a) {
  precise float r = sqrt(dot3(a, a));
  return r;
}
vec3 normalize3(vec3 a) {
  precise float l = length3(a);
  precise vec3 r = vec3(a.x / l, a.y / l, a.z / l);
  return r;
}

// ---- core/elementary.h ----
float pow2i(int k) { return intBitsToFloat((k + 127) << 23); }

float expLane(float x) {
  precise float xc = minLane(maxLane(x, -104.0), 89.0);
  precise float k = floor(xc * 1.44269502 + 0.5);
  precise float r = xc - k * 0.693359375;
  r = r - k * -0.000212194442;
  precise float p = 0.000198756912;
  p = p * r + 0.00139819994;
  p = p * r + 0.00833345205;
  p = p * r + 0.0416657962;
  p = p * r + 0.166666657;
  p = p * r + 0.5;
  p = p * (r * r) + r + 1.0;
  int ki = int(k);
  int k1 = ki >> 1;
  precise float y = p * pow2i(k1) * pow2i(ki - k1);
  return isNaN(x) ? x : y;
}

float logLane(float x) {
  bool subnormal = x < 1.17549435e-38;
  precise float xs = subnormal ? x * 8388608.0 : x;
  int bits = floatBitsToInt(xs);
  int e = (bits >> 23) - 127 - (subnormal ? 23 : 0);
  float m = intBitsToFloat((bits & 0x007fffff) | 0x3f800000);  // mantissa in [1, 2)
  bool high = m > 1.41421354;
  precise float f = high ? m * 0.5 - 1.0 : m - 1.0;
  e = e + (high ? 1 : 0);
  float ef = float(e);
  precise float z = f * f;
  precise float h = 0.0703768358;
  h = h * f + -0.115146101;
  h = h * f + 0.116769984;
  h = h * f + -0.12420141;
  h = h * f + 0.142493233;
  h = h * f + -0.166680574;
  h = h * f + 0.200007141;
  h = h * f + -0.24999994;
  h = h * f + 0.333333313;
  precise float y = h * f * z;
  y = y + ef * -0.000212194442;
  y = y - 0.5 * z;
  precise float r = f + y;
  r = r + ef * 0.693359375;
  r = (x == kInf) ? kInf : r;
  r = (x == 0.0) ? -kInf : r;
  r = (x < 0.0) ? kNaN : r;
  return isNaN(x) ? x : r;
}

// e^x - 1 without the cancellation of expLane(x) - 1 near 0 (Kahan: (u - 1) x / ln u for
// |x| < 1/2, u = expLane(x); x itself where u rounds to 1), else u - 1.
float expm1Lane(float x) {
  float u = expLane(x);
  precise float ratio = x / logLane(u);
  precise float kahan = (u - 1.0) * ratio;
  float nearZero = (u == 1.0) ? x : kahan;
  precise float far = u - 1.0;
  return (absLane(x) < 0.5) ? nearZero : far;
}

float atanLane(float x) {
  float ax = absLane(x);
  bool far = ax > 2.41421366;
  bool mid = ax > 0.414213568;
  precise float t = mid ? (ax - 1.0) / (ax + 1.0) : ax;
  t = far ? -1.0 / ax : t;
  float base = mid ? 0.785398185 : 0.0;
  base = far ? 1.57079637 : base;
  precise float z = t * t;
  precise float h = 0.0805374458;
  h = h * z + -0.138776854;
  h = h * z + 0.199777111;
  h = h * z + -0.333329499;
  precise float y = base + (h * z * t + t);
  return isNaN(x) ? x : copySign(y, x);
}

// atan2(y, x), y first as in Cg; C99 Annex F special cases.
float atan2Lane(float y, float x) {
  float ax = absLane(x), ay = absLane(y);
  bool steep = ay > ax;
  precise float ratio = steep ? ax / ay : ay / ax;
  precise float a = atanLane(isNaN(ratio) ? 1.0 : ratio);
  a = steep ? 1.57079637 - a : a;
  a = (ax == kInf && ay == kInf) ? 0.785398185 : a;
  a = (ay == 0.0) ? 0.0 : a;
  a = (ax == 0.0 && ay != 0.0) ? 1.57079637 : a;
  a = (floatBitsToInt(x) < 0) ? 3.14159274 - a : a;  // negative x, including -0
  a = copySign(a, y);
  return (isNaN(x) || isNaN(y)) ? kNaN : a;
}

// ---- core/noise.h: keijiro's SimplexNoise3D with the exact integer gradient-tie rule ----
float mod289(float x) {
  precise float r = x - floor(x / 289.0) * 289.0;
  return r;
}
float permute(float x) {
  precise float r = mod289((x * 34.0 + 1.0) * x);
  return r;
}

// Gradient grid cell (x_, y_) of a hash, and 14 h in exact arithmetic (an even integer).
vec2 gradientIndex(float hash) {
  precise float j = hash - 49.0 * floor(hash / 49.0);
  precise float gx = floor(j / 7.0);
  precise float gy = floor(j - 7.0 * gx);
  return vec2(gx, gy);
}
float foldMeasure(vec2 gi) {
  precise float r = 14.0 - absLane(4.0 * gi.x - 13.0) - absLane(4.0 * gi.y - 13.0);
  return r;
}

vec3 hashGradient(float hash) {
  vec2 gi = gradientIndex(hash);
  precise float x = (gi.x * 2.0 + 0.5) / 7.0 - 1.0;
  precise float y = (gi.y * 2.0 + 0.5) / 7.0 - 1.0;
  precise float h = 1.0 - absLane(x) - absLane(y);
  // sh = -step(h, 0) with h <= 0 decided exactly on the integer grid (docs/noise-ties.md)
  float sh = -((foldMeasure(gi) <= 0.0) ? 1.0 : 0.0);
  precise float sx = floor(x) * 2.0 + 1.0;
  precise float sy = floor(y) * 2.0 + 1.0;
  precise vec3 grad = vec3(x + sx * sh, y + sy * sh, h);
  precise float norm = 1.79284286 - dot3(grad, grad) * 0.853734732;
  precise vec3 r = vec3(grad.x * norm, grad.y * norm, grad.z * norm);
  return r;
}

float cornerKernel(vec3 x) { return maxLane(0.600000024 - dot3(x, x), 0.0); }

float snoise(vec3 v) {
  const float cx = 0.166666672, cy = 0.333333343;  // float(1) / float(6), float(1) / float(3)
  // First corner
  precise float sv = v.x * cy + v.y * cy + v.z * cy;
  precise vec3 i = vec3(floor(v.x + sv), floor(v.y + sv), floor(v.z + sv));
  precise float si = i.x * cx + i.y * cx + i.z * cx;
  precise vec3 x0 = vec3(v.x - i.x + si, v.y - i.y + si, v.z - i.z + si);
  // Other corners
  vec3 g = vec3(cgStep(x0.y, x0.x), cgStep(x0.z, x0.y), cgStep(x0.x, x0.z));
  vec3 l = vec3(1.0 - g.x, 1.0 - g.y, 1.0 - g.z);
  vec3 i1 = vec3(minLane(g.x, l.z), minLane(g.y, l.x), minLane(g.z, l.y));
  vec3 i2 = vec3(maxLane(g.x, l.z), maxLane(g.y, l.x), maxLane(g.z, l.y));
  precise vec3 x[4];
  x[0] = x0;
  x[1] = vec3(x0.x - i1.x + cx, x0.y - i1.y + cx, x0.z - i1.z + cx);
  x[2] = vec3(x0.x - i2.x + cy, x0.y - i2.y + cy, x0.z - i2.z + cy);
  x[3] = vec3(x0.x - 0.5, x0.y - 0.5, x0.z - 0.5);
  vec3 ci = vec3(mod289(i.x), mod289(i.y), mod289(i.z));
  vec3 o[4];
  o[0] = vec3(0.0);
  o[1] = i1;
  o[2] = i2;
  o[3] = vec3(1.0);
  precise float sum = 0.0;
  precise float mp[4];
  for (int k = 0; k < 4; ++k) {
    precise float hash = permute(permute(permute(ci.z + o[k].z) + ci.y + o[k].y) + ci.x + o[k].x);
    vec3 grad = hashGradient(hash);
    precise float m = cornerKernel(x[k]);
    m = m * m;
    m = m * m;
    mp[k] = m * dot3(x[k], grad);
  }
  precise float r = 42.0 * (mp[0] + mp[1] + mp[2] + mp[3]);
  return r;
}

// fBm(p) = sum_{i=1..5} 0.5^i snoise(2^i p)
float fbm(vec3 p) {
  precise float sum = 0.0;
  float amplitude = 0.5, frequency = 2.0;
  for (int octave = 1; octave <= 5; ++octave) {
    precise vec3 q = vec3(p.x * frequency, p.y * frequency, p.z * frequency);
    sum = sum + amplitude * snoise(q);
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return sum;
}

// ---- core/density.h ----
float distrib(vec3 v) {
  precise float r = uFogIntensity * maxLane(1.0 - dot3(v, v), 0.0);
  return r;
}
float densityTexture(vec3 v) {  // C++ texture(fog, v)
  precise vec3 p = vec3(v.x * uFogS0 + uFogV0.x, v.y * uFogS0 + uFogV0.y, v.z * uFogS0 + uFogV0.z);
  precise float t = uFogAlpha * fbm(p) + 1.0;
  return cgClamp(t, 0.0, 2.0);
}
float density(vec3 v) {
  if (!(dot3(v, v) < 1.0)) return 0.0;
  precise float r = densityTexture(v) * distrib(v);
  return r;
}

// ---- core/icosahedron.h (tables 1-3 of the thesis) ----
const vec3 kVertices[12] = vec3[12](
    vec3(-0.850650787, -0.525731087, 0.0), vec3(-0.850650787, 0.525731087, 0.0),
    vec3(0.850650787, -0.525731087, 0.0), vec3(0.850650787, 0.525731087, 0.0),
    vec3(0.0, -0.850650787, -0.525731087), vec3(0.0, -0.850650787, 0.525731087),
    vec3(0.0, 0.850650787, -0.525731087), vec3(0.0, 0.850650787, 0.525731087),
    vec3(-0.525731087, 0.0, -0.850650787), vec3(0.525731087, 0.0, -0.850650787),
    vec3(-0.525731087, 0.0, 0.850650787), vec3(0.525731087, 0.0, 0.850650787));
const vec3 kConditionNormals[3] = vec3[3](vec3(-1.61803401, 2.61803389, 1.0), vec3(1.0, -1.61803401, 2.61803389),
                                          vec3(2.61803389, 1.0, -1.61803401));
// Row = octant of d (bit 0: d.x < 0, bit 1: d.y < 0, bit 2: d.z < 0), column = condition (N, X-, Y-, Z-).
const ivec4 kFacetTable[8] = ivec4[8](ivec4(0, 8, 12, 16), ivec4(1, 9, 13, 16), ivec4(2, 8, 14, 17),
                                      ivec4(3, 9, 15, 17), ivec4(4, 10, 12, 18), ivec4(5, 11, 13, 18),
                                      ivec4(6, 10, 14, 19), ivec4(7, 11, 15, 19));
// The vertex in each slot of a facet, -1 = null vertex.
const ivec4 kVertexTable[20] = ivec4[20](
    ivec4(4, 8, -1, 0), ivec4(4, -1, 2, 9), ivec4(1, 8, 6, -1), ivec4(3, -1, 6, 9), ivec4(-1, 5, 10, 0),
    ivec4(-1, 5, 2, 11), ivec4(1, 7, 10, -1), ivec4(3, 7, -1, 11), ivec4(1, 8, -1, 0), ivec4(3, -1, 2, 9),
    ivec4(1, -1, 10, 0), ivec4(3, -1, 2, 11), ivec4(4, 5, -1, 0), ivec4(4, 5, 2, -1), ivec4(1, 7, 6, -1),
    ivec4(3, 7, 6, -1), ivec4(4, 8, -1, 9), ivec4(-1, 8, 6, 9), ivec4(-1, 5, 10, 11), ivec4(-1, 7, 10, 11));

int traceFacet(vec3 d) {
  int octant = (d.x < 0.0 ? 1 : 0) + (d.y < 0.0 ? 2 : 0) + (d.z < 0.0 ? 4 : 0);
  vec3 a = absLane(d);
  bool xMinus = dot3(a, kConditionNormals[0]) < 0.0;
  bool yMinus = dot3(a, kConditionNormals[1]) < 0.0;
  bool zMinus = dot3(a, kConditionNormals[2]) < 0.0;
  int column = zMinus ? 3 : 0;
  column = yMinus ? 2 : column;
  column = xMinus ? 1 : column;
  return kFacetTable[octant][column];
}

ivec4 facetSlots(int facet) { return kVertexTable[facet]; }

// Eq. 30: w_s = max(1 - |w - n_v| / 0.99, 0), 0 for a null slot.
vec4 facetWeights(vec3 w, ivec4 slots) {
  vec4 weights;
  for (int s = 0; s < 4; ++s) {
    vec3 n = kVertices[max(slots[s], 0)];
    precise vec3 diff = vec3(w.x - n.x, w.y - n.y, w.z - n.z);
    precise float wi = maxLane(1.0 - length3(diff) / 0.99000001, 0.0);
    weights[s] = slots[s] == -1 ? 0.0 : wi;
  }
  return weights;
}

// ---- core/lut_sampling.h ----
// RaymapSampler::sample: bilinear, clamp to edge, at continuous (a, b); returns (tau, r).
vec2 raymapSample(int group, float a, float b) {
#ifdef FOLAR_FILTER_HARDWARE
  // The driver's bilinear filter at s = a/2.5 + 0.5, t = 0.5 - b/2.5 (texel centres, row 0 first).
  precise vec2 st = vec2(a / 2.5 + 0.5, 0.5 - b / 2.5);
  return textureLod(uRaymap, vec3(st, float(group)), 0.0).rg;
#else
  float n = float(uRaymapN);
  precise float cx = (a / 2.5 + 0.5) * n - 0.5;
  precise float cy = (0.5 - b / 2.5) * n - 0.5;
  float maxCoord = float(uRaymapN - 1);
  float x = cgClamp(cx, 0.0, maxCoord), y = cgClamp(cy, 0.0, maxCoord);
  float x0f = floor(x), y0f = floor(y);
  precise float fx = x - x0f, fy = y - y0f;
  int x0 = int(x0f), y0 = int(y0f);
  int x1 = min(x0 + 1, uRaymapN - 1), y1 = min(y0 + 1, uRaymapN - 1);
  vec2 t00 = texelFetch(uRaymap, ivec3(x0, y0, group), 0).rg;
  vec2 t10 = texelFetch(uRaymap, ivec3(x1, y0, group), 0).rg;
  vec2 t01 = texelFetch(uRaymap, ivec3(x0, y1, group), 0).rg;
  vec2 t11 = texelFetch(uRaymap, ivec3(x1, y1, group), 0).rg;
  float tau = cgLerp(cgLerp(t00.x, t10.x, fx), cgLerp(t01.x, t11.x, fx), fy);
  float r = cgLerp(cgLerp(t00.y, t10.y, fx), cgLerp(t01.y, t11.y, fx), fy);
  return vec2(tau, r);
#endif
}

// detail::axisIndex: continuous sample index of t on an n-sample axis, clamped: (i0, i1, f).
struct AxisIndex {
  int i0, i1;
  float f;
};
AxisIndex axisIndex(float t, int n) {
  precise float index = cgClamp(t, 0.0, 1.0) * float(n - 1);
  float i0f = floor(index);
  int i0 = int(i0f);
  precise float f = index - i0f;
  return AxisIndex(i0, min(i0 + 1, n - 1), f);
}

// Texture coordinate of axis coordinate t on an n-sample axis (docs/lut-format.md's GPU remap).
float texelCentre(float t, int n) {
  precise float s = (cgClamp(t, 0.0, 1.0) * float(n - 1) + 0.5) / float(n);
  return s;
}

// coordOfX: the table coordinate u = (ln x - ln X(0)) / 20 of a distance or ray offset x
// (ln 0 = -inf gives u = -inf, which every lookup clamps to sample 0).
const float kXLogMin = -10.0, kXLogSpan = 20.0;  // lut::kXLogMin, lut::kXLogSpan
float coordOfX(float x) {
  precise float r = (logLane(x) - kXLogMin) / kXLogSpan;
  return r;
}

// LsmSampler::radiance: L_sigma(x), linear in u, then between the two density rows.
float lsmRow(int slot, float u) {
  AxisIndex a = axisIndex(isNaN(u) ? 0.0 : u, uLsmN);
  return cgLerp(texelFetch(uLsm, ivec2(a.i0, slot), 0).r, texelFetch(uLsm, ivec2(a.i1, slot), 0).r, a.f);
}
float lsmRadiance(float x) {
  float u = coordOfX(x);  // log(0) = -inf: u = -inf samples 0
#ifdef FOLAR_FILTER_HARDWARE
  float su = texelCentre(isNaN(u) ? 0.0 : u, uLsmN);
  precise float sv = (float(uLsmSlotLo) + uLsmWeight + 0.5) / float(uLsmSlots);
  return textureLod(uLsm, vec2(su, sv), 0.0).r;
#else
  return cgLerp(lsmRow(uLsmSlotLo, u), lsmRow(uLsmSlotHi, u), uLsmWeight);
#endif
}

// IlsmSampler: ln L trilinear, then exp; linear below X(0), odd for mu < 0.
const float kX0 = 4.5399931e-05;  // float(X(0)) = float(exp(-10))

// IlsmSampler::Reading: what one lookup at (ux, |mu|) reads: the lambda sample index w0 and weight
// fw, the eight table values t[4 slice + 2 (lambda sample - w0) + (x sample - x0)], and L at
// max(|mu|, X(0)).
struct IlsmReading {
  int w0;
  float fw;
  float t[8];
  float value;
};
// IlsmSampler::read. With hardware filtering, value is the driver's trilinear filter (as an engine
// reads the table); the texels and the lambda weight, which integratedIncrease needs for the
// table's own differences (a filter cannot return them), are fetched in both modes.
IlsmReading ilsmRead(float ux, float am) {
  float ux0 = isNaN(ux) ? 0.0 : ux;  // x = NaN never reaches here; keep the fetch in range
  // lambda < X(0) reads the X(0) sample, w = 0.
  float uw = (am < kX0) ? 0.0 : coordOfX(am);
  AxisIndex x = axisIndex(ux0, uIlsmN), w = axisIndex(uw, uIlsmN);
  IlsmReading r;
  r.w0 = w.i0;
  r.fw = w.f;
  float lnL[2];
  for (int s = 0; s < 2; ++s) {
    int slot = s == 0 ? uIlsmSlotLo : uIlsmSlotHi;
    r.t[4 * s + 0] = texelFetch(uIlsm, ivec3(x.i0, w.i0, slot), 0).r;
    r.t[4 * s + 1] = texelFetch(uIlsm, ivec3(x.i1, w.i0, slot), 0).r;
    r.t[4 * s + 2] = texelFetch(uIlsm, ivec3(x.i0, w.i1, slot), 0).r;
    r.t[4 * s + 3] = texelFetch(uIlsm, ivec3(x.i1, w.i1, slot), 0).r;
    float nearL = cgLerp(r.t[4 * s + 0], r.t[4 * s + 1], x.f);
    float farL = cgLerp(r.t[4 * s + 2], r.t[4 * s + 3], x.f);
    lnL[s] = cgLerp(nearL, farL, w.f);
  }
#ifdef FOLAR_FILTER_HARDWARE
  precise float sd = (float(uIlsmSlotLo) + uIlsmWeight + 0.5) / float(uIlsmSlots);
  r.value = expLane(textureLod(uIlsm, vec3(texelCentre(ux0, uIlsmN), texelCentre(uw, uIlsmN), sd), 0.0).r);
#else
  r.value = expLane(cgLerp(lnL[0], lnL[1], uIlsmWeight));
#endif
  return r;
}

// IlsmSampler::integratedAt
float ilsmIntegratedAt(float ux, float mu) {
  float am = absLane(mu);
  float value = ilsmRead(ux, am).value;
  // lambda < X(0): L(X(0)) * lambda / X(0).
  precise float magnitude = (am < kX0) ? value * (am / kX0) : value;
  return copySign(magnitude, mu);
}

// IlsmSampler::integratedIncrease: L(muHi) - L(muLo) for muLo <= muHi, never negative. Across 0
// the two magnitudes add; on one side L(b) (1 - e^-increase) (plus the linear part below X(0)),
// with the increase of ln L from a to b summed from non-negative pieces of the table's own
// differences, per column (f_b - f_a)(T[w0 + 1] - T[w0]) within one interval, else
// (1 - f_a)(T_a[w0 + 1] - T_a[w0]) + (T_b[w0] - T_a[w0 + 1]) + f_b (T_b[w0 + 1] - T_b[w0]).
float ilsmIntegratedIncrease(float ux, float muLo, float muHi) {
  float aLo = absLane(muLo), aHi = absLane(muHi);
  bool across = muLo < 0.0 && muHi > 0.0;
  bool negative = muHi <= 0.0;
  float a = negative ? aHi : aLo, b = negative ? aLo : aHi;
  IlsmReading ra = ilsmRead(ux, a), rb = ilsmRead(ux, b);
  // Across 0: L(muHi) + L(-muLo), as integratedAt(muHi) - integratedAt(muLo) gives exactly.
  precise float magA = (a < kX0) ? ra.value * (a / kX0) : ra.value;
  precise float magB = (b < kX0) ? rb.value * (b / kX0) : rb.value;
  precise float sum = magB + magA;
  // One side: the increase of ln L from a to b (0 where both lie below X(0)).
  float ux0 = isNaN(ux) ? 0.0 : ux;
  float fx = axisIndex(ux0, uIlsmN).f;
  bool oneInterval = ra.w0 == rb.w0;
  float dLn[2];
  for (int s = 0; s < 2; ++s) {
    float perX[2];
    for (int k = 0; k < 2; ++k) {
      precise float slopeA = ra.t[4 * s + 2 + k] - ra.t[4 * s + k];
      precise float slopeB = rb.t[4 * s + 2 + k] - rb.t[4 * s + k];
      precise float within = (rb.fw - ra.fw) * slopeA;
      precise float spanning = (1.0 - ra.fw) * slopeA + (rb.t[4 * s + k] - ra.t[4 * s + 2 + k]) + rb.fw * slopeB;
      perX[k] = oneInterval ? within : spanning;
    }
    dLn[s] = cgLerp(perX[0], perX[1], fx);
  }
  float increase = cgLerp(dLn[0], dLn[1], uIlsmWeight);
  // L(b) - L(a) = L(b) (1 - e^-increase) above X(0); below it L is linear from L(X(0)) = ra.value.
  precise float linear = ra.value * ((minLane(b, kX0) - minLane(a, kX0)) / kX0);
  precise float oneSide = rb.value * -expm1Lane(-increase) + linear;
  return across ? sum : oneSide;
}

// ---- raster/folar_shader.h: docs/method.md section 4, one function per step ----
const float kParallelSine = 9.99999975e-05;  // 1e-4f

// Step 1: d = unit vector toward the eye, w = -d, v = offset from the centre to the ray's nearest point.
struct RayOffset {
  vec3 d, w, v;
};
RayOffset rayOffset(vec3 eye, vec3 fragment, vec3 centre) {
  precise vec3 toEye = vec3(eye.x - fragment.x, eye.y - fragment.y, eye.z - fragment.z);
  vec3 d = normalize3(toEye);
  precise vec3 l0 = vec3(eye.x - centre.x, eye.y - centre.y, eye.z - centre.z);
  precise float along = dot3(l0, d);
  precise vec3 v = vec3(l0.x - d.x * along, l0.y - d.y * along, l0.z - d.z * along);
  return RayOffset(d, -d, v);
}

// Step 3: texture coordinates (a, b) in group k.
vec2 groupCoords(vec3 w, vec3 v, float radius, int group) {
  bool zUp = group < 4, xUp = !zUp && group < 8;
  bool yUp = !zUp && !xUp;
  vec3 up = vec3(xUp ? 1.0 : 0.0, yUp ? 1.0 : 0.0, zUp ? 1.0 : 0.0);
  precise float along = dot3(up, w);
  precise vec3 proj = vec3(up.x - w.x * along, up.y - w.y * along, up.z - w.z * along);
  vec3 iu = normalize3(proj);
  vec3 ju = cross3(w, iu);
  precise vec2 ab = vec2(dot3(v, ju) / radius, dot3(v, iu) / radius);
  return ab;
}

// Steps 2-4: facet tracing, the three textures, the eq. 30 blend; returns normalised (tau_n, r_n).
vec2 sampleFacets(RayOffset ray, float radius) {
  ivec4 slots = facetSlots(traceFacet(ray.d));
  vec4 weights = facetWeights(ray.w, slots);
  precise float tau = 0.0, r = 0.0, sum = 0.0;
  for (int s = 0; s < 4; ++s) {
    if (!(weights[s] > 0.0)) continue;  // adds exactly +0 on the CPU
    int group = max(slots[s], 0);
    vec2 c = groupCoords(ray.w, ray.v, radius, group);
    vec2 texel = raymapSample(group, c.x, c.y);
    tau = tau + weights[s] * texel.x;
    r = r + weights[s] * texel.y;
    sum = sum + weights[s];
  }
  precise vec2 result = vec2(tau / sum, r / sum);
  return result;
}

// Steps 5-6: the lit range as offsets from M, empty when tMin > tMax.
struct RayRange {
  float tMin, tMax;
};
RayRange chordRange(float r, float rCam, float rBg) { return RayRange(cgClamp(-r, -rBg, rCam), cgClamp(r, -rBg, rCam)); }

// The ray in laser space: p = M, d toward the eye, s = |d.xy|, q = p.dXY/|dXY|, negC = -(p.dXY)/s^2.
struct LaserRay {
  vec3 p, d;
  float s, q, negC;
};
vec3 pointToLaser(vec3 p) {
  precise vec3 q = vec3(p.x - uLaserOrigin.x, p.y - uLaserOrigin.y, p.z - uLaserOrigin.z);
  return vec3(dot3(q, uLaserEx), dot3(q, uLaserEy), dot3(q, uLaserEz));
}
vec3 dirToLaser(vec3 v) { return vec3(dot3(v, uLaserEx), dot3(v, uLaserEy), dot3(v, uLaserEz)); }
LaserRay laserRay(vec3 midpoint, vec3 dWorld) {
  vec3 p = pointToLaser(midpoint), d = dirToLaser(dWorld);
  precise float s2 = d.x * d.x + d.y * d.y;
  precise float s = sqrt(s2);
  precise float pd = p.x * d.x + p.y * d.y;
  bool parallel = s2 == 0.0;
  float safeS = parallel ? 1.0 : s, safeS2 = parallel ? 1.0 : s2;
  precise float q = pd / safeS;
  precise float negC = -pd / safeS2;
  return LaserRay(p, d, s, parallel ? 0.0 : q, parallel ? 0.0 : negC);
}

// Step 7: clip to the half-line's side, p.z + t d.z >= 0.
RayRange clipToHalfLine(RayRange range, LaserRay ray) {
  float dz = ray.d.z, pz = ray.p.z;
  precise float tCross = -pz / (dz == 0.0 ? 1.0 : dz);
  bool up = dz > 0.0, down = dz < 0.0;
  range.tMin = up ? maxLane(range.tMin, tCross) : range.tMin;
  range.tMax = down ? minLane(range.tMax, tCross) : range.tMax;
  bool behind = dz == 0.0 && pz < 0.0;
  precise float emptied = range.tMin - 1.0;
  range.tMax = behind ? emptied : range.tMax;
  return range;
}

// Step 8: distance between the laser line and the ray.
float laserDistance(LaserRay ray) {
  bool parallel = ray.s == 0.0;
  float s = parallel ? 1.0 : ray.s;
  precise float across = absLane((ray.p.y * ray.d.x - ray.p.x * ray.d.y) / s);
  precise float radial = sqrt(ray.p.x * ray.p.x + ray.p.y * ray.p.y);
  return parallel ? radial : across;
}

// Step 9: the lit point nearest the laser, as an offset from M.
float nearestLitOffset(RayRange range, LaserRay ray) { return cgClamp(ray.negC, range.tMin, range.tMax); }

// Step 10's Q = (Lx(lmax s) - Lx(lmin s)) / s, with lambda s = q + t s, as the table's increase
// (never negative, ilsmIntegratedIncrease), and its s -> 0 limit.
float integratedRadiance(RayRange range, LaserRay ray, float x) {
  bool tiny = ray.s < kParallelSine;
  float s = tiny ? 1.0 : ray.s;
  float ux = coordOfX(x);
  precise float muLo = ray.q + range.tMin * s;
  precise float muHi = ray.q + range.tMax * s;
  precise float general = ilsmIntegratedIncrease(ux, muLo, muHi) / s;
  precise float radial = sqrt(x * x + ray.q * ray.q);
  precise float limit = (range.tMax - range.tMin) * lsmRadiance(radial) * expLane(-uSigma * absLane(ray.q));
  return tiny ? limit : general;
}

// Step 10's attenuation: scaled exp(-sigma (q + tMax s)) or the thesis's exp(-sigma (c + tMax)).
float laserAttenuation(RayRange range, LaserRay ray) {
  if (uAttenuationThesis) {
    precise float a = -uSigma * (range.tMax - ray.negC);
    return expLane(a);
  }
  precise float a = -uSigma * (ray.q + range.tMax * ray.s);
  return expLane(a);
}

// The fragment's raw result (tau, L).
vec2 folarFragment(vec3 eye, vec3 fragment, vec3 centre, float radius, float backgroundDistance) {
  RayOffset ray = rayOffset(eye, fragment, centre);
  vec2 s = sampleFacets(ray, radius);
  precise float tau = uSigma * radius * s.x;
  precise float r = s.y * radius;
  // Step 5: the chord midpoint, the fragment (thesis) or C + v (exact).
  precise vec3 cv = vec3(centre.x + ray.v.x, centre.y + ray.v.y, centre.z + ray.v.z);
  vec3 m = uMidpointExact ? cv : fragment;
  precise vec3 toEye = vec3(eye.x - m.x, eye.y - m.y, eye.z - m.z);
  float rCam = length3(toEye);
  precise float rBg = backgroundDistance - rCam;  // +inf without a background
  LaserRay laser = laserRay(m, ray.d);
  RayRange range = clipToHalfLine(chordRange(r, rCam, rBg), laser);
  if (range.tMin > range.tMax) return vec2(tau, 0.0);
  float x = laserDistance(laser);
  float tIn = nearestLitOffset(range, laser);
  precise vec3 nIn = vec3(m.x + ray.d.x * tIn, m.y + ray.d.y * tIn, m.z + ray.d.z * tIn);
  float q = integratedRadiance(range, laser, x);
  float a = laserAttenuation(range, laser);
  precise vec3 rel = vec3((nIn.x - centre.x) / radius, (nIn.y - centre.y) / radius, (nIn.z - centre.z) / radius);
  float dens = density(rel);
  // A zero factor makes L exactly 0 even where the thesis attenuation overflowed to +inf: +inf * 0
  // would be NaN.
  bool dark = q == 0.0 || tau == 0.0 || dens == 0.0;
  precise float L = q * a * tau * dens;
  return vec2(tau, dark ? 0.0 : L);
}

// ---- core/coloring.h: realistic coloring (eqs. 41-46), premultiplied for "over" blending ----
uniform vec3 uFogColor, uLaserColor;
uniform float uFogOpacity, uRealisticA, uRealisticB;
vec4 realisticColor(float tau, float L) {
  float aa = cgLerp(uFogOpacity, 0.0, expLane(-tau));
  precise float aL = uRealisticA * L;
  precise float ar = 1.0 - 1.0 / (1.0 + cgClamp(aL, 0.0, 1.0));
  precise float e = -uRealisticB * logLane(aL);
  precise float white = cgClamp(1.0 - expLane(e), 0.0, 1.0);
  float crR = cgLerp(uLaserColor.x, 1.0, white), crG = cgLerp(uLaserColor.y, 1.0, white),
        crB = cgLerp(uLaserColor.z, 1.0, white);
  precise vec4 c = vec4(uFogColor.x * aa + crR * ar, uFogColor.y * aa + crG * ar, uFogColor.z * aa + crB * ar,
                        aa * aa + ar * ar);
  return c;
}
