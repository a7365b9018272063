// The CPU rasterizer's set-up triangles (raster/setup.h SetupTriangle), one per entry, in the
// order the CPU shades them (particles back to front, then each particle's triangles). Layout
// std430, 192 bytes; the host's GpuTriangle (gl_renderer.cpp) mirrors it.
#extension GL_ARB_gpu_shader_int64 : require
struct SetupTriangle {
  dvec4 vertex[3];   // world position (xyz) and clip w of each vertex
  i64vec4 x;         // fixed-point screen x of the vertices (8 sub-pixel bits), w = twice the area
  i64vec4 y;         // fixed-point screen y (down), w = tie-rule mask (bit i: edge i includes 0)
  vec4 centreRadius; // the particle's centre and radius R (floats, as the CPU passes them)
  ivec4 bounds;      // pixel bounding box minX, maxX, minY, maxY (inclusive, on screen)
};
layout(std430, binding = 0) readonly buffer Triangles { SetupTriangle triangles[]; };
