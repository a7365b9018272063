// Raw coloring's resolve pass: B = ln G with the project's logLane (-inf where G = 0), A = 1.
uniform sampler2D uAccumulated;
out vec4 outColor;
void main() {
  vec4 acc = texelFetch(uAccumulated, ivec2(gl_FragCoord.xy), 0);
  outColor = vec4(acc.r, acc.g, logLane(acc.g), 1.0);
}
