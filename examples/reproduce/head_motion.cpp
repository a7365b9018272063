// Report section: the head-motion experiment (the reason FOLAR exists). Group 1 with the head
// rolled about its view axis, and groups 1-3 seen by two eyes; FOLAR and the classic particle fog
// each against the ray-march of the same pose and eye, plus the binocular difference.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <ostream>
#include <sstream>

#include "image_compare.h"
#include "image_preview.h"
#include "study_context.h"
#include "study_util.h"

namespace folar::study {

namespace {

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
    for (size_t i = 0; i < d.channels[c].size(); ++i)
      d.channels[c][i] = left.channels[c][i] - right.channels[c][i];
  return d;
}

struct Variant {
  const char* label;
  Method method;
  BillboardFacing facing;
};

// The head rolled by `degrees` about its view axis, to the right (up turns towards right).
CameraBasis rolledHead(const CameraBasis& head, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  const Vec3d up{head.up.x, head.up.y, head.up.z}, right{head.right.x, head.right.y, head.right.z};
  return makeCameraBasis({head.position.x, head.position.y, head.position.z},
                         {head.forward.x, head.forward.y, head.forward.z},
                         up * std::cos(a) + right * std::sin(a));
}

// Per-roll and per-eye scores the findings are computed from.
struct HeadMotionScores {
  std::vector<double> folarTau, classicTau, folarL, classicL;  // SSE per roll
  std::map<std::string, std::vector<double>> diffTau;          // binocular-difference SSE tau per variant
};

}  // namespace

