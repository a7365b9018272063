// Report sections: the thesis's claims against this run's measurements (one row per testable
// claim about accuracy, speed and stability: the claim, the thesis's words and where, what this
// run measured, whether it holds and the measured reason), and the limitations of these
// measurements, measured where they can be. Interpretations of the reasons are in
// docs/accuracy.md ("The thesis's claims"), which this section points to by claim number.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "isa.h"
#include "study_context.h"
#include "study_util.h"
#include "thesis_data.h"

namespace folar::study {

namespace {

struct Claim {
  std::string claim, thesis, measured, holds, why;
};

std::string n(double v, const char* format = "%.3g") {
  return std::isfinite(v) ? fmt(v, format) : std::string("n/a");
}

double thesisMean(const std::string& method, const std::string& scene, int size) {
  for (const ThesisTiming& t : thesisTimings())
    if (method == t.method && scene == t.scene && size == t.size) {
      double s = 0;
      for (double v : t.seconds) s += v;
      return s / t.seconds.size() * 1e3;
    }
  return NAN;
}
double thesisSpread(const std::string& method, const std::string& scene, int size) {
  for (const ThesisTiming& t : thesisTimings())
    if (method == t.method && scene == t.scene && size == t.size)
      return (*std::max_element(t.seconds.begin(), t.seconds.end()) -
              *std::min_element(t.seconds.begin(), t.seconds.end())) *
             1e3;
  return NAN;
}

// min and max over the values (NaN skipped), as "lo - hi".
std::string range(const std::vector<double>& v, const char* format = "%.3g") {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return std::isfinite(lo) ? fmt(lo, format) + " - " + fmt(hi, format) : std::string("n/a");
}

const char* yesNo(bool b) { return b ? "**holds**" : "**does not hold**"; }

// The thesis's ray-casting / FOLAR ratio of mean frame times at every size it timed both.
std::string thesisRatios() {
  std::string out;
  for (const char* scene : {"A", "B"})
    for (const ThesisTiming& t : thesisTimings())
      if (std::string(t.method) == "ray-march" && scene == std::string(t.scene) &&
          (t.size == 500 || t.size == 1000 || t.size == 2000 || t.size == 50 || t.size == 300)) {
        const double r = thesisMean("ray-march", scene, t.size) / thesisMean("FOLAR", scene, t.size);
        if (std::isfinite(r))
          out += (out.empty() ? "" : ", ") + fmt(r, r < 100 ? "%.1f" : "%.0f") + "x at " + scene + " " +
                 std::to_string(t.size) + "^2";
      }
  return out;
}

// Growth of the ray-casting / FOLAR ratio per doubling of the width, between two sizes.
double perDoubling(double r0, int s0, double r1, int s1) {
  return std::pow(r1 / r0, 1.0 / std::log2(double(s1) / s0));
}

}  // namespace

Section claimsSection(StudyContext& c) {
  const Findings& f = c.findings;
  std::vector<Claim> rows;
  auto timing = [&](const std::string& m, const std::string& s, int size) -> const Timing* {
    const auto it = f.timing.find({m, s, size});
    return it == f.timing.end() ? nullptr : &it->second;
  };
  auto nsPer = [](const Timing* t) { return t && t->work ? t->median * 1e6 / t->work : NAN; };
  // Sizes measured for a method and scene, ascending.
  auto sizesOf = [&](const std::string& m, const std::string& s) {
    std::vector<int> v;
    for (const auto& [key, t] : f.timing)
      if (std::get<0>(key) == m && std::get<1>(key) == s) v.push_back(std::get<2>(key));
    return v;
  };
  // 1. FOLAR's time is flat in scene A.
  {
    const std::vector<int> a = sizesOf("FOLAR", "A");
    Claim r{"FOLAR's frame time does not depend on the resolution (scene A)",
            "\"the mean rendering time of FOLAR keeps stable at around 6ms under all of our measured "
            "resolutions\" (5.1, "
            "fig. 12a; Table 5: means " +
                n(thesisMean("FOLAR", "A", 500), "%.1f") + " ms at 500^2, " +
                n(thesisMean("FOLAR", "A", 3000), "%.1f") + " ms at 3000^2)",
            "", "", ""};
    if (a.size() >= 2) {
      const Timing *lo = timing("FOLAR", "A", a.front()), *hi = timing("FOLAR", "A", a.back());
      const double ratio = hi->median / lo->median,
                   pixels = double(a.back()) * a.back() / (double(a.front()) * a.front());
      r.measured = "median " + n(lo->median, "%.2f") + " ms at " + std::to_string(a.front()) + "^2, " +
                   n(hi->median, "%.1f") + " ms at " + std::to_string(a.back()) + "^2: " + n(ratio, "%.0f") +
                   " times for " + n(pixels, "%.0f") + " times the pixels";
      r.holds = std::string(yesNo(ratio < 1.5)) + " here (criterion: under 1.5 times over the sizes)";
      r.why = "time follows the fragments: " + n(nsPer(lo), "%.0f") + " ns per fragment at " +
              std::to_string(a.front()) + "^2, " + n(nsPer(hi), "%.0f") + " at " + std::to_string(a.back()) +
              "^2; the thesis's time stayed flat over " +
              "36 times the fragments (docs/accuracy.md, claim 1)";
    }
    rows.push_back(r);
  }
  // 2. Scene B: proportional to fragments.
  {
    const std::vector<int> b = sizesOf("FOLAR", "B");
    std::vector<double> ns;
    for (int s : b)
      if (s >= 300) ns.push_back(nsPer(timing("FOLAR", "B", s)));
    const double lo = ns.empty() ? NAN : *std::min_element(ns.begin(), ns.end()),
                 hi = ns.empty() ? NAN : *std::max_element(ns.begin(), ns.end());
    const double thesisMarginal =
        (thesisMean("FOLAR", "B", 3000) - thesisMean("FOLAR", "B", 2000)) * 1e6 / (10.0 * (9e6 - 4e6));
    rows.push_back(
        {"FOLAR's time grows with the fragments once they dominate (scene B)",
         "\"the rendering time starts to increase at the resolution of 1000×1000 [...] and it keeps in ratio "
         "to the "
         "number of fragments rendered\" (5.1, fig. 13c)",
         "ns per fragment at 300^2 and above: " + range(ns, "%.1f") + " (" + std::to_string(ns.size()) +
             " sizes); "
             "the thesis's added time per added fragment from 2000^2 to 3000^2: " +
             n(thesisMarginal, "%.2f") + " ns",
         ns.size() >= 2
             ? std::string(yesNo(hi / lo <= 1.3)) +
                   " (criterion: ns per fragment within 1.3 times); it grows from the smallest size here"
             : "n/a",
         "the largest over the smallest ns per fragment is " + n(hi / lo, "%.2f") +
             "; no fixed frame cost shows "
             "here, the thesis's was about " +
             n(thesisMean("FOLAR", "B", 50), "%.1f") + " ms (its 50^2 mean)"});
  }
  // 3. Ray-march far slower; ratios.
  {
    std::vector<std::string> parts;
    double minRatio = INFINITY;
    std::vector<std::pair<int, double>> ratiosA;
    for (const char* s : {"A", "B"})
      for (int size : sizesOf("ray-march", s))
        if (const Timing* fo = timing("FOLAR", s, size)) {
          const double r = timing("ray-march", s, size)->median / fo->median;
          minRatio = std::min(minRatio, r);
          if (std::string(s) == "A" && size >= 256)
            ratiosA.emplace_back(size, r);  // FOLAR bound by its fragments
          const double th = thesisMean("ray-march", s, size) / thesisMean("FOLAR", s, size);
          parts.push_back(std::string(s) + " " + std::to_string(size) + "^2: " + n(r, "%.0f") + "x" +
                          (std::isfinite(th) ? " (thesis " + n(th, "%.0f") + "x)" : ""));
        }
    std::string joined;
    for (const std::string& p : parts) joined += (joined.empty() ? "" : "; ") + p;
    rows.push_back({"Ray-casting is far slower than FOLAR",
                    "\"the rendering time of the ray-casting went out of control [...] greater than 1 second "
                    "quickly\" (5.1); "
                    "Tables 5-9, ratio of the means: " +
                        thesisRatios(),
                    "ray-march / FOLAR, medians of alternating frames: " + joined,
                    std::isfinite(minRatio) ? std::string(yesNo(minRatio >= 10)) + " (at least " +
                                                  n(minRatio, "%.0f") + "x; criterion: 10x)"
                                            : "n/a",
                    "the ray-march takes " + n(f.marchSamplesPerPixelA, "%.0f") +
                        " density samples per pixel in A at 500^2 "
                        "(empty space skipped), at " +
                        n(nsPer(timing("ray-march", "A", 500)), "%.1f") +
                        " ns each; FOLAR one "
                        "fragment per pixel at " +
                        n(nsPer(timing("FOLAR", "A", 500)), "%.0f") + " ns"});
    std::string growth = "n/a", verdict = "n/a";
    const double th0 = thesisMean("ray-march", "A", 500) / thesisMean("FOLAR", "A", 500);
    const double th1 = thesisMean("ray-march", "A", 2000) / thesisMean("FOLAR", "A", 2000);
    const double thesisGrowth = perDoubling(th0, 500, th1, 2000);
    if (ratiosA.size() >= 2) {
      const double g = perDoubling(ratiosA.front().second, ratiosA.front().first, ratiosA.back().second,
                                   ratiosA.back().first);
      growth = n(ratiosA.front().second, "%.0f") + "x at " + std::to_string(ratiosA.front().first) +
               "^2 to " + n(ratiosA.back().second, "%.0f") + "x at " + std::to_string(ratiosA.back().first) +
               "^2: " + n(g, "%.2f") +
               " times per doubling of the width (the thesis: " + n(thesisGrowth, "%.2f") +
               ", 500^2 to 2000^2)";
      verdict = std::string(yesNo(g >= 1.5)) + " here (criterion: 1.5 times or more per doubling)";
    }
    rows.push_back(
        {"The ray-casting / FOLAR ratio grows with the resolution",
         "Tables 5 and 6 (means): " + n(th0, "%.1f") + "x at A 500^2, " +
             n(thesisMean("ray-march", "A", 1000) / thesisMean("FOLAR", "A", 1000), "%.1f") +
             "x at 1000^2, " + n(th1, "%.0f") + "x at 2000^2",
         "scene A, sizes where FOLAR's time follows its fragments (256^2 and up): " + growth, verdict,
         "FOLAR's ns per fragment falls from " +
             n(nsPer(timing("FOLAR", "A", ratiosA.empty() ? 0 : ratiosA.front().first)), "%.0f") + " to " +
             n(nsPer(timing("FOLAR", "A", ratiosA.empty() ? 0 : ratiosA.back().first)), "%.0f") +
             " over that range and the ray-march's ns per sample stays near " +
             n(nsPer(timing("ray-march", "A", ratiosA.empty() ? 0 : ratiosA.back().first)), "%.0f") +
             ": both follow their work, so the ratio is one of per-pixel costs; the thesis's FOLAR time was "
             "flat "
             "(row 1), so its ratio grew with the ray-caster's time alone (docs/accuracy.md, claim 4)"});
  }
  // 4. Frame rates.
  {
    const std::vector<int> b = sizesOf("FOLAR", "B");
    const Timing* t = b.empty() ? nullptr : timing("FOLAR", "B", b.back());
    rows.push_back(
        {"FOLAR runs scene B at 100 FPS at 1200^2 and 50 FPS at 2000^2; about 50 FPS at a Rift's 1080 x 1200 "
         "per eye",
         "\"at 100 FPS [...] around 1200 × 1200 when 10 fragments are rendered on each pixel [...] 50 FPS "
         "[...] "
         "around 2000 × 2000\" (5.1); \"scene B can be rendered at around 50 FPS\" (6.1)",
         t ? "scene B at " + std::to_string(b.back()) + "^2: " + n(t->median, "%.0f") + " ms (" +
                 n(1e3 / t->median, "%.1f") + " FPS) on " + std::to_string(c.options.threads) +
                 " CPU thread(s)"
           : "n/a",
         "not testable here (a GPU frame rate)",
         "FOLAR here is a CPU rasterizer: " + n(nsPer(t), "%.0f") + " ns per fragment (" +
             isaName(activeIsa()) + " kernels); the thesis's marginal cost was row 2's"});
  }
  // 5. Spread grows with resolution.
  {
    const std::vector<int> b = sizesOf("FOLAR", "B");
    const Timing *lo = b.empty() ? nullptr : timing("FOLAR", "B", b.front()),
                 *hi = b.empty() ? nullptr : timing("FOLAR", "B", b.back());
    const bool ok = lo && hi && (hi->max - hi->min) > (lo->max - lo->min);
    rows.push_back(
        {"Frame-time spread grows with the resolution",
         "\"the standard deviation of the rendering time per frame are larger under higher resolutions\" "
         "(5.1, "
         "fig. 12c; Tables 7-8: max - min " +
             n(thesisSpread("FOLAR", "B", 50), "%.1f") + " ms at B 50^2, " +
             n(thesisSpread("FOLAR", "B", 3000), "%.0f") + " ms at 3000^2)",
         lo && hi
             ? "FOLAR B max - min: " + n(lo->max - lo->min, "%.2f") + " ms at " + std::to_string(b.front()) +
                   "^2 (" + n((lo->max - lo->min) / lo->median * 100, "%.0f") + "% of the median), " +
                   n(hi->max - hi->min, "%.1f") + " ms at " + std::to_string(b.back()) + "^2 (" +
                   n((hi->max - hi->min) / hi->median * 100, "%.0f") + "%), " + std::to_string(hi->frames) +
                   " frames each"
             : "n/a",
         lo && hi ? std::string(yesNo(ok)) + " in ms (criterion: the largest size's max - min is the larger)"
                  : "n/a",
         "the spread in ms follows the time; relative to the median it is the machine's load (shared "
         "cores)"});
  }
  // 6. Stereo: two eyes cost two views.
  {
    const double r = f.stereoEyes.median / f.stereoMono.median;
    const double w = f.stereoMono.work ? double(f.stereoEyes.work) / f.stereoMono.work : NAN;
    rows.push_back(
        {"Two eyes cost twice one view (no halving by multi-projection)",
         "\"multi-projection does not allow us to reduce the rendering time by half\"; \"the rendering time "
         "is of "
         "the same proportion to the number of rendered fragments on VR than it on flat displays\" (6.1)",
         "Group 1, " + std::to_string(f.stereoSize) + "^2 per eye: two eyes " +
             n(f.stereoEyes.median, "%.1f") + " ms, mono " + n(f.stereoMono.median, "%.1f") +
             " ms: " + n(r, "%.2f") + "x",
         std::string(yesNo(r >= 1.6 && r <= 2.4)) + " (criterion: 1.6 to 2.4 times)",
         "the two eyes shade " + n(w, "%.2f") + " times the fragments (" +
             n(f.stereoMono.median * 1e6 / std::max<int64_t>(1, f.stereoMono.work), "%.0f") + " and " +
             n(f.stereoEyes.median * 1e6 / std::max<int64_t>(1, f.stereoEyes.work), "%.0f") +
             " ns per fragment)"});
  }
  // 7-8. SSE(tau) against SSE(L).
  {
    int tauHigherStep = 0, tauHigherConv = 0, total = 0;
    std::vector<double> tauS, lS, lC;
    for (const auto& [name, s] : f.sseStep) {
      ++total;
      tauHigherStep += s[0] > s[1];
      tauHigherConv += f.sseConverged.at(name)[0] > f.sseConverged.at(name)[1];
      tauS.push_back(s[0]), lS.push_back(s[1]), lC.push_back(f.sseConverged.at(name)[1]);
    }
    const std::string measured = "groups 1-3 (" + std::to_string(total) + " scenes): SSE(tau) " +
                                 range(tauS, "%.4f") + ", SSE(L) " + range(lS, "%.3f") +
                                 " against the step-0.01 march (" + range(lC, "%.3f") +
                                 " against the converged one)";
    rows.push_back({"SSE(tau) is well above SSE(L)",
                    "\"SSE(τ) is significantly higher than SSE(L)\" (5.2, fig. 15a)",
                    measured + "; SSE(tau) is the higher in " + std::to_string(tauHigherStep) + " of " +
                        std::to_string(total) + " (step 0.01) and " + std::to_string(tauHigherConv) + " of " +
                        std::to_string(total) + " (converged)",
                    std::string(yesNo(tauHigherStep * 2 > total)) + " (criterion: in most scenes)",
                    "the thesis's own 6.2.1 says the reverse (next row); tau correlates at " +
                        range(
                            [&] {
                              std::vector<double> v;
                              for (double x : tauS) v.push_back(1 - x / 2);
                              return v;
                            }(),
                            "%.3f") +
                        " between the methods"});
    rows.push_back(
        {"SSE is lower for tau than for L",
         "\"we observed relatively lower SSE values on the optical thickness of the fog, τ, and relatively "
         "higher "
         "SSE values on the amount of radiance from the laser, L\" (6.2.1)",
         "SSE(tau) is the lower in " + std::to_string(total - tauHigherStep) + " of " +
             std::to_string(total) + " against step 0.01, " + std::to_string(total - tauHigherConv) + " of " +
             std::to_string(total) + " against the converged march",
         std::string(yesNo(tauHigherStep == 0)) + " against the thesis's step 0.01" +
             (tauHigherConv ? "; not everywhere against the converged march" : ""),
         [&] {
           std::vector<double> march, folar;
           for (const auto& [k, s] : f.sseMarch) march.push_back(s[1]);
           for (const auto& [k, s] : f.sseStep) folar.push_back(s[1]);
           const double mm = median(march), mf = median(folar);
           return "the step-0.01 march's own SSE(L) against the converged one is " + range(march, "%.3f") +
                  " (median " + n(mm, "%.3f") + ", against FOLAR's " + n(mf, "%.3f") +
                  " against step 0.01): " +
                  (mm > 0.5 * mf
                       ? "the thesis's reference carries an error of the same order as the one it measures"
                       : "the thesis's reference is much closer to converged than FOLAR is");
         }()});
  }
  // 9. SSE(L) rises with density.
  {
    std::string measured;
    bool allStep = true, allConv = true;
    for (const char* g : {"group1", "group2"}) {
      std::vector<double> st, cv;
      for (const char* s : {"-sigma0.2", "-sigma1", "-sigma5"}) {
        const std::string name = std::string(g) + s;
        if (!f.sseStep.count(name)) continue;
        st.push_back(f.sseStep.at(name)[1]), cv.push_back(f.sseConverged.at(name)[1]);
      }
      if (st.size() != 3) continue;
      const bool upS = st[0] < st[1] && st[1] < st[2], upC = cv[0] < cv[1] && cv[1] < cv[2];
      allStep = allStep && upS, allConv = allConv && upC;
      measured += std::string(measured.empty() ? "" : "; ") + g +
                  " at sigma 0.2 / 1 / 5: " + n(st[0], "%.3f") + " / " + n(st[1], "%.3f") + " / " +
                  n(st[2], "%.3f") + " (step 0.01), " + n(cv[0], "%.3f") + " / " + n(cv[1], "%.3f") + " / " +
                  n(cv[2], "%.3f") + " (converged)";
    }
    rows.push_back({"SSE(L) rises with the fog density",
                    "\"By looking at SSE(L) only, we can see that the amount of difference rises when the "
                    "fog density is "
                    "increased\" (5.2)",
                    measured,
                    std::string(yesNo(allStep)) + " against step 0.01; " +
                        (allConv ? "holds" : "does not hold") + " against the converged march",
                    "see the SSE table: whether it rises depends on the reference"});
  }
  // 10. Group 3's SSE(tau) highest.
  {
    double g3 = NAN, other = -INFINITY;
    std::string otherName;
    for (const auto& [name, s] : f.sseStep) {
      if (name == "group3-sigma1")
        g3 = s[0];
      else if (s[0] > other)
        other = s[0], otherName = name;
    }
    rows.push_back(
        {"Group 3 (view along the laser) has the highest SSE(tau)",
         "\"SSE(τ) for image pair 3 is higher compared to other image pairs\" (5.2)",
         "group 3: " + n(g3, "%.4f") + "; highest of the others: " + n(other, "%.4f") + " (" + otherName +
             ")",
         std::string(yesNo(g3 > other)) + " (against the step-0.01 march, as the thesis)",
         "SSE(tau) does not involve the laser; it measures the ray-mapped textures' tau, whose interpolation "
         "error depends on the view direction against the 12 group directions (docs/accuracy.md, claim 11)"});
  }
  // 11. Broader flare in the ray-march.
  {
    int broader = 0, broaderPrinted = 0, total = 0;
    std::vector<double> ratio, printed, offF, offC;
    for (const auto& [name, b] : f.beamFolar) {
      const BeamMetrics& cv = f.beamConverged.at(name);
      if (!(b.glowShare > 0) || !(cv.glowShare > 0)) continue;
      ++total;
      broader += cv.glowShare > b.glowShare;
      broaderPrinted += cv.printedShare > b.printedShare;
      ratio.push_back(cv.glowShare / b.glowShare);
      printed.push_back(b.printedShare > 0 ? cv.printedShare / b.printedShare : NAN);
      offF.push_back(b.shareOutside), offC.push_back(cv.shareOutside);
    }
    rows.push_back(
        {"The ray-march's flare is broader than FOLAR's",
         "the ray-casting result \"has a greater range of 'flare'\" (5.2); \"the images from ray-casting "
         "always show "
         "a broader range of illuminated fog by laser\" (6.2.1); \"the shape and range of the flare around "
         "laser "
         "were not perfect\" (6.3)",
         "glow area (L >= " + fmt(kGlowLevel, "%g") +
             " of the 99th percentile), converged march / FOLAR: " + range(ratio, "%.2f") +
             ", larger in the march in " + std::to_string(broader) + " of " + std::to_string(total) +
             " scenes; area with L >= 1 (the thesis's saturated prints): " + range(printed, "%.2f") +
             ", larger in the march in " + std::to_string(broaderPrinted) + " of " + std::to_string(total),
         std::string(yesNo(total > 0 && broader == total)) +
             " for the glow area (criterion: larger in the march in every scene)" +
             (broaderPrinted == total && total > 0 ? "; holds for the saturated area" : ""),
         "share of L on pixels whose nearest point to the laser is off the chord: FOLAR " +
             range(offF, "%.3f") + ", converged march " + range(offC, "%.3f") +
             " (FOLAR reads Density(N_in) at a chord end there, "
             "docs/method.md section 4 step 10)"});
  }
  // 12-13. Optical thickness: pattern and magnitude.
  {
    std::vector<double> corr, ratio;
    for (const auto& [name, s] : f.sseConverged) corr.push_back(1 - s[0] / 2);
    for (const auto& [name, b] : f.beamFolar) ratio.push_back(b.meanTau / f.beamConverged.at(name).meanTau);
    double worst = 0;
    for (double r : ratio) worst = std::max(worst, std::fabs(r - 1));
    rows.push_back({"The optical thickness shows the same pattern in both methods",
                    "\"we can clearly see a similar pattern for the optical thickness between the images "
                    "from the two methods\" (6.2.1, fig. 20)",
                    "correlation of tau with the converged march: " + range(corr, "%.4f"),
                    std::string(yesNo(!corr.empty() && *std::min_element(corr.begin(), corr.end()) > 0.97)) +
                        " (criterion: 0.97 or more)",
                    "both integrate the same density function along each pixel's ray (docs/method.md "
                    "sections 1 and 4)"});
    rows.push_back({"The optical thickness's magnitude differs between the methods",
                    "\"The intensity of the optical thickness from the two methods seems to differ\" (6.2.1)",
                    "mean tau, FOLAR / converged march: " + range(ratio, "%.4f"),
                    std::string(yesNo(worst > 0.05)) + " here (largest difference " + n(100 * worst, "%.1f") +
                        "%; criterion: over 5%)",
                    "FOLAR's tau is sigma R tau_n with tau_n the chord integral of the same density "
                    "(docs/method.md section 4 "
                    "step 4); where the thesis's differed is interpreted in docs/accuracy.md, claim 14"});
  }
  // 14-15. The beam along the laser.
  {
    auto corrOf = [&](const std::string& name, bool differences) -> double {
      if (!f.beamFolar.count(name) || f.beamFolar.at(name).profile.empty()) return NAN;
      std::vector<double> a = f.beamFolar.at(name).profile, b = f.beamConverged.at(name).profile;
      if (differences) {
        for (size_t i = 0; i + 1 < a.size(); ++i) a[i] = a[i + 1] - a[i], b[i] = b[i + 1] - b[i];
        a.pop_back(), b.pop_back();
      }
      return correlation(a, b);
    };
    const double c15 = corrOf("group1-sigma5", false), c21 = corrOf("group2-sigma1", false);
    const double d15 = corrOf("group1-sigma5", true), d21 = corrOf("group2-sigma1", true);
    rows.push_back({"The beam dims the same way further into the fog",
                    "\"The effect that laser looks dimmer when further inside the fog volume is roughly the "
                    "same between the "
                    "two methods\" (6.2.1, images c and f: group 1 at sigma 5)",
                    "group1-sigma5, L along the laser (FOLAR vs converged march): correlation " +
                        n(c15, "%.3f") + " of the profiles, " + n(d15, "%.3f") +
                        " of their bin-to-bin changes",
                    std::string(yesNo(c15 >= 0.9)) + " (criterion: profiles correlate at 0.9 or more)",
                    "L summed per bin of laser z over pixels within " + fmt(kBeamCore, "%g") +
                        " of the laser, " + std::to_string(kProfileBins) + " bins"});
    rows.push_back(
        {"The beam's unevenness from the noise differs between the methods",
         "\"the effect of uneven lightness of the laser that uneven fog density gives also seems to differ "
         "between "
         "the two methods\" (6.2.1, images h and k: group 2 at sigma 1)",
         "group2-sigma1: correlation " + n(c21, "%.3f") + " of the profiles, " + n(d21, "%.3f") +
             " of their bin-to-bin changes (the unevenness)",
         std::string(yesNo(d21 < 0.9)) + " (criterion: the changes correlate below 0.9)",
         "the same profiles as the row before; group1-sigma5's changes correlate at " + n(d15, "%.3f")});
  }
  // 16-17. Curving artifacts near parallel views; rare.
  {
    const double thesisNear = f.nearParallelMedianL.count("FOLAR thesis attenuation")
                                  ? f.nearParallelMedianL.at("FOLAR thesis attenuation")
                                  : NAN;
    const double defNear = f.nearParallelMedianL.count("FOLAR") ? f.nearParallelMedianL.at("FOLAR") : NAN;
    rows.push_back(
        {"Artifacts where the laser is parallel to the view",
         "\"On image (m), there are noticeable artifacts around the laser, curving to the disappearing point "
         "of the "
         "laser\" (6.2.1, fig. 21: group 3)",
         "group 3, SSE(L) against the converged march: " + n(f.group3ThesisL, "%.3f") +
             " with the thesis's "
             "attenuation, " +
             n(f.group3DefaultL, "%.3f") +
             " with the scaled default; laser placements within 10 "
             "degrees of the view: median " +
             n(thesisNear, "%.2f") + " and " + n(defNear, "%.2f"),
         std::string(f.group3ThesisL >= kFailSse ? "**holds** with the thesis's attenuation"
                                                 : "**does not hold** with the thesis's attenuation") +
             (f.group3DefaultL < kFailSse ? "; not with the default" : "; also with the default"),
         "the only difference between the two is eq. 39's exponent sigma lambda_max, which grows like 1/sin "
         "of "
         "the view-laser angle (section \"Where each method fails\")"});
    const MapSummary* t =
        f.viewMap.count("FOLAR thesis attenuation") ? &f.viewMap.at("FOLAR thesis attenuation") : nullptr;
    rows.push_back({"That failure is rare in practice",
                    "\"given the condition that the laser is parallel to the viewing direction and close to "
                    "the center of the "
                    "field of view, this effect should be rare\" (6.2.1)",
                    t ? "thesis attenuation fails in " + std::to_string(t->failing) + " of " +
                            std::to_string(t->cases) + " view directions (" +
                            n(100 * f.viewSphereFailFraction, "%.1f") + "% of the sphere), up to " +
                            n(t->maxAngleFailing, "%.0f") + " degrees from the laser"
                      : "n/a",
                    t ? std::string(yesNo(f.viewSphereFailFraction < 0.05)) +
                            " (criterion for rare: under 5% of view directions)"
                      : "n/a",
                    "views within a cone of half-angle a around the laser cover 1 - cos(a) of the sphere: " +
                        n(100 * (1 - std::cos((t ? t->maxAngleFailing : NAN) * M_PI / 180)), "%.1f") +
                        "% for a = " + n(t ? t->maxAngleFailing : NAN, "%.0f") + " degrees"});
  }
  // 18. Direction and length.
  {
    std::vector<double> angle, length;
    for (const auto& [name, b] : f.beamFolar) {
      const BeamMetrics& cv = f.beamConverged.at(name);
      if (!b.elongated || !cv.elongated) continue;
      double d = std::fabs(b.axisDeg - cv.axisDeg);
      angle.push_back(std::min(d, 180 - d));
      length.push_back(b.lengthPx / cv.lengthPx);
    }
    bool ok = !angle.empty();
    for (size_t i = 0; i < angle.size(); ++i) ok = ok && angle[i] < 5 && length[i] > 0.8 && length[i] < 1.25;
    rows.push_back({"The beam has the right direction and length",
                    "\"the laser effect is rendered in the correct direction and length\" (6.3)",
                    "brightest 2% of pixels, FOLAR against the converged march, in the " +
                        std::to_string(angle.size()) + " scenes where both form a line: axis difference " +
                        range(angle, "%.1f") + " degrees, length ratio " + range(length, "%.2f"),
                    std::string(yesNo(ok)) + " (criterion: within 5 degrees and 0.8 to 1.25 times)",
                    "the beam's position comes from the same pixel rays and laser in both methods"});
  }
  // 19. The user study.
  {
    const auto d = [&](const char* k) { return f.displayDiff.count(k) ? f.displayDiff.at(k) : NAN; };
    const bool consistent = d("2-1") > d("3-2") && d("3-1") > d("3-2");
    rows.push_back({"Viewers always notice the difference between the methods",
                    "\"the difference in the rendered result between the two methods is always noticeable "
                    "for teenagers at "
                    "ages from 15 to 17\" (6.2.2; Table 4: p < 0.00001 for every set)",
                    "mean display difference (1/255) of the study's pairs: set 1-1 " + n(d("1-1"), "%.1f") +
                        ", 2-1 " + n(d("2-1"), "%.1f") + ", 3-1 " + n(d("3-1"), "%.1f") +
                        ", against 3-2 (one method, sigma 3 vs 5) " + n(d("3-2"), "%.1f"),
                    std::string("not testable here (no participants); the image proxy is ") +
                        (consistent ? "consistent" : "not consistent"),
                    std::string("FOLAR against the ray-march at one density differs ") +
                        (d("2-1") > d("3-2") ? "more" : "less") +
                        " than one method at sigma 3 against 5 (realistic coloring), "
                        "and FOLAR at sigma 3 against the ray-march at 5 differs " +
                        (d("3-1") > d("3-2") ? "more" : "less") +
                        " than one method across the same densities"});
  }
  // 20. Billboards.
  {
    const bool ok = f.folarRollTauMax - f.folarRollTauMin < 0.005 &&
                    f.classicRollTauLast > f.classicRollTauFirst && f.folarDiffTau < f.classicDiffTau;
    rows.push_back(
        {"FOLAR overcomes the flat look of billboard particles",
         "\"FOLAR is still able to overcome the issue of billboard sprites for the particle system\" (6.3; "
         "2.2.2)",
         "head roll 0-" + n(c.options.rollMaxDeg, "%g") +
             " degrees, SSE(tau) against the converged march: FOLAR " + n(f.folarRollTauMin, "%.4f") + " - " +
             n(f.folarRollTauMax, "%.4f") + ", classic fog " + n(f.classicRollTauFirst, "%.3f") + " to " +
             n(f.classicRollTauLast, "%.3f") + "; binocular difference SSE(tau): FOLAR " +
             n(f.folarDiffTau, "%.3f") + ", classic " + n(f.classicDiffTau, "%.3f"),
         std::string(yesNo(ok)) + " (criterion: FOLAR's roll range under 0.005, the classic fog's error "
                                  "growing, FOLAR's binocular SSE the lower)",
         "FOLAR looks the fog up along each eye's own rays; the classic card's pattern turns with the head"});
  }
  // 21-22. Overlap and variable view.
  {
    const auto one = f.overlap.count("one") ? f.overlap.at("one") : Sse3{NAN, NAN, NAN};
    const auto two = f.overlap.count("two, centres 1 R apart") ? f.overlap.at("two, centres 1 R apart")
                                                               : Sse3{NAN, NAN, NAN};
    const auto mid = f.overlap.count("two, centres 1.5 R apart") ? f.overlap.at("two, centres 1.5 R apart")
                                                                 : Sse3{NAN, NAN, NAN};
    rows.push_back({"Overlapping particles are approximated badly",
                    "\"we may expect lousy approximation when the volumes of the particles collide\" (3.1)",
                    "FOLAR against the converged march, SSE tau / L: one particle " + n(one[0], "%.4f") +
                        " / " + n(one[1], "%.3f") + "; two, 1.5 R apart " + n(mid[0], "%.4f") + " / " +
                        n(mid[1], "%.3f") + "; two, 1 R apart " + n(two[0], "%.4f") + " / " +
                        n(two[1], "%.3f"),
                    std::string("tau: ") + (two[0] > 1.5 * one[0] ? "**holds**" : "**does not hold**") +
                        " (" + n(two[0] / one[0], "%.2f") + "x the single particle's SSE); L: " +
                        (two[1] > 1.5 * one[1] ? "**holds**" : "**does not hold**") + " (" +
                        n(two[1] / one[1], "%.2f") + "x)",
                    "tau is summed over particles, so each particle's texture error adds; each particle's L "
                    "is attenuated "
                    "only by its own fog (criterion: 1.5 times the single particle's SSE)"});
    const MapSummary* d = f.viewMap.count("FOLAR") ? &f.viewMap.at("FOLAR") : nullptr;
    rows.push_back(
        {"FOLAR stays a good approximation from every viewing angle",
         "\"in terms of visual correctness in variable viewing angle, this should still be a considerable "
         "approximation\" (3.1)",
         d ? "over " + std::to_string(d->cases) + " view directions: median SSE(tau) " +
                 n(d->medianTau, "%.4f") + ", median SSE(L) " + n(d->medianL, "%.3f") + ", " +
                 std::to_string(d->failing) + " failing (SSE(L) >= " + fmt(kFailSse, "%g") + ")"
           : "n/a",
         d ? std::string(yesNo(d->medianL < 0.5 && d->medianTau < 0.05)) +
                 " for the median view (criterion: SSE(L) under 0.5, SSE(tau) under 0.05)" +
                 (d->failing ? ", not for every view" : "")
           : "n/a",
         "section \"Where each method fails\" lists the failing views and what their pixels carry"});
  }
  // 23. The tables.
  rows.push_back(
      {"The method needs its tables at 512^2 (ray-mapped textures), 256^2 and 256^3 (light models)",
       "the tables of the thesis's implementation (docs/method.md section 3)",
       "the rule of section \"Tables sized to the scene\" picks " + std::to_string(f.autoRaymap) + " / " +
           std::to_string(f.autoLight) + " for the shipped scenes, within the bound in " +
           std::to_string(f.rulePasses) + " of " + std::to_string(f.ruleCases) +
           " measured cases (largest difference on the shipped scenes: tau " +
           n(100 * f.autoWorstRelTau, "%.2f") + "%, L " + n(100 * f.autoWorstRelL, "%.2f") +
           "% of the image's maximum)",
       "**larger than the scenes need**",
       "one scene's tables build in " + n(f.buildAutoSeconds, "%.2f") + " s instead of " +
           n(f.buildFullSeconds, "%.2f") + " s and take " + n(f.memoryAutoBytes / 1e6, "%.2f") +
           " MB instead of " + n(f.memoryFullBytes / 1e6, "%.1f") + " MB"});
  std::ostringstream md;
  md << "## The thesis's claims against this reproduction\n\nEvery quantitative or testable claim the thesis "
        "makes about "
     << "accuracy, speed and stability, against this run's measurements (the sections below hold the full "
        "numbers). "
     << "\"Holds\" is decided by the criterion in the row; speed is compared as ratios and scaling, since "
        "the thesis "
     << "timed a GPU and this run a CPU. Interpretations of the reasons: docs/accuracy.md, \"The thesis's "
        "claims\" "
     << "(by number).\n\n| # | claim | thesis | measured here | holds? | why (measured) |\n| ---: | --- | "
        "--- | --- | --- | --- |\n";
  int k = 0;
  for (const Claim& r : rows)
    md << "| " << ++k << " | " << r.claim << " | " << r.thesis << " | " << r.measured << " | " << r.holds
       << " | " << r.why << " |\n";
  std::ostringstream csv;
  csv << "number,claim,holds\n";
  k = 0;
  for (const Claim& r : rows) {
    std::string h = r.holds, cl = r.claim;
    h.erase(std::remove(h.begin(), h.end(), '*'), h.end());
    for (std::string* s : {&h, &cl})
      for (char& ch : *s)
        if (ch == ',') ch = ';';
    csv << ++k << "," << cl << "," << h << "\n";
  }
  return {md.str() + "\n", {{"claims.csv", csv.str()}}, {}};
}

Section limitationsSection(StudyContext& c) {
  const Findings& f = c.findings;
  const StudyOptions& o = c.options;
  double worstSpread = 0;
  std::string worstWhat;
  for (const auto& [key, t] : f.timing)
    if (t.min > 0 && t.max / t.min > worstSpread)
      worstSpread = t.max / t.min,
      worstWhat = std::get<0>(key) + " " + std::get<1>(key) + " " + std::to_string(std::get<2>(key)) + "^2";
  std::vector<double> marchConv;
  for (const auto& [name, s] : f.sseMarch) marchConv.push_back(s[1]);
  const MapSummary* rm =
      f.viewMap.count("ray-march step 0.01") ? &f.viewMap.at("ray-march step 0.01") : nullptr;
  std::ostringstream md;
  md << "## Limitations\n\nWhat bounds these measurements, measured in this run where it can be "
        "(docs/accuracy.md, "
     << "\"Limitations\", lists what cannot be measured here):\n\n"
     << "- **The reference.** The converged march (step " << o.convergedStep
     << ") against one at half its step, Group 1, "
     << "SSE tau / L / ln L: " << n(f.referenceStep[0], "%.2g") << " / " << n(f.referenceStep[1], "%.2g")
     << " / " << n(f.referenceStep[2], "%.2g") << " at " << o.mapSize << "^2, "
     << n(f.referenceStepLarge[0], "%.2g") << " / " << n(f.referenceStepLarge[1], "%.2g") << " / "
     << n(f.referenceStepLarge[2], "%.2g") << " at " << c.size
     << "^2. Errors against it below that level are not resolved.\n"
     << "- **Image size.** The scenes render at " << c.size << "^2 (the thesis: 512^2), the failure maps at "
     << o.mapSize << "^2. The step-0.01 march's SSE(L) against the converged one is "
     << range(marchConv, "%.3f") << " at " << c.size << "^2 (groups 1-3) and "
     << (rm ? n(rm->medianL, "%.3f") : std::string("n/a")) << " (median over the view map) at " << o.mapSize
     << "^2: the beam core's sampling changes with the pixel size, and beam-core pixels are "
     << n(100 * f.mapCoreFraction, "%.1f") << "% of a map image's particle pixels.\n"
     << "- **Timing.** " << o.threads << " CPU thread(s), " << isaName(activeIsa()) << " kernels, "
     << o.timingFrames
     << " frames per measurement on a shared machine: the largest max / min over one measurement's frames "
        "was "
     << n(worstSpread, "%.2f") << " (" << worstWhat
     << "). GPU times do not transfer; ratios and scaling do only as far as "
     << "both methods are bound by the same work.\n"
     << "- **Table sizes.** The rule is checked on " << f.ruleCases
     << " measured cases (groups 1-3, noise and densities "
     << "as listed there); "
     << (f.ruleCases == f.rulePasses ? "all within the bound"
                                     : std::to_string(f.ruleCases - f.rulePasses) + " outside it")
     << ". Scenes far from those (many small particles, noise above s0 = 4) are covered by the rule's "
        "formula, not by a "
     << "measurement.\n";
  return {md.str() + "\n", {}, {}};
}

}  // namespace folar::study
