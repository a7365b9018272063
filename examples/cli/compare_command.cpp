// folar compare: two OpenEXR images against each other (docs/method.md section 6's SSE and idiff-style
// thresholds).
#include <cstdio>
#include <sstream>

#include "cli_util.h"
#include "commands.h"
#include "image_compare.h"
#include "image_preview.h"
#include "output_files.h"

namespace folar::cli {

CLI::App* CompareCommand::add(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare two OpenEXR images (exit 0 pass, 1 warning, 2 failure, 3 mismatch, 4 file error)");
  cmd->add_option("A", a, "Reference image")->required();
  cmd->add_option("B", b, "Image to compare")->required();
  cmd->add_option("--channels", channels, "Comma-separated channels (default: all)");
  cmd->add_option("--fail", fail, "Absolute difference that counts a pixel as differing")
      ->check(finiteIn(0, 1e30))
      ->capture_default_str();
  cmd->add_option("--failpercent", failPercent, "Percent of differing pixels allowed before failure")
      ->check(finiteIn(0, 100))
      ->capture_default_str();
  cmd->add_option("--hardfail", hardFail, "Any difference above this fails")->check(finiteIn(0, 1e30));
  cmd->add_option("--diff", diff, "Write |A - B| per channel as OpenEXR");
  cmd->add_option("--heatmap", heatmap, "Write a PNG heat map of the largest difference");
  addCommonOptions(*cmd, common, false);
  return cmd;
}

int CompareCommand::run() const {
  ImageF imgA, imgB;
  // Outputs are checked against both inputs and each other before anything is read.
  OutputFiles outputs({a, b});
  try {
    if (!diff.empty()) {
      requireExtension("--diff", diff, ".exr");
      outputs.claim("--diff", diff);
    }
    if (!heatmap.empty()) {
      requireExtension("--heatmap", heatmap, ".png");
      outputs.claim("--heatmap", heatmap);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "folar compare: file error: %s\n", e.what());
    return 4;
  }
  try {
    imgA = readExr(a);
    imgB = readExr(b);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "folar compare: file error: %s\n", e.what());
    return 4;
  }
  std::vector<std::string> names;
  if (channels.empty()) {
    names = imgA.channelNames;
  } else {
    std::stringstream list(channels);
    std::string item;
    while (std::getline(list, item, ',')) names.push_back(item);
  }
  if (imgA.channelNames.size() != imgB.channelNames.size() && channels.empty()) {
    std::fprintf(stderr, "folar compare: channel mismatch: %zu and %zu channels\n", imgA.channelNames.size(),
                 imgB.channelNames.size());
    return 3;
  }
  Comparison cmp;
  try {
    cmp = compareImages(imgA, imgB, names, fail);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "folar compare: %s\n", e.what());
    return 3;
  }
  const double pixels = double(imgA.width) * imgA.height;
  std::printf("%s vs %s: %dx%d\n", a.c_str(), b.c_str(), imgA.width, imgA.height);
  bool hard = cmp.nonFinite > 0, over = false, tooMany = false;
  for (const auto& c : cmp.channels) {
    std::printf("  %-3s SSE %s (over %lld px)  RMSE %.6g  PSNR %.2f dB  mean abs %.6g  max abs %.6g at (%d, %d)  "
                "mean rel %.6g  SSIM %.5f  over %g: %lld (%.3f%%)\n",
                c.name.c_str(), c.sse.defined ? std::to_string(c.sse.value).c_str() : "undefined (constant channel)",
                static_cast<long long>(c.sse.count), c.rmse, c.psnr, c.meanAbs, c.maxAbs, c.maxX, c.maxY, c.meanRelative,
                c.ssim, fail, static_cast<long long>(c.overThreshold), 100.0 * c.overThreshold / pixels);
    hard |= c.maxAbs > hardFail;
    over |= c.overThreshold > 0;
    tooMany |= 100.0 * c.overThreshold / pixels > failPercent;
  }
  if (cmp.nonFinite)
    std::printf("  non-finite values: %lld (first: %s)\n", static_cast<long long>(cmp.nonFinite), cmp.firstNonFinite.c_str());
  if (!diff.empty() || !heatmap.empty()) {
    try {
      ImageF d;
      const std::vector<unsigned char> heat = differenceHeatmap(imgA, imgB, names, &d);
      if (!diff.empty()) outputs.writeExr(diff, d, {{"folar.kind", "compare-diff"}});
      if (!heatmap.empty()) outputs.writePng(heatmap, imgA.width, imgA.height, 3, heat);
      outputs.commit();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "folar compare: file error: %s\n", e.what());
      return 4;
    }
  }
  if (hard || tooMany) {
    std::printf("FAILURE\n");
    return 2;
  }
  if (over) {
    std::printf("WARNING\n");
    return 1;
  }
  std::printf("PASS\n");
  return 0;
}

}  // namespace folar::cli
