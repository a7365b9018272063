// Stage checks: one function of folar_common.glsl evaluated per input, so that the tests compare
// each stage of the port with its C++ counterpart bit for bit (tests/glsl_test.cpp). The stage
// numbers are gl_renderer.h's Stage. stage_check.comp runs them in a compute shader,
// stage_check.frag in a fragment shader (llvmpipe runs the two on different threads, whose
// floating-point modes may differ).
layout(std430, binding = 1) readonly buffer InputA { vec4 inA[]; };
layout(std430, binding = 2) readonly buffer InputB { vec4 inB[]; };
uniform int uStage, uCount;
void stageCheck(int i, out vec4 r, out vec4 aux) {
  vec4 a = inA[i], b = inB[i];
  r = vec4(0.0);
  aux = vec4(0.0);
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
  else if (uStage == 10) r.x = ilsmIntegratedAt(coordOfX(a.x), a.y);
  else if (uStage == 11) r.x = ilsmIntegratedIncrease(coordOfX(a.x), a.y, a.z);
  else if (uStage == 12) r.x = expm1Lane(a.x);
}
