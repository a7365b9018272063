// Report section: the thesis's scenes with both methods, their images and per-channel difference
// heat maps, the normalised SSE of FOLAR against the step-0.01 march and the converged one
// (docs/method.md section 6), and the beam's width, axis and profile in each. On groups 1-3 also
// FOLAR's plus variant (docs/method.md section 8): its SSE against the same marches and its images
// beside the thesis variant's and the converged march's.
#include <cmath>
#include <sstream>

#include "image_compare.h"
#include "image_preview.h"
#include "plus_targets.h"
#include "study_context.h"
#include "study_util.h"

namespace folar::study {

namespace {

Sse3 sse3(const ImageF& reference, const ImageF& image) {
  const Comparison cmp = compareImages(reference, image, {"R", "G", "B"}, 1e30);
  Sse3 s;
  for (int k = 0; k < 3; ++k) s[k] = cmp.channels[k].sse.defined ? cmp.channels[k].sse.value : NAN;
  return s;
}

// One channel (luminance of a realistic image) as an image, for its heat map.
ImageF luminance(const ImageF& rgb) {
  ImageF y(rgb.width, rgb.height, {"Y"});
  for (size_t i = 0; i < y.channels[0].size(); ++i)
    y.channels[0][i] =
        0.2126f * rgb.channels[0][i] + 0.7152f * rgb.channels[1][i] + 0.0722f * rgb.channels[2][i];
  return y;
}

}  // namespace

Section sseSection(StudyContext& c) {
  const StudyOptions& o = c.options;
  Findings& f = c.findings;
  std::ostringstream sseCsv, images, sseTable, beamCsv, beamTable, variants;
  sseCsv << "scene,pair,channel,sse,pixels\n";
  sseTable << "| scene | pair | SSE tau (R) | SSE L (G) | SSE ln L (B) (pixels) |\n| --- | --- | ---: | ---: "
              "| --- |\n";
  images << "| scene | FOLAR | ray-march (step 0.01) | tau or luminance | L | ln L |\n| --- | --- | --- | "
            "--- | --- | --- |\n";
  variants << "| scene | FOLAR (thesis variant) | FOLAR plus | converged march | SSE L (G): thesis / plus | "
              "SSE ln L (B): "
              "thesis / plus | L, thesis vs converged | L, plus vs converged |\n| --- | --- | --- | --- | "
              "---: | ---: | --- | --- |\n";
  beamCsv << "scene,method,total_L,half_light_distance,glow_share,printed_share,share_L_off_chord,mean_tau,"
             "elongated,axis_deg,"
             "length_px\n";
  beamTable << "| scene | glow area FOLAR / converged | L >= 1 area FOLAR / converged | half-light distance "
               "FOLAR / "
               "converged | share of L off the chord FOLAR / converged | mean tau "
               "FOLAR / converged | beam axis FOLAR / converged (deg) | beam length FOLAR / converged (px) | "
               "profile "
               "correlation |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::map<std::string, std::vector<unsigned char>> previewFolar, previewMarch;
  for (const auto& [name, scene] : c.scenes) {
    const bool raw = scene.coloring == ColoringMode::Raw;
    const ImageF folar = c.render(scene, Method::Folar);
    const ImageF march = c.render(scene, Method::Raymarch, 0.01);
    const std::string base = c.imagePath(name);
    writeExr(base + "-folar.exr", folar);
    writeExr(base + "-raymarch.exr", march);
    previewFolar[name] = previewRgb(folar, !raw);
    previewMarch[name] = previewRgb(march, !raw);
    writePng(base + "-folar.png", c.size, c.size, 3, previewFolar[name]);
    writePng(base + "-raymarch.png", c.size, c.size, 3, previewMarch[name]);
    images << "| " << name << " | ![](images/" << name << "-folar.png) | ![](images/" << name
           << "-raymarch.png) | ";
    if (raw) {
      const char* ch[3] = {"tau", "L", "lnL"};
      for (int k = 0; k < 3; ++k) {
        writePng(base + "-heat-" + ch[k] + ".png", c.size, c.size, 3, channelHeatmap(march, folar, k));
        images << "![](images/" << name << "-heat-" << ch[k] << ".png) | ";
      }
    } else {
      writePng(base + "-heat-Y.png", c.size, c.size, 3,
               channelHeatmap(luminance(march), luminance(folar), 0));
      images << "![](images/" << name << "-heat-Y.png) | | ";
    }
    images << "\n";
    c.log << "rendered " << name << " (" << fmt(c.elapsed(), "%.1f") << " s)\n";
    // SSE for groups 1-3 (raw), against step 0.01 and a converged march.
    if (!raw || name.rfind("group4", 0) == 0) continue;
    const ImageF converged = c.render(scene, Method::Raymarch, o.convergedStep);
    writeExr(base + "-converged.exr", converged);
    c.convergedOf[name] = converged;
    const ImageF plus = c.render(withVariant(scene, FolarVariant::Plus), Method::Folar);
    writeExr(base + "-folar-plus.exr", plus);
    writePng(base + "-folar-plus.png", c.size, c.size, 3, previewRgb(plus, false));
    writePng(base + "-converged.png", c.size, c.size, 3, previewRgb(converged, false));
    writePng(base + "-heat-L-converged.png", c.size, c.size, 3, channelHeatmap(converged, folar, 1));
    writePng(base + "-heat-L-plus-converged.png", c.size, c.size, 3, channelHeatmap(converged, plus, 1));
    f.sseStep[name] = sse3(march, folar);
    f.sseConverged[name] = sse3(converged, folar);
    f.sseMarch[name] = sse3(converged, march);
    f.sseStepPlus[name] = sse3(march, plus);
    f.sseConvergedPlus[name] = sse3(converged, plus);
    {
      const Sse3 &t = f.sseConverged[name], &p = f.sseConvergedPlus[name];
      auto pair = [](double thesis, double plusValue) {
        return num(thesis) + " / " + num(plusValue) + " (plus " + comparedWord(thesis, plusValue) + ")";
      };
      variants << "| " << name << " | ![](images/" << name << "-folar.png) | ![](images/" << name
               << "-folar-plus.png) | ![](images/" << name << "-converged.png) | " << pair(t[1], p[1])
               << " | " << pair(t[2], p[2]) << " | ![](images/" << name
               << "-heat-L-converged.png) | ![](images/" << name << "-heat-L-plus-converged.png) |\n";
    }
    const std::pair<const char*, std::pair<const ImageF*, const ImageF*>> pairs[] = {
        {"FOLAR vs step 0.01", {&march, &folar}},
        {"FOLAR vs converged", {&converged, &folar}},
        {"FOLAR plus vs step 0.01", {&march, &plus}},
        {"FOLAR plus vs converged", {&converged, &plus}},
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
    // The beam in FOLAR and in the converged march, over the same pixel geometry.
    const PixelGeometry g = pixelGeometry(scene);
    const BeamMetrics bf = beamMetrics(folar, g), bc = beamMetrics(converged, g);
    f.beamFolar[name] = bf, f.beamConverged[name] = bc;
    for (const auto& [label, b] :
         {std::pair<const char*, const BeamMetrics*>{"FOLAR", &bf}, {"converged", &bc}})
      beamCsv << name << "," << label << "," << fmt(b->totalL, "%.6g") << ","
              << fmt(b->halfLightDistance, "%.5f") << "," << fmt(b->glowShare, "%.4f") << ","
              << fmt(b->printedShare, "%.4f") << "," << fmt(b->shareOutside, "%.4f") << ","
              << fmt(b->meanTau, "%.5f") << "," << (b->elongated ? 1 : 0) << "," << fmt(b->axisDeg, "%.1f")
              << "," << fmt(b->lengthPx, "%.1f") << "\n";
    auto axis = [](const BeamMetrics& b) {
      return b.elongated ? fmt(b.axisDeg, "%.1f") : std::string("(not a line)");
    };
    beamTable << "| " << name << " | " << fmt(bf.glowShare, "%.3f") << " / " << fmt(bc.glowShare, "%.3f")
              << " | " << fmt(bf.printedShare, "%.3f") << " / " << fmt(bc.printedShare, "%.3f") << " | "
              << fmt(bf.halfLightDistance, "%.4f") << " / " << fmt(bc.halfLightDistance, "%.4f") << " | "
              << fmt(bf.shareOutside, "%.3f") << " / " << fmt(bc.shareOutside, "%.3f") << " | "
              << fmt(bf.meanTau, "%.4f") << " / " << fmt(bc.meanTau, "%.4f") << " | " << axis(bf) << " / "
              << axis(bc) << " | " << fmt(bf.lengthPx, "%.0f") << " / " << fmt(bc.lengthPx, "%.0f") << " | "
              << (bf.profile.empty() ? std::string("-") : fmt(correlation(bf.profile, bc.profile), "%.3f"))
              << " |\n";
  }
  // The thesis's user study (4.2.3) used groups 4 and 5: the display difference of its image pairs.
  auto diff = [&](const std::string& a, bool aFolar, const std::string& b, bool bFolar) -> double {
    const auto& pa = aFolar ? previewFolar : previewMarch;
    const auto& pb = bFolar ? previewFolar : previewMarch;
    if (!pa.count(a) || !pb.count(b)) return NAN;
    return meanDisplayDifference(pa.at(a), pb.at(b));
  };
  std::ostringstream proxy;
  proxy << "| thesis test set | pairs | mean display difference (1/255) |\n| --- | --- | ---: |\n";
  auto average = [](const std::vector<double>& v) {
    double s = 0;
    int n = 0;
    for (double x : v)
      if (std::isfinite(x)) s += x, ++n;
    return n ? s / n : NAN;
  };
  std::vector<double> set11, set21, set31, set32;
  for (int k = 1; k <= 3; ++k) {
    const std::string g4 = "group4-view" + std::to_string(k),
                      g5 = "group5-view" + std::to_string(k) + "-sigma";
    set11.push_back(diff(g4, true, g4, false));
    set21.push_back(diff(g5 + "4", true, g5 + "4", false));
    set31.push_back(diff(g5 + "3", true, g5 + "5", false));
    set31.push_back(diff(g5 + "5", true, g5 + "3", false));
    set32.push_back(diff(g5 + "3", true, g5 + "5", true));
    set32.push_back(diff(g5 + "3", false, g5 + "5", false));
  }
  f.displayDiff["1-1"] = average(set11), f.displayDiff["2-1"] = average(set21);
  f.displayDiff["3-1"] = average(set31), f.displayDiff["3-2"] = average(set32);
  proxy << "| 1-1 | group 4, FOLAR vs ray-march (raw) | " << fmt(f.displayDiff["1-1"], "%.2f") << " |\n"
        << "| 1-2, 2-2 | the same image twice | 0 |\n"
        << "| 2-1 | group 5 at sigma 4, FOLAR vs ray-march (realistic) | "
        << fmt(f.displayDiff["2-1"], "%.2f") << " |\n"
        << "| 3-1 | group 5, FOLAR at sigma 3 vs ray-march at 5 and the reverse | "
        << fmt(f.displayDiff["3-1"], "%.2f") << " |\n"
        << "| 3-2 | group 5, one method at sigma 3 vs the same at 5 | " << fmt(f.displayDiff["3-2"], "%.2f")
        << " |\n";
  std::ostringstream md;
  md << "## Normalised SSE (docs/method.md section 6)\n\n0 = identical up to a positive affine map, 2 = "
        "uncorrelated, "
     << "4 = inverted. ln L is compared where both images have L > 0 (pixel count in brackets). FOLAR is the "
        "thesis "
     << "variant; FOLAR plus the plus variant (docs/method.md section 8, `\"folar\": {\"variant\": "
        "\"plus\"}`), scored "
     << "against the same marches. Numbers: `sse.csv`.\n\n"
     << sseTable.str() << "\n### The two FOLAR variants beside the converged march\n\nGroups 1-3 at "
     << c.size << "^2: the thesis variant, "
     << "the plus variant and the converged march (step " << o.convergedStep
     << ") of the SSE table above (previews as in "
     << "section \"Images\": each scaled to its own maximum); SSE against the converged march, with how plus "
        "compares; "
     << "heat maps of L against the converged march (as in section \"Images\").\n\n"
     << variants.str()
     << "\n### The beam\n\nOver the same pixel rays (`beam.csv`): the glow area (the share of the particle's "
        "pixels "
     << "with L at least " << fmt(kGlowLevel, "%g")
     << " of the image's 99th percentile of L, a measure of the flare's "
     << "range that ignores L's scale); the area with L >= 1 (what the thesis's printed raw images show "
        "saturated: they clamp "
     << "to [0, 1]); the half-light distance (half of the image's L "
     << "lies on pixels whose chord through the particle passes within it of the laser, world units, R = 1); "
        "the share "
     << "of L on pixels whose point nearest the laser lies off the particle's chord; the mean tau; the axis "
        "and length of "
     << "the brightest 2% of pixels (a line if its principal axes are 3:1 or more); the correlation of L "
        "along the "
     << "laser (pixels within " << fmt(kBeamCore, "%g") << " of it, " << kProfileBins
     << " bins of laser z).\n\n"
     << beamTable.str()
     << "\n### The user study's image pairs\n\nThe thesis's participants rated pairs of group 4 and 5 images "
     << "(its 4.2.3). No participants here: the mean absolute difference of the 8-bit previews shown in this "
        "report, "
     << "averaged over the set's pairs.\n\n"
     << proxy.str()
     << "\n## Images\n\nPreviews: raw R = tau / max, G = L / max, B = ln L over its range; realistic RGB "
        "with gamma "
     << "1/2.2. Heat maps, one per channel (realistic scenes: luminance): the per-pixel normalised "
        "difference "
     << "|I'_march - I'_FOLAR| whose squares sum to the SSE, each scaled to its own maximum on a log scale "
        "over three "
     << "decades (black, red, yellow, white); white also where one image is infinite (ln L of L = 0) and the "
        "other not.\n\n"
     << images.str();
  return {md.str(), {{"sse.csv", sseCsv.str()}, {"beam.csv", beamCsv.str()}}, {}};
}

}  // namespace folar::study
