// Report section: frame-time sweeps of the benchmark scenes A and B for both methods, within a
// time budget, beside the thesis's GPU figures.
#include <map>
#include <sstream>

#include "study_context.h"
#include "study_util.h"

namespace folar::study {

namespace {

// The thesis's figures (docs/method.md section 6), frame times in ms.
const std::map<std::pair<std::string, int>, double> kThesisMs = {
    {{"FOLAR A", 500}, 5.75},  {{"FOLAR A", 1000}, 5.75},    {{"FOLAR A", 2000}, 5.75},    {{"FOLAR A", 3000}, 5.75},
    {{"FOLAR B", 1000}, 6.5},  {{"FOLAR B", 1200}, 8.3},     {{"FOLAR B", 3000}, 44},      {{"ray-march A", 500}, 65},
    {{"ray-march A", 1000}, 256}, {{"ray-march A", 2000}, 1590}, {{"ray-march B", 50}, 160}, {{"ray-march B", 300}, 2200}};

}  // namespace

Section timingSection(StudyContext& c) {
  const StudyOptions& o = c.options;
  std::ostringstream timingCsv, timingTable;
  timingCsv << "method,scene,size,ms,fragments_or_samples\n";
  timingTable << "| method | scene | size | ms per frame | thesis ms | ray-march / FOLAR | thesis ray-march / FOLAR |\n"
              << "| --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  const auto sweepStart = std::chrono::steady_clock::now();
  const std::vector<int> folarSizes = o.full ? std::vector<int>{50, 300, 500, 1000, 1200, 2000, 3000}
                                             : std::vector<int>{32, 50, 64, 128, 256, 512, 1000};
  const std::vector<int> marchSizes = o.full ? std::vector<int>{50, 300, 500, 1000, 2000} : std::vector<int>{32, 50, 64, 128};
  std::map<std::pair<std::string, int>, double> folarMs;
  for (Method method : {Method::Folar, Method::Raymarch})
    for (const Scene* bench : {&c.benchA, &c.benchB}) {
      const std::string sceneName = bench == &c.benchA ? "A" : "B";
      double lastMs = 0;
      int lastSize = 0;
      for (int s : (method == Method::Folar ? folarSizes : marchSizes)) {
        // Each size's time predicts the next (time ~ pixels): stop before the budget runs out.
        const double predicted = lastSize ? lastMs * (double(s) * s) / (double(lastSize) * lastSize) / 1e3 : 0;
        if (secondsSince(sweepStart) + predicted > o.budgetSeconds) break;
        Scene sc = *bench;
        sc.width = sc.height = s;
        c.render(sc, method);  // warm up caches
        const auto t0 = std::chrono::steady_clock::now();
        c.render(sc, method);
        const double ms = secondsSince(t0) * 1e3;
        lastMs = ms, lastSize = s;
        const std::string label = method == Method::Folar ? "FOLAR" : "ray-march";
        if (method == Method::Folar) folarMs[{sceneName, s}] = ms;
        const auto thesis = kThesisMs.find({label + " " + sceneName, s});
        std::string ratio;
        if (method == Method::Raymarch && folarMs.count({sceneName, s})) ratio = fmt(ms / folarMs[{sceneName, s}], "%.1f");
        std::string thesisRatio;
        const auto tf = kThesisMs.find({"FOLAR " + sceneName, s}), tr = kThesisMs.find({"ray-march " + sceneName, s});
        if (method == Method::Raymarch && tf != kThesisMs.end() && tr != kThesisMs.end())
          thesisRatio = fmt(tr->second / tf->second, "%.1f");
        timingTable << "| " << label << " | " << sceneName << " | " << s << " | " << fmt(ms, "%.1f") << " | "
                    << (thesis != kThesisMs.end() ? fmt(thesis->second, "%.1f") : "") << " | " << ratio << " | "
                    << thesisRatio << " |\n";
        timingCsv << label << "," << sceneName << "," << s << "," << fmt(ms, "%.3f") << "\n";
      }
    }
  std::ostringstream md;
  md << "## Frame times\n\nScene A: one particle filling the view; B: ten particles at one place "
     << "(10 fragments per pixel). Wall time of one frame after a warm-up frame, within a budget of "
     << fmt(o.budgetSeconds, "%.0f") << " s; the thesis's times are a Radeon RX 580 in Unity, ours a 2-core CPU: "
     << "compare the ratios, not the times.\n\n"
     << timingTable.str();
  return {md.str(), {{"timing.csv", timingCsv.str()}}, {}};
}

}  // namespace folar::study