namespace {

// The poses are compared with the converged march (options.convergedStep); the step-0.01 march is
// scored like the other methods.
std::vector<ImageF> renderEyes(const StudyContext& c, const Scene& s, const std::vector<View>& views,
                               Method m, double step = 0.01) {
  return renderViews(s, views, m, c.samplers.at(s.sigma), step, c.options.threads);
}

// Head roll: Group 1 from the same place, the head turned about its view axis.
std::string headRoll(StudyContext& c, const Scene& rollScene, HeadMotionScores& scores, Section& section) {
  const StudyOptions& o = c.options;
  std::ostringstream rollCsv, rollTable;
  rollCsv << "method,roll_deg,channel,sse,rmse\n";
  rollTable << "| roll (deg) | FOLAR SSE tau | FOLAR SSE L | particle SSE tau | particle SSE L | ray-march "
               "step 0.01 SSE L | "
               "FOLAR RMSE L | particle RMSE L |\n"
            << "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<std::vector<unsigned char>> strip[3];  // rows: ray-march, FOLAR, particle
  int rolls = 0;
  for (double roll = 0; roll <= o.rollMaxDeg + 1e-9; roll += o.rollStepDeg, ++rolls) {
    Scene s = rollScene;
    s.camera = rolledHead(rollScene.camera, roll);
    const std::vector<View> view = {monoView(s)};
    const ImageF march = renderEyes(c, s, view, Method::Raymarch, o.convergedStep).front();
    const ImageF folar = renderEyes(c, s, view, Method::Folar).front();
    const ImageF classic = renderEyes(c, s, view, Method::Particle).front();
    const ChannelScores f = score(march, folar), p = score(march, classic);
    const ChannelScores r = score(march, renderEyes(c, s, view, Method::Raymarch).front());
    scores.folarTau.push_back(f.value[0]), scores.classicTau.push_back(p.value[0]);
    scores.folarL.push_back(f.value[1]), scores.classicL.push_back(p.value[1]);
    for (int k = 0; k < 3; ++k) {
      const char* ch = k == 0 ? "tau" : k == 1 ? "L" : "lnL";
      rollCsv << "FOLAR," << fmt(roll, "%g") << "," << ch << "," << f.sse[k] << "," << fmt(f.rmse[k], "%.6g")
              << "\n";
      rollCsv << "particle," << fmt(roll, "%g") << "," << ch << "," << p.sse[k] << ","
              << fmt(p.rmse[k], "%.6g") << "\n";
      rollCsv << "ray-march step 0.01," << fmt(roll, "%g") << "," << ch << "," << r.sse[k] << ","
              << fmt(r.rmse[k], "%.6g") << "\n";
    }
    rollTable << "| " << fmt(roll, "%g") << " | " << f.sse[0] << " | " << f.sse[1] << " | " << p.sse[0]
              << " | " << p.sse[1] << " | " << r.sse[1] << " | " << fmt(f.rmse[1], "%.4g") << " | "
              << fmt(p.rmse[1], "%.4g") << " |\n";
    strip[0].push_back(previewRgb(march, false));
    strip[1].push_back(previewRgb(folar, false));
    strip[2].push_back(previewRgb(classic, false));
  }
  std::vector<std::vector<unsigned char>> tiles;
  for (auto& row : strip) tiles.insert(tiles.end(), row.begin(), row.end());
  int stripW = 0, stripH = 0;
  const std::vector<unsigned char> stripRgb =
      montageRgb(tiles, rollScene.width, rollScene.height, rolls, 2, stripW, stripH);
  writePng(c.imagePath("head-roll-strip.png"), stripW, stripH, 3, stripRgb);
  section.csv.push_back({"head_roll.csv", rollCsv.str()});
  section.charts.push_back({"roll", {"head_roll.csv"}, "head_roll.png", {}});
  c.log << "head roll: " << rolls << " poses (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  std::ostringstream md;
  md << "### Head roll\n\nGroup 1's view, the head rolled to the right about its view axis in steps of "
     << fmt(o.rollStepDeg, "%g")
     << " degrees; billboards keep facing the eye with the head's up, as engines build them.\n\n"
     << "![error against roll](head_roll.png)\n\n"
     << rollTable.str() << "\nRows: converged ray-march, FOLAR, classic particle fog; columns: roll 0 to "
     << fmt(o.rollMaxDeg, "%g") << " degrees.\n\n![head roll strip](images/head-roll-strip.png)\n\n";
  return md.str();
}

// Stereo: each eye against the ray-march's same eye, and the binocular difference.
std::string stereoEyes(StudyContext& c, const std::vector<std::pair<std::string, Scene>>& stereoScenes,
                       HeadMotionScores& scores, Section& section) {
  const StudyOptions& o = c.options;
  const Variant variants[] = {{"FOLAR", Method::Folar, BillboardFacing::Center},
                              {"FOLAR (eye-facing)", Method::Folar, BillboardFacing::Eye},
                              {"particle", Method::Particle, BillboardFacing::Center},
                              {"particle (eye-facing)", Method::Particle, BillboardFacing::Eye},
                              {"ray-march step 0.01", Method::Raymarch, BillboardFacing::Center}};
  std::ostringstream stereoCsv, stereoTable, stereoImages;
  stereoCsv << "scene,method,eye,channel,sse,rmse\n";
  stereoTable << "| scene | method | left SSE tau | left SSE L | right SSE tau | right SSE L | (left - "
                 "right) SSE tau | "
                 "(left - right) SSE L |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  stereoImages << "| scene | eyes side by side (rows: converged ray-march, FOLAR, particle) | red-cyan "
                  "anaglyphs (converged ray-march, FOLAR, "
                  "particle) |\n| --- | --- | --- |\n";
  for (const auto& [name, base] : stereoScenes) {
    Scene s = base;
    StereoParams st;
    st.ipd = o.ipd;
    st.width = s.width, st.height = s.height;
    s.stereo = st;
    const std::array<View, 2> centre = stereoViews(s);
    const std::vector<ImageF> march =
        renderEyes(c, s, {centre[0], centre[1]}, Method::Raymarch, o.convergedStep);
    const ImageF marchDiff = eyeDifference(march[0], march[1]);
    std::vector<std::vector<unsigned char>> pairs = {previewRgb(sideBySide(march[0], march[1]), false)},
                                            anaglyphs;
    anaglyphs.push_back(anaglyphRgb(pairs.back(), 2 * s.width, s.height));
    for (const Variant& v : variants) {
      s.stereo->facing = v.facing;
      const std::array<View, 2> eyes = stereoViews(s);
      const std::vector<ImageF> img = renderEyes(c, s, {eyes[0], eyes[1]}, v.method);
      const ChannelScores l = score(march[0], img[0]), r = score(march[1], img[1]);
      const Comparison d = compareImages(marchDiff, eyeDifference(img[0], img[1]), {"R", "G"}, 1e30);
      std::string dSse[2];
      for (int k = 0; k < 2; ++k)
        dSse[k] = d.channels[k].sse.defined ? fmt(d.channels[k].sse.value) : "undefined";
      for (int k = 0; k < 2; ++k) {
        const char* ch = k == 0 ? "tau" : "L";
        stereoCsv << name << "," << v.label << ",left," << ch << "," << l.sse[k] << ","
                  << fmt(l.rmse[k], "%.6g") << "\n";
        stereoCsv << name << "," << v.label << ",right," << ch << "," << r.sse[k] << ","
                  << fmt(r.rmse[k], "%.6g") << "\n";
        stereoCsv << name << "," << v.label << ",left-right," << ch << "," << dSse[k] << ","
                  << fmt(d.channels[k].rmse, "%.6g") << "\n";
      }
      if (d.channels[0].sse.defined) scores.diffTau[v.label].push_back(d.channels[0].sse.value);
      stereoTable << "| " << name << " | " << v.label << " | " << l.sse[0] << " | " << l.sse[1] << " | "
                  << r.sse[0] << " | " << r.sse[1] << " | " << dSse[0] << " | " << dSse[1] << " |\n";
      if (v.facing == BillboardFacing::Center && v.method != Method::Raymarch) {
        pairs.push_back(previewRgb(sideBySide(img[0], img[1]), false));
        anaglyphs.push_back(anaglyphRgb(pairs.back(), 2 * s.width, s.height));
      }
    }
    int w = 0, h = 0;
    const std::vector<unsigned char> pairRgb = montageRgb(pairs, 2 * s.width, s.height, 1, 2, w, h);
    writePng(c.imagePath("stereo-" + name + ".png"), w, h, 3, pairRgb);
    const std::vector<unsigned char> anaRgb = montageRgb(anaglyphs, s.width, s.height, 3, 2, w, h);
    writePng(c.imagePath("stereo-" + name + "-anaglyph.png"), w, h, 3, anaRgb);
    stereoImages << "| " << name << " | ![](images/stereo-" << name << ".png) | ![](images/stereo-" << name
                 << "-anaglyph.png) |\n";
    c.log << "stereo " << name << " (" << fmt(c.elapsed(), "%.1f") << " s)\n";
  }
  section.csv.push_back({"stereo.csv", stereoCsv.str()});
  section.charts.push_back({"stereo", {"stereo.csv"}, "stereo.png", {}});
  std::ostringstream md;
  md << "### Stereo\n\nGroups 1-3 with two eyes " << fmt(o.ipd, "%g")
     << " apart (the camera's own symmetric frustum per "
     << "eye, billboards facing the head's centre unless marked eye-facing). \"(left - right)\" compares the "
     << "binocular difference image (left eye minus right eye) with the ray-march's: the depth cue a viewer "
        "fuses.\n\n"
     << "![stereo errors](stereo.png)\n\n"
     << stereoTable.str() << "\n"
     << stereoImages.str() << "\n";
  return md.str();
}

// What the numbers of this run show; the explanations are in docs/accuracy.md.
std::string findings(const StudyOptions& o, const HeadMotionScores& s) {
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
  auto meanOf = [&](const char* label) {
    const auto it = s.diffTau.find(label);
    return it == s.diffTau.end() ? NAN : mean(it->second);
  };
  const auto [ft0, ft1] = range(s.folarTau);
  const auto [cl0, cl1] = range(s.classicL);
  const auto [fl0, fl1] = range(s.folarL);
  const double folarDiff = meanOf("FOLAR"), classicDiff = meanOf("particle");
  std::ostringstream out;
  out << "What the numbers show (computed from this run; docs/accuracy.md explains them):\n\n"
      << "- Head roll, tau: FOLAR's SSE stays within [" << fmt(ft0) << ", " << fmt(ft1)
      << "] over every roll; "
      << "the classic fog's goes from " << fmt(s.classicTau.front()) << " at 0 degrees to "
      << fmt(s.classicTau.back()) << " at " << fmt(o.rollMaxDeg, "%g") << " degrees ("
      << (s.classicTau.back() > s.classicTau.front() ? "it grows with the roll" : "it does not grow here")
      << ").\n"
      << "- Binocular difference (left - right), tau: mean SSE " << fmt(folarDiff) << " for FOLAR against "
      << fmt(classicDiff) << " for the classic fog over groups 1-3 ("
      << (folarDiff < classicDiff ? "FOLAR's is lower" : "no advantage for FOLAR at this size") << ").\n"
      << "- The classic fog's SSE(L) is in [" << fmt(cl0) << ", " << fmt(cl1)
      << "] over the rolls (2 = uncorrelated).\n"
      << "- FOLAR's SSE(L) varies with the roll, in [" << fmt(fl0) << ", " << fmt(fl1)
      << "], while its SSE(tau) stays "
      << "within " << fmt(ft1 - ft0, "%.2g") << ".\n\n";
  return out.str();
}

}  // namespace

