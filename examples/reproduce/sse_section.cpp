// Report section: the thesis's scenes with both methods, their images, and the normalised SSE of
// FOLAR against the step-0.01 march and a converged one (docs/method.md section 6).
#include <sstream>

#include "image_compare.h"
#include "image_preview.h"
#include "study_context.h"
#include "study_util.h"

namespace folar::study {

Section sseSection(StudyContext& c) {
  const StudyOptions& o = c.options;
  std::ostringstream sseCsv, images, sseTable;
  sseCsv << "scene,pair,channel,sse,pixels\n";
  sseTable << "| scene | pair | SSE tau (R) | SSE L (G) | SSE ln L (B) (pixels) |\n| --- | --- | ---: | ---: | --- |\n";
  images << "| scene | FOLAR | ray-march (step 0.01) | difference (heat map, R G B) |\n| --- | --- | --- | --- |\n";
  for (const auto& [name, scene] : c.scenes) {
    const bool raw = scene.coloring == ColoringMode::Raw;
    const ImageF folar = c.render(scene, Method::Folar);
    const ImageF march = c.render(scene, Method::Raymarch, 0.01);
    const std::string base = c.imagePath(name);
    writeExr(base + "-folar.exr", folar);
    writeExr(base + "-raymarch.exr", march);
    writePng(base + "-folar.png", c.size, c.size, 3, previewRgb(folar, !raw));
    writePng(base + "-raymarch.png", c.size, c.size, 3, previewRgb(march, !raw));
    writePng(base + "-heat.png", c.size, c.size, 3, differenceHeatmap(march, folar, {"R", "G", "B"}));
    images << "| " << name << " | ![](images/" << name << "-folar.png) | ![](images/" << name << "-raymarch.png) | ![](images/"
           << name << "-heat.png) |\n";
    c.log << "rendered " << name << " (" << fmt(c.elapsed(), "%.1f") << " s)\n";
    // SSE for groups 1-3 (raw), against step 0.01 and a converged march.
    if (!raw || name.rfind("group4", 0) == 0) continue;
    const ImageF converged = c.render(scene, Method::Raymarch, o.convergedStep);
    writeExr(base + "-converged.exr", converged);
    if (scene.sigma == 1.0) c.convergedOf[name] = converged;
    const std::pair<const char*, std::pair<const ImageF*, const ImageF*>> pairs[] = {
        {"FOLAR vs step 0.01", {&march, &folar}},
        {"FOLAR vs converged", {&converged, &folar}},
        {"step 0.01 vs converged", {&converged, &march}}};
    for (const auto& [label, imgs] : pairs) {
      const Comparison cmp = compareImages(*imgs.first, *imgs.second, {"R", "G", "B"}, 1e30);
      sseTable << "| " << name << " | " << label;
      for (const auto& ch : cmp.channels) {
        const std::string value = ch.sse.defined ? fmt(ch.sse.value) : "undefined";
        sseTable << " | " << value << (ch.name == "B" ? " (" + std::to_string(ch.sse.count) + ")" : "");
        sseCsv << name << "," << label << "," << ch.name << "," << value << "," << ch.sse.count << "\n";
      }
      sseTable << " |\n";
    }
  }
  std::ostringstream md;
  md << "## Normalised SSE (docs/method.md section 6)\n\n0 = identical up to a positive affine map, 2 = uncorrelated, "
     << "4 = inverted. ln L is compared where both images have L > 0 (pixel count in brackets). The step-0.01 march "
     << "does not resolve the beam core (docs/method.md section 5), so the converged comparison is the fairer one. "
     << "An independent implementation's figures at 64^2: FOLAR vs step 0.01, tau 0.011 / 0.015 / 0.020 and L 0.66 / "
     << "0.58 / 0.08 for groups 1 / 2 / 3; step 0.01 vs 0.001, L 0.25 / 0.35.\n\n"
     << sseTable.str() << "\n## Images\n\nPreviews: raw R = tau / max, G = L / max, B = ln L over its range; "
     << "realistic RGB with gamma 1/2.2. Heat map: largest |ray-march - FOLAR| over R, G, B, scaled to its "
     << "maximum (black, red, yellow, white).\n\n"
     << images.str();
  return {md.str(), {{"sse.csv", sseCsv.str()}}, {}};
}

}  // namespace folar::study
