// folar density-slice: the fog spheroid's density on a plane through its centre.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli_util.h"
#include "commands.h"
#include "density_image.h"
#include "image_io.h"
#include "output_files.h"
#include "parallel.h"

namespace folar::cli {

CLI::App* DensitySliceCommand::add(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "density-slice", "Write the fog spheroid's density on a plane through its centre (OpenEXR + PNG)");
  cmd->add_option("--out", out, "OpenEXR output path")->capture_default_str();
  cmd->add_option("--png", png, "PNG preview path")->capture_default_str();
  cmd->add_flag("--no-png", noPng, "Do not write the PNG preview");
  cmd->add_option("--res", resolution, "Image width and height in pixels")
      ->check(CLI::Range(1, 16384))
      ->capture_default_str();
  cmd->add_option("--plane", plane, "Slice plane through the centre")
      ->check(CLI::IsMember({"xy", "xz", "yz"}))
      ->capture_default_str();
  cmd->add_option("--alpha", alpha, "Noise amplitude (0 = no noise)")
      ->check(finiteIn(limits::kNoiseAlpha))
      ->capture_default_str();
  cmd->add_option("--s0", s0, "Noise frequency scale")
      ->check(finiteIn(limits::kNoiseScale))
      ->capture_default_str();
  cmd->add_option("--v0", v0, "Noise offset x y z")->expected(3)->check(finiteIn(limits::kNoiseOffset));
  cmd->add_option("--intensity", intensity, "Peak density at the centre")
      ->check(finiteIn(limits::kIntensity))
      ->capture_default_str();
  addThreadsOption(*cmd, threads);
  addCommonOptions(*cmd, common, true);
  return cmd;
}

int DensitySliceCommand::run() const {
  FogParams fog;
  fog.alpha = static_cast<float>(alpha);
  fog.s0 = static_cast<float>(s0);
  fog.intensity = static_cast<float>(intensity);
  fog.v0 = {static_cast<float>(v0[0]), static_cast<float>(v0[1]), static_cast<float>(v0[2])};
  const SlicePlane slicePlane = parseSlicePlane(plane);
  const std::string isa = common.applyIsa();
  OutputFiles outputs({});
  requireExtension("--out", out, ".exr");
  outputs.claim("--out", out);
  if (!noPng) {
    requireExtension("--png", png, ".png");
    outputs.claim("--png", png);
  }
  const int workers = resolveThreads(threads);

  const auto start = std::chrono::steady_clock::now();
  const ImageF image = densitySlice(fog, slicePlane, resolution, workers);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<float>& density = image.channels[0];
  const float maxDensity = *std::max_element(density.begin(), density.end());
  double sum = 0;
  for (float d : density) sum += d;

  std::ostringstream params;
  params.precision(9);
  params << "alpha=" << fog.alpha << " s0=" << fog.s0 << " v0=(" << fog.v0.x << "," << fog.v0.y << ","
         << fog.v0.z << ") intensity=" << fog.intensity << " plane=" << slicePlaneName(slicePlane)
         << " resolution=" << resolution;
  outputs.writeExr(out, image,
                   {{"folar.kind", "density-slice"},
                    {"folar.parameters", params.str()},
                    {"folar.channels", "R=Density G=Texture B=Distrib A=1"}});
  if (!noPng) {
    // PNG preview: density / max density of the image, linear 8-bit gray.
    std::vector<unsigned char> gray(density.size());
    for (size_t i = 0; i < density.size(); ++i) {
      const float t = maxDensity > 0 ? density[i] / maxDensity : 0.0f;
      gray[i] = static_cast<unsigned char>(std::lround(std::clamp(t, 0.0f, 1.0f) * 255.0f));
    }
    outputs.writePng(png, image.width, image.height, 1, gray);
  }
  outputs.commit();
  std::ostream& log = common.info();
  log << "density slice " << resolution << "x" << resolution << " (" << params.str() << "), " << workers
      << " thread(s), isa " << isa << ", " << formatMs(seconds) << " ms\n";
  log << "  density: max " << maxDensity << ", mean " << sum / static_cast<double>(density.size()) << "\n";
  log << "  wrote " << out << " (R=Density G=Texture B=Distrib)\n";
  if (!noPng) log << "  wrote " << png << " (density / max, linear gray)\n";
  return 0;
}

}  // namespace folar::cli
