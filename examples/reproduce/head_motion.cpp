#include "head_motion.h"

#include <algorithm>
#include <numbers>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "image_compare.h"
#include "image_preview.h"
#include "methods.h"
#include "study_util.h"

namespace folar {

namespace {

namespace fs = std::filesystem;
using study::fmt;

// Per-channel comparison against the reference: (normalised SSE or "undefined", RMSE) for R, G, B.
struct ChannelScores {
  std::string sse[3];
  double value[3];  // the SSE, NaN where undefined
  double rmse[3];
};
ChannelScores score(const ImageF& reference, const ImageF& image) {
  const Comparison c = compareImages(reference, image, {"R", "G", "B"}, 1e30);
  ChannelScores s;
  for (int k = 0; k < 3; ++k) {
    s.sse[k] = c.channels[k].sse.defined ? fmt(c.channels[k].sse.value) : "undefined";
    s.value[k] = c.channels[k].sse.defined ? c.channels[k].sse.value : NAN;
    s.rmse[k] = c.channels[k].rmse;
  }
  return s;
}

// left - right for tau and L (the binocular difference a viewer's eyes fuse).
ImageF eyeDifference(const ImageF& left, const ImageF& right) {
  ImageF d(left.width, left.height, {"R", "G"});
  for (int c = 0; c < 2; ++c)
    for (size_t i = 0; i < d.channels[c].size(); ++i) d.channels[c][i] = left.channels[c][i] - right.channels[c][i];
  return d;
}

struct Variant {
  const char* label;
  Method method;
  BillboardFacing facing;
};

}  // namespace

CameraBasis rolledHead(const CameraBasis& head, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  const Vec3d up{head.up.x, head.up.y, head.up.z}, right{head.right.x, head.right.y, head.right.z};
  return makeCameraBasis({head.position.x, head.position.y, head.position.z}, {head.forward.x, head.forward.y, head.forward.z},
                         up * std::cos(a) + right * std::sin(a));
}

std::string runHeadMotion(const HeadMotionOptions& o, const Scene& rollScene,
                          const std::vector<std::pair<std::string, Scene>>& stereoScenes, const FrameTables& tables,
                          std::ostream& log) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path images = fs::path(o.out) / "images";
  fs::create_directories(images);
  auto render = [&](const Scene& s, const std::vector<View>& views, Method m) {
    return renderViews(s, views, m, tables, o.step, o.threads);
  };

  // Head roll: Group 1 from the same place, the head turned about its view axis.
  std::ostringstream rollCsv, rollTable;
  rollCsv << "method,roll_deg,channel,sse,rmse\n";
  rollTable << "| roll (deg) | FOLAR SSE tau | FOLAR SSE L | particle SSE tau | particle SSE L | FOLAR RMSE L | particle RMSE L |\n"
            << "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<std::vector<unsigned char>> strip[3];  // rows: ray-march, FOLAR, particle
  std::vector<double> folarTau, classicTau, folarL, classicL;  // SSE per roll
  int rolls = 0;
  for (double roll = 0; roll <= o.rollMaxDeg + 1e-9; roll += o.rollStepDeg, ++rolls) {
    Scene s = rollScene;
    s.camera = rolledHead(rollScene.camera, roll);
    const std::vector<View> view = {monoView(s)};
    const ImageF march = render(s, view, Method::Raymarch).front();
    const ImageF folar = render(s, view, Method::Folar).front();
    const ImageF classic = render(s, view, Method::Particle).front();
    const ChannelScores f = score(march, folar), p = score(march, classic);
    folarTau.push_back(f.value[0]), classicTau.push_back(p.value[0]);
    folarL.push_back(f.value[1]), classicL.push_back(p.value[1]);
    for (int k = 0; k < 3; ++k) {
      const char* ch = k == 0 ? "tau" : k == 1 ? "L" : "lnL";
      rollCsv << "FOLAR," << fmt(roll, "%g") << "," << ch << "," << f.sse[k] << "," << fmt(f.rmse[k], "%.6g") << "\n";
      rollCsv << "particle," << fmt(roll, "%g") << "," << ch << "," << p.sse[k] << "," << fmt(p.rmse[k], "%.6g") << "\n";
    }
    rollTable << "| " << fmt(roll, "%g") << " | " << f.sse[0] << " | " << f.sse[1] << " | " << p.sse[0] << " | " << p.sse[1]
              << " | " << fmt(f.rmse[1], "%.4g") << " | " << fmt(p.rmse[1], "%.4g") << " |\n";
    strip[0].push_back(previewRgb(march, false));
    strip[1].push_back(previewRgb(folar, false));
    strip[2].push_back(previewRgb(classic, false));
  }
  std::vector<std::vector<unsigned char>> tiles;
  for (auto& row : strip) tiles.insert(tiles.end(), row.begin(), row.end());
  int stripW = 0, stripH = 0;
  const std::vector<unsigned char> stripRgb = montageRgb(tiles, rollScene.width, rollScene.height, rolls, 2, stripW, stripH);
  writePng((images / "head-roll-strip.png").string(), stripW, stripH, 3, stripRgb);
  const std::string rollCsvPath = (fs::path(o.out) / "head_roll.csv").string();
  study::writeText(rollCsvPath, rollCsv.str());
  const std::string rollChart = study::drawChart(o.plotScript, "roll", rollCsvPath, (fs::path(o.out) / "head_roll.png").string());
  log << "head roll: " << rolls << " poses (" << fmt(study::secondsSince(start), "%.1f") << " s)\n";

