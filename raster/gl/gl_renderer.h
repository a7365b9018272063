// The GLSL port of FOLAR (shaders/) driven through OpenGL 4.5 core: the project's tables as float
// textures, the scene's billboards set up by the CPU rasterizer's own set-up stage, blending as
// the CPU blends, the image read back in the project's row order (row 0 at the top).
//
// Needs a current context (GlContext). Uses the raster module through one function, setupView
// (raster/setup.h: particles back to front, their billboards' axes and set-up triangles), and
// core's scene, views and tables.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "image_io.h"
#include "lut.h"
#include "scene.h"
#include "view.h"

namespace folar::gl {

// exact: texelFetch and interpolation in the shader in the C++ order (cg::lerp); hardware: the
// driver's bilinear/trilinear filter (GL_LINEAR) at the texel-centre remapped coordinates.
enum class Filtering { Exact, Hardware };
// exact: each CPU set-up triangle (host-side vertex stage, fixed-point snapping, tie rule) drawn as
// its bounding box, coverage and the world position decided in the fragment shader as the CPU does
// (double); gl: the billboard vertex stage in GLSL and GL's own rasterization and float varyings,
// as an engine port renders.
enum class Raster { Exact, Gl };
Filtering parseFiltering(const std::string& name);  // "exact" | "hardware"; throws InputError
Raster parseRaster(const std::string& name);        // "exact" | "gl"
const char* filteringName(Filtering f);
const char* rasterName(Raster r);

// The stage checks of shaders/stage_check.glsl: one function of the port evaluated on each input
// (a, b), in a compute or a fragment shader, for the tests' comparisons with the C++ functions.
enum class Stage : int {
  Exp = 0,      // out.x = expLane(a.x)
  Log = 1,      // out.x = logLane(a.x)
  Atan2 = 2,    // out.x = atan2Lane(a.x, a.y)
  Snoise = 3,   // out.x = snoise(a.xyz)
  Density = 4,  // out.x = density(a.xyz) with the frame's fog
  Facets = 5,   // out = facetWeights(-d, facetSlots(traceFacet(d))), d = a.xyz; b = the slots (as floats)
  SampleFacets = 6,  // out.xy = sampleFacets(rayOffset(eye = a.xyz, fragment = b.xyz, centre 0), radius b.w)
  Fragment = 7,   // out.xy = folarFragment(eye a.xyz, fragment b.xyz, centre 0, radius a.w, background b.w)
  Realistic = 8,  // out = realisticColor(a.x, a.y)
  Lsm = 9,        // out.x = lsmRadiance(a.x)
  Ilsm = 10,      // out.x = ilsmIntegratedAt(coordOfX(a.x), a.y)
  IlsmIncrease = 11,  // out.x = ilsmIntegratedIncrease(coordOfX(a.x), a.y, a.z)
  Expm1 = 12,         // out.x = expm1Lane(a.x)
};
struct StageResult {
  std::vector<std::array<float, 4>> out, aux;
};

class Renderer {
 public:
  // Uploads the tables and compiles the programs for one density sigma (the LSM rows and ILSM
  // slices around it are chosen as LsmSampler and IlsmSampler do). Throws InputError
  // for a density outside the tables or [0.01, 100], std::runtime_error for a GL failure.
  Renderer(const RaymapTable& raymap, const LsmTable& lsm, const IlsmTable& ilsm, double sigma,
           Filtering filtering, Raster raster);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders each view (FOLAR with the view's eye), one image per view, channels R, G, B, A.
  std::vector<ImageF> renderViews(const Scene& scene, const std::vector<View>& views);
  // What folar render writes: the mono image, or a stereo scene's two eyes side by side.
  ImageF render(const Scene& scene);
  // Draws the scene's mono view into the framebuffer and waits for it (glFinish), no read-back:
  // what a frame costs an engine. For the benchmarks.
  void drawMono(const Scene& scene);

  // In a compute shader (out and aux), or a fragment shader (out only; aux stays empty).
  StageResult runStage(Stage stage, const Scene& scene, const std::vector<std::array<float, 4>>& a,
                       const std::vector<std::array<float, 4>>& b, bool inFragmentShader = false);

  Filtering filtering() const;
  Raster raster() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace folar::gl
