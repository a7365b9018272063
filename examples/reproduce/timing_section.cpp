// Report section: frame-time sweeps of the benchmark scenes A and B for both methods, within a
// time budget, including the thesis's own sizes, each the median of several frames with its
// range, the two methods alternating frame by frame; the stereo cost of two eyes against one; the
// thesis's raw frame times beside them.
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "study_context.h"
#include "study_util.h"
#include "thesis_data.h"

namespace folar::study {

namespace {

struct ThesisSummary {
  bool found = false;
  double mean = NAN, median = NAN, min = NAN, max = NAN;  // ms
};
ThesisSummary thesisSummary(const std::string& method, const std::string& scene, int size) {
  ThesisSummary s;
  for (const ThesisTiming& t : thesisTimings())
    if (method == t.method && scene == t.scene && size == t.size) {
      std::vector<double> ms(t.seconds.begin(), t.seconds.end());
      for (double& v : ms) v *= 1e3;
      double sum = 0;
      for (double v : ms) sum += v;
      s = {true, sum / ms.size(), median(ms), *std::min_element(ms.begin(), ms.end()),
           *std::max_element(ms.begin(), ms.end())};
    }
  return s;
}

std::string orEmpty(double v, const char* format) {
  return std::isfinite(v) ? fmt(v, format) : std::string();
}

}  // namespace

Section timingSection(StudyContext& c) {
  const StudyOptions& o = c.options;
  Findings& f = c.findings;
  const int frames = std::max(1, o.timingFrames);
  // Sizes: the thesis's where the budget allows (A 500 and 1000, B 50 and 300, the ray-march at the
  // smaller ones), and a few below them for the slope.
  const std::map<std::pair<std::string, Method>, std::vector<int>> sizes =
      o.full ? std::map<std::pair<std::string, Method>,
                        std::vector<int>>{{{"A", Method::Folar}, {64, 128, 256, 500, 1000, 1500, 2000, 3000}},
                                          {{"A", Method::Raymarch}, {64, 128, 256, 500, 1000, 2000}},
                                          {{"B", Method::Folar}, {50, 128, 300, 500, 1000, 1200, 2000, 3000}},
                                          {{"B", Method::Raymarch}, {50, 128, 300}}}
             : std::map<std::pair<std::string, Method>, std::vector<int>>{
                   {{"A", Method::Folar}, {64, 128, 256, 500, 1000}},
                   {{"A", Method::Raymarch}, {64, 128, 256, 500}},
                   {{"B", Method::Folar}, {50, 128, 300, 500, 1000}},
                   {{"B", Method::Raymarch}, {50, 128, 300}}};
  std::ostringstream csv, ratioCsv, thesisCsv, table, ratioTable, skipped;
  csv << "method,scene,size,frames,median_ms,min_ms,max_ms,work_per_frame,ns_per_work,thesis_mean_ms,thesis_"
         "median_ms,"
         "thesis_min_ms,thesis_max_ms\n";
  ratioCsv << "scene,size,frames,median_ratio,min_ratio,max_ratio,thesis_mean_ratio,thesis_median_ratio\n";
  thesisCsv << "method,scene,size,frames,mean_ms,median_ms,min_ms,max_ms\n";
  for (const ThesisTiming& t : thesisTimings()) {
    const ThesisSummary s = thesisSummary(t.method, t.scene, t.size);
    thesisCsv << t.method << "," << t.scene << "," << t.size << ",20," << fmt(s.mean, "%.2f") << ","
              << fmt(s.median, "%.2f") << "," << fmt(s.min, "%.2f") << "," << fmt(s.max, "%.2f") << "\n";
  }
  table << "| method | scene | size | frames | median ms | min - max ms | work per frame | ns per unit of "
           "work | thesis "
           "mean ms (median; min - max) |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  ratioTable << "| scene | size | ray-march / FOLAR here: median (min - max over alternating pairs) | thesis "
                "ray-casting "
                "/ FOLAR, means (medians) |\n| --- | ---: | ---: | ---: |\n";
  // Seconds per unit of estimated work (estimateWork), to predict the next size: first guesses, then
  // measured.
  std::map<Method, double> secondsPerEstimate{{Method::Folar, 1e-7}, {Method::Raymarch, 3e-8}};
  std::map<Method, double> nsPerWork;
  const auto sweepStart = std::chrono::steady_clock::now();
  for (const Scene* bench : {&c.benchA, &c.benchB}) {
    const std::string sceneName = bench == &c.benchA ? "A" : "B";
    std::set<int> all;
    for (Method m : {Method::Folar, Method::Raymarch})
      for (int s : sizes.at({sceneName, m})) all.insert(s);
    for (int s : all) {
      Scene sc = *bench;
      sc.width = sc.height = s;
      const std::vector<View> views = {monoView(sc)};
      std::vector<Method> methods;
      double predicted = 0;
      for (Method m : {Method::Folar, Method::Raymarch}) {
        const auto& list = sizes.at({sceneName, m});
        if (std::find(list.begin(), list.end(), s) == list.end()) continue;
        const double frame = estimateWork(sc, views, m, 0.01) * secondsPerEstimate[m];
        // The budget: skip a size whose predicted frames would overrun it.
        if (secondsSince(sweepStart) + predicted + frame * (frames + 1) > o.budgetSeconds) {
          skipped << (skipped.tellp() ? ", " : "") << (m == Method::Folar ? "FOLAR " : "ray-march ")
                  << sceneName << " " << s << "^2 (predicted " << fmt(frame * (frames + 1), "%.0f") << " s)";
          continue;
        }
        predicted += frame * (frames + 1);
        methods.push_back(m);
      }
      if (methods.empty()) continue;
      std::map<Method, std::vector<double>> ms;
      std::map<Method, int64_t> work;
      auto frame = [&](Method m) {
        int64_t w = 0;
        const auto t0 = std::chrono::steady_clock::now();
        renderViews(sc, views, m, c.samplers.at(sc.sigma), 0.01, o.threads, &w);
        work[m] = w;
        return secondsSince(t0) * 1e3;
      };
      // Warm-up (caches, first-touch pages) where a frame is short enough for it to matter.
      for (Method m : methods)
        if (estimateWork(sc, views, m, 0.01) * secondsPerEstimate[m] < 0.5) frame(m);
      for (int rep = 0; rep < frames; ++rep)
        for (Method m : methods) ms[m].push_back(frame(m));  // alternating, so both see the same machine
      for (Method m : methods) {
        const Timing t = summarize(ms[m], work[m]);
        const std::string label = m == Method::Folar ? "FOLAR" : "ray-march";
        f.timing[{label, sceneName, s}] = t;
        nsPerWork[m] = t.median * 1e6 / std::max<int64_t>(1, t.work);
        secondsPerEstimate[m] = t.median * 1e-3 / std::max<int64_t>(1, estimateWork(sc, views, m, 0.01));
        const ThesisSummary th = thesisSummary(label, sceneName, s);
        csv << label << "," << sceneName << "," << s << "," << t.frames << "," << fmt(t.median, "%.3f") << ","
            << fmt(t.min, "%.3f") << "," << fmt(t.max, "%.3f") << "," << t.work << ","
            << fmt(nsPerWork[m], "%.3f") << "," << orEmpty(th.mean, "%.2f") << ","
            << orEmpty(th.median, "%.2f") << "," << orEmpty(th.min, "%.2f") << "," << orEmpty(th.max, "%.2f")
            << "\n";
        table << "| " << label << " | " << sceneName << " | " << s << " | " << t.frames << " | "
              << fmt(t.median, "%.1f") << " | " << fmt(t.min, "%.1f") << " - " << fmt(t.max, "%.1f") << " | "
              << t.work << " | " << fmt(nsPerWork[m], "%.1f") << " | "
              << (th.found ? fmt(th.mean, "%.1f") + " (" + fmt(th.median, "%.1f") + "; " +
                                 fmt(th.min, "%.1f") + " - " + fmt(th.max, "%.1f") + ")"
                           : std::string())
              << " |\n";
      }
      if (methods.size() == 2) {
        std::vector<double> ratios;
        for (int rep = 0; rep < frames; ++rep)
          ratios.push_back(ms[Method::Raymarch][rep] / ms[Method::Folar][rep]);
        const Timing r = summarize(ratios, 0);
        const ThesisSummary tf = thesisSummary("FOLAR", sceneName, s),
                            tr = thesisSummary("ray-march", sceneName, s);
        const double thMean = tr.found && tf.found ? tr.mean / tf.mean : NAN;
        const double thMedian = tr.found && tf.found ? tr.median / tf.median : NAN;
        ratioCsv << sceneName << "," << s << "," << r.frames << "," << fmt(r.median, "%.2f") << ","
                 << fmt(r.min, "%.2f") << "," << fmt(r.max, "%.2f") << "," << orEmpty(thMean, "%.1f") << ","
                 << orEmpty(thMedian, "%.1f") << "\n";
        ratioTable << "| " << sceneName << " | " << s << " | " << fmt(r.median, "%.1f") << " ("
                   << fmt(r.min, "%.1f") << " - " << fmt(r.max, "%.1f") << ") | "
                   << (std::isfinite(thMean) ? fmt(thMean, "%.1f") + " (" + fmt(thMedian, "%.1f") + ")"
                                             : std::string())
                   << " |\n";
      }
      c.log << "timing " << sceneName << " " << s << "^2 (" << fmt(c.elapsed(), "%.1f") << " s)\n";
    }
  }
  if (const auto it = f.timing.find({"ray-march", "A", 500}); it != f.timing.end())
    f.marchSamplesPerPixelA = double(it->second.work) / (500.0 * 500.0);
  // Stereo: two eyes against one view of the same size (the thesis's 6.1: the fragment shader runs
  // for each eye).
  std::ostringstream stereo;
  if (const Scene* g1 = c.scene("group1-sigma1")) {
    Scene s = *g1;
    f.stereoSize = std::min(512, 4 * c.size);
    s.width = s.height = f.stereoSize;
    StereoParams st;
    st.ipd = o.ipd;
    s.stereo = st;
    const std::array<View, 2> eyes = stereoViews(s);
    std::vector<double> mono, two;
    int64_t wMono = 0, wTwo = 0;
    for (int rep = -1; rep < frames; ++rep) {  // rep -1: warm-up
      auto t0 = std::chrono::steady_clock::now();
      renderViews(s, {monoView(s)}, Method::Folar, c.samplers.at(s.sigma), 0.01, o.threads, &wMono);
      const double a = secondsSince(t0) * 1e3;
      t0 = std::chrono::steady_clock::now();
      renderViews(s, {eyes[0], eyes[1]}, Method::Folar, c.samplers.at(s.sigma), 0.01, o.threads, &wTwo);
      const double b = secondsSince(t0) * 1e3;
      if (rep >= 0) mono.push_back(a), two.push_back(b);
    }
    f.stereoMono = summarize(mono, wMono), f.stereoEyes = summarize(two, wTwo);
    csv << "FOLAR mono,group1," << f.stereoSize << "," << frames << "," << fmt(f.stereoMono.median, "%.3f")
        << "," << fmt(f.stereoMono.min, "%.3f") << "," << fmt(f.stereoMono.max, "%.3f") << "," << wMono << ","
        << fmt(f.stereoMono.median * 1e6 / std::max<int64_t>(1, wMono), "%.3f") << ",,,,\n";
    csv << "FOLAR two eyes,group1," << f.stereoSize << "," << frames << ","
        << fmt(f.stereoEyes.median, "%.3f") << "," << fmt(f.stereoEyes.min, "%.3f") << ","
        << fmt(f.stereoEyes.max, "%.3f") << "," << wTwo << ","
        << fmt(f.stereoEyes.median * 1e6 / std::max<int64_t>(1, wTwo), "%.3f") << ",,,,\n";
    stereo << "\n### Two eyes\n\nGroup 1, FOLAR, " << f.stereoSize << "^2 per eye (ipd " << fmt(o.ipd, "%g")
           << "), alternating with the mono view of the same size, " << frames << " frames each: mono "
           << fmt(f.stereoMono.median, "%.1f") << " ms (" << fmt(f.stereoMono.min, "%.1f") << " - "
           << fmt(f.stereoMono.max, "%.1f") << ", " << wMono << " fragments), two eyes "
           << fmt(f.stereoEyes.median, "%.1f") << " ms (" << fmt(f.stereoEyes.min, "%.1f") << " - "
           << fmt(f.stereoEyes.max, "%.1f") << ", " << wTwo
           << " fragments): " << fmt(f.stereoEyes.median / f.stereoMono.median, "%.2f")
           << " times the mono frame.\n";
  }
  std::ostringstream md;
  md << "## Frame times\n\nScene A: one particle filling the view; B: ten particles at one place (10 "
        "fragments per "
     << "pixel). Each time is the median of " << frames
     << " frames (after a warm-up frame where a frame takes under 0.5 s), with their range; at each size "
     << "the two methods alternate frame by frame. " << o.threads << " thread(s), budget "
     << fmt(o.budgetSeconds, "%.0f") << " s"
     << (skipped.tellp() ? " (skipped as over budget: " + skipped.str() + ")" : "")
     << ". Work: fragments shaded (FOLAR) or density samples (ray-march). The thesis's columns are computed "
        "from its "
     << "20 raw frames per size (its appendix B.1, Tables 5-9; Radeon RX 580 in Unity). Numbers: "
        "`timing.csv`, "
     << "`timing_ratio.csv`, `thesis_timing.csv`.\n\n![frame times](timing.png)\n\n"
     << table.str()
     << "\nThe ray-march against FOLAR at the sizes where both ran (the ratio of each alternating pair of "
     << "frames):\n\n"
     << ratioTable.str() << stereo.str();
  Section sec{md.str(),
              {{"timing.csv", csv.str()},
               {"timing_ratio.csv", ratioCsv.str()},
               {"thesis_timing.csv", thesisCsv.str()}},
              {}};
  sec.charts.push_back({"timing", {"timing.csv", "thesis_timing.csv", "timing_ratio.csv"}, "timing.png", {}});
  return sec;
}

}  // namespace folar::study
