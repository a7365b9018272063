// Exact raster mode, vertex stage: each CPU set-up triangle is drawn as its pixel bounding box
// (two GL triangles, six vertices, no vertex attributes); the fragment stage decides coverage with
// the CPU's fixed-point edge functions and tie rule, so GL's own rasterization rule never decides
// which pixels a billboard covers. The vertex stage proper (toClip, snapping, near-plane and
// guard-band clipping) ran on the host in double: raster/setup.h setupView, the CPU's own set-up.
uniform int uWidth, uHeight;
flat out int vTriangle;
void main() {
  vTriangle = gl_VertexID / 6;
  const int corner[6] = int[6](0, 1, 2, 0, 2, 3);
  int c = corner[gl_VertexID % 6];
  ivec4 b = triangles[vTriangle].bounds;
  // Image rows go down from the top; GL's window rows go up from the bottom.
  float x0 = float(b.x), x1 = float(b.y + 1);
  float y0 = float(uHeight - 1 - b.w), y1 = float(uHeight - b.z);
  vec2 p = vec2(c == 1 || c == 2 ? x1 : x0, c >= 2 ? y1 : y0);
  gl_Position = vec4(p.x / float(uWidth) * 2.0 - 1.0, p.y / float(uHeight) * 2.0 - 1.0, 0.0, 1.0);
}