  // Stereo: each eye against the ray-march's same eye, and the binocular difference.
  const Variant variants[] = {{"FOLAR", Method::Folar, BillboardFacing::Center},
                              {"FOLAR (eye-facing)", Method::Folar, BillboardFacing::Eye},
                              {"particle", Method::Particle, BillboardFacing::Center},
                              {"particle (eye-facing)", Method::Particle, BillboardFacing::Eye}};
  std::ostringstream stereoCsv, stereoTable, stereoImages;
  std::map<std::string, std::vector<double>> diffTau;  // binocular-difference SSE tau per variant
  stereoCsv << "scene,method,eye,channel,sse,rmse\n";
  stereoTable << "| scene | method | left SSE tau | left SSE L | right SSE tau | right SSE L | (left - right) SSE tau | "
                 "(left - right) SSE L |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  stereoImages << "| scene | eyes side by side (rows: ray-march, FOLAR, particle) | red-cyan anaglyphs (ray-march, FOLAR, "
                  "particle) |\n| --- | --- | --- |\n";
  for (const auto& [name, base] : stereoScenes) {
    Scene s = base;
    StereoParams st;
    st.ipd = o.ipd;
    st.width = s.width, st.height = s.height;
    s.stereo = st;
    const std::array<View, 2> centre = stereoViews(s);
    const std::vector<ImageF> march = render(s, {centre[0], centre[1]}, Method::Raymarch);
    const ImageF marchDiff = eyeDifference(march[0], march[1]);
    std::vector<std::vector<unsigned char>> pairs = {previewRgb(sideBySide(march[0], march[1]), false)}, anaglyphs;
    anaglyphs.push_back(anaglyphRgb(pairs.back(), 2 * s.width, s.height));
    for (const Variant& v : variants) {
      s.stereo->facing = v.facing;
      const std::array<View, 2> eyes = stereoViews(s);
      const std::vector<ImageF> img = render(s, {eyes[0], eyes[1]}, v.method);
      const ChannelScores l = score(march[0], img[0]), r = score(march[1], img[1]);
      const Comparison d = compareImages(marchDiff, eyeDifference(img[0], img[1]), {"R", "G"}, 1e30);
      std::string dSse[2];
      for (int k = 0; k < 2; ++k) dSse[k] = d.channels[k].sse.defined ? fmt(d.channels[k].sse.value) : "undefined";
      for (int k = 0; k < 2; ++k) {
        const char* ch = k == 0 ? "tau" : "L";
        stereoCsv << name << "," << v.label << ",left," << ch << "," << l.sse[k] << "," << fmt(l.rmse[k], "%.6g") << "\n";
        stereoCsv << name << "," << v.label << ",right," << ch << "," << r.sse[k] << "," << fmt(r.rmse[k], "%.6g") << "\n";
        stereoCsv << name << "," << v.label << ",left-right," << ch << "," << dSse[k] << "," << fmt(d.channels[k].rmse, "%.6g") << "\n";
      }
      if (d.channels[0].sse.defined) diffTau[v.label].push_back(d.channels[0].sse.value);
      stereoTable << "| " << name << " | " << v.label << " | " << l.sse[0] << " | " << l.sse[1] << " | " << r.sse[0] << " | "
                  << r.sse[1] << " | " << dSse[0] << " | " << dSse[1] << " |\n";
      if (v.facing == BillboardFacing::Center) {
        pairs.push_back(previewRgb(sideBySide(img[0], img[1]), false));
        anaglyphs.push_back(anaglyphRgb(pairs.back(), 2 * s.width, s.height));
      }
    }
    int w = 0, h = 0;
    const std::vector<unsigned char> pairRgb = montageRgb(pairs, 2 * s.width, s.height, 1, 2, w, h);
    writePng((images / ("stereo-" + name + ".png")).string(), w, h, 3, pairRgb);
    const std::vector<unsigned char> anaRgb = montageRgb(anaglyphs, s.width, s.height, 3, 2, w, h);
    writePng((images / ("stereo-" + name + "-anaglyph.png")).string(), w, h, 3, anaRgb);
    stereoImages << "| " << name << " | ![](images/stereo-" << name << ".png) | ![](images/stereo-" << name << "-anaglyph.png) |\n";
    log << "stereo " << name << " (" << fmt(study::secondsSince(start), "%.1f") << " s)\n";
  }
  const std::string stereoCsvPath = (fs::path(o.out) / "stereo.csv").string();
  study::writeText(stereoCsvPath, stereoCsv.str());
  const std::string stereoChart = study::drawChart(o.plotScript, "stereo", stereoCsvPath, (fs::path(o.out) / "stereo.png").string());

  // What the numbers show, stated from the numbers of this run.
  auto range = [](const std::vector<double>& v) {
    double lo = INFINITY, hi = -INFINITY;
    for (double x : v)
      if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
    return std::pair<double, double>{lo, hi};
  };
  auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? NAN : sum / v.size();
  };
  std::ostringstream findings;
  const auto [ft0, ft1] = range(folarTau);
  const auto [cl0, cl1] = range(classicL);
  const auto [fl0, fl1] = range(folarL);
  findings << "What the numbers show (computed from this run):\n\n"
           << "- Head roll, tau: FOLAR's SSE stays within [" << fmt(ft0) << ", " << fmt(ft1) << "] over every roll; "
           << "the classic fog's goes from " << fmt(classicTau.front()) << " at 0 degrees to " << fmt(classicTau.back())
           << " at " << fmt(o.rollMaxDeg, "%g") << " degrees ("
           << (classicTau.back() > classicTau.front() ? "it grows: its noise stays on the screen while the world turns"
                                                      : "it does not grow here")
           << "). The growth is modest because tau is dominated by the particle's radial profile, which a roll does not "
           << "change; the noise is what moves.\n"
           << "- Binocular difference (left - right), tau: mean SSE " << fmt(mean(diffTau["FOLAR"])) << " for FOLAR against "
           << fmt(mean(diffTau["particle"])) << " for the classic fog over groups 1-3: "
           << (mean(diffTau["FOLAR"]) < mean(diffTau["particle"]) ? "FOLAR's eyes differ the way two views of a volume do, "
                                                                     "the cards' by one shift per card"
                                                                   : "no advantage for FOLAR at this size")
           << ".\n"
           << "- The classic fog has no beam: its SSE(L) is in [" << fmt(cl0) << ", " << fmt(cl1) << "] over the rolls "
           << "(2 = uncorrelated); a card lit where it stands shows a glow cut at the laser's origin, not a line.\n"
           << "- Surprising: FOLAR's SSE(L) varies with the roll, in [" << fmt(fl0) << ", " << fmt(fl1) << "], although its "
           << "tau does not. L peaks steeply at the beam core, so its normalised SSE is dominated by the few pixels whose "
           << "rays pass nearest the beam, and which pixels those are changes as the roll turns the pixel grid (the same "
           << "makes one eye score differently from the other; docs/accuracy.md measures it against a converged march).\n"
           << "- Not visible in these 60-degree views: the thesis's 2R billboard cuts the silhouette of a sphere seen from "
           << "near (atan(R/d) against asin(R/d)); a headset's wide per-eye frustum shows it (docs/accuracy.md, "
           << "`examples/scenes/stereo-group1.json`).\n\n";

