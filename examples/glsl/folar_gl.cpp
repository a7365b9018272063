// folar-gl: renders a scene file with the GLSL port of FOLAR on a headless OpenGL 4.5 core
// context (Mesa llvmpipe through EGL's surfaceless platform), writing the same OpenEXR image as
// `folar render` (raw: R = tau, G = L, B = ln L, A = 1; realistic RGBA; stereo eyes side by side).
// llvmpipe's thread count is the environment's LP_NUM_THREADS (there is no --threads).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "cli_util.h"
#include "errors.h"
#include "gl_context.h"
#include "gl_renderer.h"
#include "image_io.h"
#include "output_files.h"
#include "parallel.h"
#include "scene.h"
#include "tables.h"

namespace {

struct RenderOptions {
  std::string scene, out;
  std::string tablesDir = folar::defaultCacheDir();
  std::string filtering = "exact", raster = "exact";
};

int runRender(const RenderOptions& o) {
  const folar::Scene scene = folar::loadScene(o.scene);
  const folar::gl::Filtering filtering = folar::gl::parseFiltering(o.filtering);
  const folar::gl::Raster raster = folar::gl::parseRaster(o.raster);
  // The output, checked before any work against the scene and the tables (as folar render does).
  folar::OutputFiles outputs(folar::renderInputs(o.scene, o.tablesDir, folar::tableRequestFor(scene, 1)));
  folar::cli::requireExtension("--out", o.out, ".exr");
  outputs.claim("--out", o.out);
  const folar::TableSet tables =
      folar::ensureTables(o.tablesDir, folar::tableRequestFor(scene, folar::defaultThreadCount()), std::cout);
  folar::gl::GlContext context;
  folar::gl::Renderer renderer(tables.raymap, tables.lsm, tables.ilsm, scene.sigma, filtering, raster);
  const auto start = std::chrono::steady_clock::now();
  const folar::ImageF image = renderer.render(scene);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool realistic = scene.coloring == folar::ColoringMode::Realistic;
  const char* threads = std::getenv("LP_NUM_THREADS");
  outputs.writeExr(o.out, image,
                   {{"folar.kind", "render"},
                    {"folar.method", "folar-glsl"},
                    {"folar.scene", o.scene},
                    {"folar.channels", realistic ? "realistic RGBA" : "R=tau G=L B=ln L A=1"},
                    {"folar.layout", scene.stereo ? "stereo side by side: left eye | right eye" : "mono"},
                    {"folar.gl.renderer", context.renderer()},
                    {"folar.gl.filtering", o.filtering},
                    {"folar.gl.raster", o.raster}});
  outputs.commit();
  std::printf(
      "rendered %s with the GLSL port (%s filtering, %s raster) on %s, LP_NUM_THREADS=%s: %dx%d, %.1f ms "
      "including the first frame's shader JIT (%s coloring)\n",
      o.scene.c_str(), o.filtering.c_str(), o.raster.c_str(), context.renderer().c_str(),
      threads ? threads : "(unset)", image.width, image.height, seconds * 1e3,
      realistic ? "realistic" : "raw");
  std::printf("  wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"folar-gl: the GLSL port of FOLAR on Mesa llvmpipe (headless EGL, OpenGL 4.5 core)"};
  app.require_subcommand(1);
  RenderOptions render;
  CLI::App* renderCmd = app.add_subcommand("render", "Render a scene file with the GLSL port (OpenEXR)");
  renderCmd->add_option("SCENE", render.scene, "Scene file (JSON, docs/scene-format.md)")->required();
  renderCmd->add_option("--out", render.out, "OpenEXR output path")->required();
  renderCmd->add_option("--tables-dir", render.tablesDir, "Lookup-table cache folder")->capture_default_str();
  renderCmd
      ->add_option("--filtering", render.filtering,
                   "Table sampling: exact (texelFetch, the C++ interpolation) or hardware (GL_LINEAR)")
      ->check(CLI::IsMember({"exact", "hardware"}))
      ->capture_default_str();
  renderCmd
      ->add_option("--raster", render.raster,
                   "Rasterization: exact (the CPU's coverage and double interpolation in the shader) or gl "
                   "(GL's rasterizer and float varyings, as an engine)")
      ->check(CLI::IsMember({"exact", "gl"}))
      ->capture_default_str();
  int threads = -1;
  renderCmd->add_option("--threads", threads,
                        "Not applicable: llvmpipe's threads are the environment's LP_NUM_THREADS");
  CLI::App* infoCmd = app.add_subcommand("info", "Create the headless context and print the GL renderer");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*renderCmd) {
      if (threads != -1)
        throw folar::InputError(
            "--threads does not apply to folar-gl: llvmpipe's rasterizer threads are set by the "
            "environment variable LP_NUM_THREADS when the context is created (for example "
            "LP_NUM_THREADS=2 folar-gl render ...)");
      return runRender(render);
    }
    if (*infoCmd) {
      folar::gl::GlContext context;
      std::printf("%s\n", context.renderer().c_str());
      return 0;
    }
  } catch (const folar::gl::GlUnavailable& e) {
    std::fprintf(stderr, "folar-gl: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "folar-gl: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
