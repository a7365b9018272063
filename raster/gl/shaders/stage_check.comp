// Stage checks in a compute shader: out[i] and out[count + i] (the second value where a stage has one).
layout(local_size_x = 64) in;
layout(std430, binding = 3) writeonly buffer Output { vec4 outV[]; };
void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= uCount) return;
  vec4 r, aux;
  stageCheck(i, r, aux);
  outV[i] = r;
  outV[uCount + i] = aux;
}
