// Stage checks in a fragment shader: input i = row * width + column of the framebuffer (GL rows).
uniform int uStageWidth;
out vec4 outColor;
void main() {
  int i = int(gl_FragCoord.y) * uStageWidth + int(gl_FragCoord.x);
  vec4 r = vec4(0.0), aux;
  if (i < uCount) stageCheck(i, r, aux);
  outColor = r;
}