Section headMotionSection(StudyContext& c) {
  const Scene* rollScene = c.scene("group1-sigma1");
  std::vector<std::pair<std::string, Scene>> stereoScenes;
  for (const char* name : {"group1-sigma1", "group2-sigma1", "group3-sigma1"})
    if (const Scene* s = c.scene(name)) stereoScenes.emplace_back(name, *s);
  if (!rollScene || stereoScenes.size() != 3)
    return {
        "## Head motion\n\nNot run: groups 1-3 at sigma 1 are missing from " + c.options.scenesDir + ".\n",
        {},
        {}};
  Section section;
  HeadMotionScores scores;
  const std::string roll = headRoll(c, *rollScene, scores, section);
  const std::string stereo = stereoEyes(c, stereoScenes, scores, section);
  Findings& f = c.findings;
  for (double v : scores.folarTau)
    if (std::isfinite(v)) {
      f.folarRollTauMin = std::isfinite(f.folarRollTauMin) ? std::min(f.folarRollTauMin, v) : v;
      f.folarRollTauMax = std::isfinite(f.folarRollTauMax) ? std::max(f.folarRollTauMax, v) : v;
    }
  if (!scores.classicTau.empty())
    f.classicRollTauFirst = scores.classicTau.front(), f.classicRollTauLast = scores.classicTau.back();
  auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? NAN : sum / v.size();
  };
  if (scores.diffTau.count("FOLAR")) f.folarDiffTau = mean(scores.diffTau.at("FOLAR"));
  if (scores.diffTau.count("particle")) f.classicDiffTau = mean(scores.diffTau.at("particle"));
  std::ostringstream md;
  md << "## Head motion: what FOLAR is for\n\n"
     << "Classic particle fog (`--method particle`, docs/method.md) textures each billboard with the fog's "
     << "noise in the quad's own coordinates; FOLAR and the ray-march compute the fog in the world. Errors "
        "are the "
     << "normalised SSE (0 = same up to a positive affine map, 2 = uncorrelated) and RMSE against the "
        "ray-march "
     << "(the converged one, step " << fmt(c.options.convergedStep, "%g")
     << ") of the same pose, raw channels (tau, L). Numbers: `head_roll.csv`, "
     << "`stereo.csv`.\n\n"
     << roll << stereo << findings(c.options, scores);
  section.markdown = md.str();
  return section;
}

}  // namespace folar::study
