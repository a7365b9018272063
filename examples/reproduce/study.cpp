#include "study.h"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <set>
#include <sstream>

#include "errors.h"
#include "isa.h"
#include "report_html.h"
#include "study_context.h"
#include "study_util.h"

namespace folar {

namespace study {

namespace fs = std::filesystem;

namespace {

std::vector<std::pair<std::string, Scene>> loadThesisScenes(const std::string& dir, int size) {
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().stem().string();
    if (e.path().extension() == ".json" && name.rfind("group", 0) == 0)
      scenes.emplace_back(name, loadScene(e.path().string()));
  }
  std::sort(scenes.begin(), scenes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (scenes.empty()) throw std::runtime_error(dir + ": no group*.json scenes");
  for (auto& entry : scenes) entry.second.width = entry.second.height = size;
  return scenes;
}

// The tables for every density the scenes and the benchmark scenes use.
TableRequest requestFor(const StudyOptions& o, const std::vector<std::pair<std::string, Scene>>& scenes,
                        const Scene& benchA) {
  std::set<double> sigmas{benchA.sigma};
  for (const auto& entry : scenes) sigmas.insert(entry.second.sigma);
  TableRequest request;
  request.raymap.fog = scenes.front().second.fog;
  request.raymap.resolution = o.tables.raymap;
  request.lsm.resolution = o.tables.lsm;
  request.ilsm.resolution = o.tables.ilsm;
  request.sigmas.assign(sigmas.begin(), sigmas.end());
  request.threads = o.threads;
  request.quiet = true;
  return request;
}

}  // namespace

namespace {

// Before any rendering: the chart script exists and python3 can import matplotlib.
const StudyOptions& checkPlotting(const StudyOptions& o) {
  if (o.plotScript.empty()) return o;
  if (!fs::is_regular_file(o.plotScript))
    throw InputError("--plot-script " + o.plotScript +
                     ": no such file (the report's charts need it; give "
                     "--plot-script \"\" to write the report without charts)");
  if (runChild({"/usr/bin/python3", "-c", "import matplotlib"}, /*quiet=*/true) != 0)
    throw InputError(
        "python3 cannot import matplotlib, which draws the report's charts: install Debian's "
        "python3-matplotlib, or give --plot-script \"\" to write the report without charts");
  return o;
}

}  // namespace

StudyContext::StudyContext(const StudyOptions& o, std::ostream& l)
    : options(checkPlotting(o)),
      log(l),
      start(std::chrono::steady_clock::now()),
      size(o.full ? 512 : o.size),
      scenes(loadThesisScenes(o.scenesDir, size)),
      benchA(loadScene(o.scenesDir + "/bench-a.json")),
      benchB(loadScene(o.scenesDir + "/bench-b.json")),
      request(requestFor(o, scenes, benchA)),
      tables(ensureTables(o.tablesDir, request, l)),
      raymap(tables.raymap),
      samplers{&raymap, {}, {}} {
  for (double s : request.sigmas) {
    samplers.lsm.emplace(s, LsmSampler(tables.lsm, s));
    samplers.ilsm.emplace(s, IlsmSampler(tables.ilsm, s));
  }
  fs::create_directories(fs::path(o.out) / "images");
}

ImageF StudyContext::render(const Scene& scene, const Samplers& s, Method method, double step) const {
  std::vector<ImageF> images =
      renderViews(scene, {monoView(scene)}, method, s.at(scene.sigma), step, options.threads);
  return std::move(images.front());
}

ImageF StudyContext::render(const Scene& scene, Method method, double step) const {
  return render(scene, samplers, method, step);
}

const Scene* StudyContext::scene(const std::string& name) const {
  for (const auto& entry : scenes)
    if (entry.first == name) return &entry.second;
  return nullptr;
}

std::string StudyContext::path(const std::string& file) const {
  return (fs::path(options.out) / file).string();
}
std::string StudyContext::imagePath(const std::string& file) const {
  return (fs::path(options.out) / "images" / file).string();
}
double StudyContext::elapsed() const { return secondsSince(start); }

}  // namespace study

void runStudy(const StudyOptions& o, std::ostream& log) {
  study::StudyContext c(o, log);
  // Measured in this order (the claims and the plus variant's targets read what the others found);
  // reported with the claims first, then the targets.
  std::vector<study::Section> measured;
  measured.push_back(study::sseSection(c));
  measured.push_back(study::timingSection(c));
  measured.push_back(study::speedAccuracySection(c));
  measured.push_back(study::failureMapSection(c));
  measured.push_back(study::headMotionSection(c));
  measured.push_back(study::tableSizeSection(c));
  const study::Section claims = study::claimsSection(c), plusTargets = study::plusTargetsSection(c),
                       limitations = study::limitationsSection(c);
  std::vector<const study::Section*> order = {&claims, &plusTargets};
  for (const study::Section& s : measured) order.push_back(&s);
  order.push_back(&limitations);
  std::string chartFailures;
  std::ostringstream body, contents;
  for (const study::Section* s : order) {
    body << s->markdown << "\n";
    for (const study::CsvFile& f : s->csv) study::writeText(c.path(f.name), f.text);
    for (const study::Chart& chart : s->charts) {
      if (o.plotScript.empty()) continue;  // charts switched off (--plot-script "")
      std::vector<std::string> inputs;
      for (const std::string& csv : chart.csv) inputs.push_back(c.path(csv));
      const std::string note =
          study::drawChart(o.plotScript, chart.kind, inputs, c.path(chart.png), chart.args);
      if (!note.empty()) chartFailures += "\n  " + note;
    }
    std::istringstream lines(s->markdown);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("## ", 0) == 0) contents << "- " << line.substr(3) << "\n";
  }
  // A chart that cannot be drawn is an error, not a gap in the report (the CSV files stay).
  if (!chartFailures.empty())
    throw std::runtime_error("folar reproduce: the report's charts failed:" + chartFailures);
  // Without charts, the report leaves their images out rather than pointing at missing files.
  std::string text = body.str();
  if (o.plotScript.empty())
    for (size_t at = text.find("!["); at != std::string::npos; at = text.find("![", at)) {
      const size_t close = text.find("](", at), end = text.find(')', close);
      const std::string src = text.substr(close + 2, end - close - 2);
      if (src.rfind("images/", 0) == 0) {
        at = end;
        continue;
      }
      text.erase(at, end - at + 1);
    }
  std::ostringstream report;
  report << "# FOLAR against the ray-march: the thesis's study\n\n"
         << "Made by `folar reproduce` in " << study::fmt(c.elapsed(), "%.0f") << " s with " << o.threads
         << " thread(s) (" << isaName(activeIsa()) << " kernels). Renders " << c.size << " x " << c.size
         << " of the thesis's groups 1-5 "
         << "(docs/method.md section 6); tables: raymap " << o.tables.raymap << "^2, LSM " << o.tables.lsm
         << "^2, ILSM " << o.tables.ilsm
         << "^3 unless a section says otherwise; converged reference: ray-march step " << o.convergedStep
         << ". Numbers are also in the CSV files beside this report; images (OpenEXR and PNG previews) in "
            "`images/`. "
         << "The same report with its images embedded: `report.html`.\n\nContents:\n\n"
         << contents.str() << "\n"
         << text;
  study::writeText(c.path("report.md"), report.str());
  study::writeText(c.path("report.html"),
                   study::markdownToHtml(report.str(), o.out, "FOLAR against the ray-march"));
  log << "wrote " << c.path("report.md") << " and report.html in " << study::fmt(c.elapsed(), "%.1f")
      << " s\n";
}

}  // namespace folar