  std::ostringstream md;
  md << "## Head motion: what FOLAR is for\n\n"
     << "Classic particle fog (`--method particle`, docs/spec-resolutions.md) textures each billboard with the fog's "
     << "noise in the quad's own coordinates; FOLAR and the ray-march compute the fog in the world. Errors are the "
     << "normalised SSE (0 = same up to a positive affine map, 2 = uncorrelated) and RMSE against the ray-march "
     << "(step " << fmt(o.step, "%g") << ") of the same pose, raw channels (tau, L). Numbers: `head_roll.csv`, "
     << "`stereo.csv`.\n\n### Head roll\n\nGroup 1's view, the head rolled to the right about its view axis in steps of "
     << fmt(o.rollStepDeg, "%g") << " degrees; billboards keep facing the eye with the head's up, as engines build them.\n\n"
     << (rollChart.empty() ? "![error against roll](head_roll.png)\n" : rollChart + "\n") << "\n"
     << rollTable.str() << "\nRows: ray-march, FOLAR, classic particle fog; columns: roll 0 to "
     << fmt(o.rollMaxDeg, "%g") << " degrees.\n\n![head roll strip](images/head-roll-strip.png)\n\n"
     << "### Stereo\n\nGroups 1-3 with two eyes " << fmt(o.ipd, "%g") << " apart (the camera's own symmetric frustum per "
     << "eye, billboards facing the head's centre unless marked eye-facing). \"(left - right)\" compares the "
     << "binocular difference image (left eye minus right eye) with the ray-march's: the depth cue a viewer fuses.\n\n"
     << (stereoChart.empty() ? "![stereo errors](stereo.png)\n" : stereoChart + "\n") << "\n"
     << stereoTable.str() << "\n" << stereoImages.str() << "\n" << findings.str();
  return md.str();
}

}  // namespace folar
