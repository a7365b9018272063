// Stage checks: one function of folar_common.glsl evaluated per input, so that the tests compare
// each stage of the port with its C++ counterpart bit for bit (tests/glsl_test.cpp). The stage
// numbers are gl_renderer.h's Stage. Results: out[i] for input i, and out[count + i] for a
// second value where a stage has one.
layout(local_size_x = 64) in;
layout(std430, binding = 1) readonly buffer InputA { vec4 inA[]; };
layout(std430, binding = 2) readonly buffer InputB { vec4 inB[]; };
layout(std430, binding = 3) writeonly buffer Output { vec4 outV[]; };
uniform int uStage, uCount;
void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= uCount) return;
  vec4 a = inA[i], b = inB[i];
  vec4 r = vec4(0.0), aux = vec4(0.0);
  if (uStage == 0) r.x = expLane(a.x);
  else if (uStage == 1) r.x = logLane(a.x);
  else if (uStage == 2) r.x = atan2Lane(a.x, a.y);
  else if (uStage == 3) r.x = snoise(a.xyz);
  else if (uStage == 4) r.x = density(a.xyz);
  else if (uStage == 5) {
    ivec4 slots = facetSlots(traceFacet(a.xyz));
    r = facetWeights(-a.xyz, slots);
    aux = vec4(slots);
  } else if (uStage == 6) {
    RayOffset ray = rayOffset(a.xyz, b.xyz, vec3(0.0));
    r.xy = sampleFacets(ray, b.w);
  } else if (uStage == 7) r.xy = folarFragment(a.xyz, b.xyz, vec3(0.0), a.w, b.w);
  else if (uStage == 8) r = realisticColor(a.x, a.y);
  else if (uStage == 9) r.x = lsmRadiance(a.x);
  else if (uStage == 10) r.x = ilsmIntegratedAt(ilsmCoordOfX(a.x), a.y);
  outV[i] = r;
  outV[uCount + i] = aux;
}
