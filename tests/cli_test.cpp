// build/folar as a user runs it: good runs produce files, bad values exit non-zero with a message
// naming the flag and the allowed range, and leave no output file behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "image_io.h"
#include "scene.h"
#include "test_util.h"
#include "view.h"

namespace {

namespace fs = std::filesystem;

using folar::test::CommandResult;
CommandResult run(const std::string& args) {
  return folar::test::runCommand(std::string(FOLAR_EXE) + " " + args);
}

using folar::test::freshDir;

TEST(Cli, DensitySliceWritesExrAndPng) {
  const fs::path dir = freshDir("ok");
  const CommandResult r =
      run("density-slice --res 40 --out " + (dir / "d.exr").string() + " --png " + (dir / "d.png").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "d.exr"));
  EXPECT_TRUE(fs::exists(dir / "d.png"));
  EXPECT_NE(r.output.find("density slice 40x40"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

struct BadCase {
  const char* args;
  const char* mustMention;
};

TEST(Cli, BadValuesAreRefusedWithFlagAndRangeAndNoOutput) {
  const BadCase cases[] = {
      {"--res 0", "--res"},      {"--res 100000", "16384"},     {"--alpha nan", "[0, 100]"},
      {"--alpha -1", "--alpha"}, {"--s0 inf", "--s0"},          {"--intensity abc", "not a number"},
      {"--plane xw", "--plane"}, {"--threads -2", "--threads"}, {"--v0 1 2", "--v0"},
      {"--v0 1 nan 2", "--v0"},  {"--bogus 3", "bogus"},
  };
  for (const BadCase& c : cases) {
    const fs::path dir = freshDir("bad");
    const CommandResult r = run(std::string("density-slice ") + c.args + " --out " +
                                (dir / "d.exr").string() + " --png " + (dir / "d.png").string());
    EXPECT_NE(r.exitCode, 0) << c.args;
    EXPECT_NE(r.output.find(c.mustMention), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_TRUE(fs::is_empty(dir)) << c.args;
    fs::remove_all(dir);
  }
}

TEST(Cli, UnwritableOutputIsAnErrorNamingTheFile) {
  const CommandResult r = run("density-slice --res 8 --no-png --out /proc/folar-cannot-write/d.exr");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("/proc/folar-cannot-write"), std::string::npos) << r.output;
}

TEST(Cli, PrecomputeBuildsThenReusesAndLutInfoSummarises) {
  const fs::path dir = freshDir("pre");
  const std::string args =
      "precompute --out " + dir.string() + " --raymap-res 16 --lsm-res 12 --ilsm-res 12 --sigma 1";
  const CommandResult first = run(args);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  EXPECT_NE(first.output.find("built ray-mapped textures"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("g11.tau"), std::string::npos) << first.output;  // per-channel summary
  const CommandResult second = run(args);
  ASSERT_EQ(second.exitCode, 0) << second.output;
  EXPECT_NE(second.output.find("reusing ray-mapped textures"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("reusing integrated light scattering model"), std::string::npos)
      << second.output;
  std::string lsm;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("lsm-", 0) == 0) lsm = e.path().string();
  ASSERT_FALSE(lsm.empty());
  const CommandResult info = run("lut-info " + lsm);
  ASSERT_EQ(info.exitCode, 0) << info.output;
  EXPECT_NE(info.output.find("lsm.H = 10"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("sigma.requested = 1"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("non-finite 0"), std::string::npos) << info.output;
  fs::remove_all(dir);
}

TEST(Cli, PrecomputeRefusesBadValuesWithoutWritingTables) {
  const BadCase cases[] = {{"--sigma 0", "[0.01, 100]"},       {"--sigma 1 nan", "--sigma"},
                           {"--raymap-res 2", "--raymap-res"}, {"--ilsm-res 9999", "--ilsm-res"},
                           {"--alpha -3", "--alpha"},          {"--threads 1000", "--threads"}};
  for (const BadCase& c : cases) {
    const fs::path dir = freshDir("prebad");
    const CommandResult r = run("precompute --quiet --out " + (dir / "cache").string() + " " + c.args);
    EXPECT_NE(r.exitCode, 0) << c.args;
    EXPECT_NE(r.output.find(c.mustMention), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir / "cache")) << c.args;
    fs::remove_all(dir);
  }
  const CommandResult missing = run("lut-info /nonexistent/table.exr");
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.output.find("/nonexistent/table.exr"), std::string::npos) << missing.output;
}

// A tiny reproduce run writes every file of the report, and the report links only files that exist.
// Fields of one CSV line (the study's CSV files never quote).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Cli, ReproduceAtTinySizesWritesEveryFileOfTheReport) {
  const fs::path dir = freshDir("reproduce");
  const CommandResult r =
      run("reproduce --out " + (dir / "report").string() + " --tables-dir " + (dir / "tables").string() +
          " --scenes " + FOLAR_SCENES_DIR + " --size 12 --budget 1 --raymap-res 16 --lsm-res 12" +
          " --ilsm-res 12 --converged-step 0.005 --threads 2 --map-directions 6 --map-size 8" +
          " --timing-frames 2 --plot-script " + FOLAR_PLOT_SCRIPT);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path out = dir / "report";
  const char* csvFiles[] = {"sse.csv",           "beam.csv",          "timing.csv",
                            "timing_ratio.csv",  "thesis_timing.csv", "speed_accuracy.csv",
                            "failure_views.csv", "failure_laser.csv", "head_roll.csv",
                            "stereo.csv",        "table_raymap.csv",  "table_light.csv",
                            "table_scenes.csv",  "claims.csv",        "plus_targets.csv"};
  for (const char* f : csvFiles) EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const char* f :
       {"report.md", "report.html", "images/head-roll-strip.png", "images/stereo-group2-sigma1.png",
        "images/stereo-group3-sigma1-anaglyph.png", "images/fail-folar-view.png",
        "images/fail-raymarch-laser-converged.png", "images/group1-sigma1-heat-L.png",
        "images/group1-sigma1-folar-plus.png", "images/group1-sigma1-folar-plus.exr",
        "images/group3-sigma1-converged.png", "images/group2-sigma1-heat-L-plus-converged.png",
        "images/fail-folar-plus-view.png", "images/fail-folar-plus-laser-converged.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The charts need Debian's python3-matplotlib (.ci/setup installs it).
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0) {
    for (const char* png :
         {"speed_accuracy.png", "timing.png", "failure-folar.png", "failure-folar-thesis.png",
          "failure-folar-exact.png", "failure-folar-thesis-exact.png", "failure-raymarch.png",
          "failure-folar-plus.png", "failure-variants.png", "tables.png", "head_roll.png", "stereo.png"})
      EXPECT_TRUE(fs::exists(out / png)) << png << "\n" << r.output;
  }
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(FOLAR_SCENES_DIR)) {
    const std::string name = e.path().stem().string();
    if (name.rfind("group", 0) != 0) continue;
    ++scenes;
    for (const char* suffix : {"-folar.exr", "-raymarch.exr", "-folar.png", "-raymarch.png"})
      EXPECT_TRUE(fs::exists(out / "images" / (name + suffix))) << name << suffix;
  }
  EXPECT_EQ(scenes, 19);
  // Every CSV the report writes parses: a header, at least one row, every row as many fields as the header.
  int csvCount = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().extension() != ".csv") continue;
    ++csvCount;
    std::ifstream in(e.path());
    std::string header, line;
    ASSERT_TRUE(std::getline(in, header)) << e.path();
    const size_t fields = csvFields(header).size();
    EXPECT_GE(fields, 2u) << e.path();
    int rows = 0;
    for (int number = 2; std::getline(in, line); ++number, ++rows)
      EXPECT_EQ(csvFields(line).size(), fields) << e.path().filename() << " line " << number << ": " << line;
    EXPECT_GT(rows, 0) << e.path();
  }
  EXPECT_EQ(csvCount, int(std::size(csvFiles)));
  EXPECT_EQ(
      csvFields("method,scene,size,frames,median_ms,min_ms,max_ms,work_per_frame,ns_per_work,thesis_mean_ms,"
                "thesis_median_ms,thesis_min_ms,thesis_max_ms"),
      csvFields([&] {
        std::ifstream in(out / "timing.csv");
        std::string h;
        std::getline(in, h);
        return h;
      }()));
  const std::string report = readAll(out / "report.md");
  EXPECT_NE(report.find("## The thesis's claims against this reproduction"), std::string::npos);
  EXPECT_NE(report.find("| 24 | "), std::string::npos);  // every claim row
  EXPECT_NE(report.find("## Limitations"), std::string::npos);
  EXPECT_NE(report.find("## Tables sized to the scene"), std::string::npos);
  EXPECT_NE(report.find("| group1-sigma1 | FOLAR vs converged |"), std::string::npos);
  EXPECT_NE(report.find("| FOLAR | A | 64 | 2 |"), std::string::npos);  // median of 2 frames
  EXPECT_NE(report.find("### Head roll"), std::string::npos);
  EXPECT_NE(report.find("| 90 | "), std::string::npos);
  EXPECT_NE(report.find("| group3-sigma1 | particle (eye-facing) |"), std::string::npos);
  EXPECT_EQ(count(readAll(out / "head_roll.csv"), "\n"),
            1u + 7 * 3 * 3);  // header + rolls x methods x channels
  for (size_t at = report.find("](images/"); at != std::string::npos; at = report.find("](images/", at + 1)) {
    const std::string link = report.substr(at + 2, report.find(')', at) - at - 2);
    EXPECT_TRUE(fs::exists(out / link)) << link;
  }
  // report.html stands alone: every image embedded, nothing fetched from anywhere.
  const std::string html = readAll(out / "report.html");
  EXPECT_EQ(count(html, "<img "), count(report, "!["));
  EXPECT_EQ(count(html, "src=\""), count(html, "src=\"data:image/png;base64,"));
  for (const char* external : {"href=", "<script", "<link", "url(", "@import", "http://", "https://"})
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("<h2>The thesis's claims against this reproduction</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2>The plus variant against its targets</h2>"), std::string::npos);
  fs::remove_all(dir);
}

// The plus variant in the same tiny run: its own rows in the SSE table, the speed chart's data and
// the failure maps, and the plus variant's targets evaluated from those numbers (not asserted): each
// target's "met" follows its two numbers, the numbers are the SSE table's and the map's, and the
// verdict follows the targets.
TEST(Cli, ReproduceEvaluatesThePlusVariantsTargetsFromItsNumbers) {
  const fs::path dir = freshDir("reproduce_plus");
  const CommandResult r =
      run("reproduce --out " + (dir / "report").string() + " --tables-dir " + (dir / "tables").string() +
          " --scenes " + FOLAR_SCENES_DIR + " --size 16 --budget 1 --raymap-res 16 --lsm-res 12" +
          " --ilsm-res 12 --converged-step 0.005 --threads 2 --map-directions 8 --map-size 8" +
          " --timing-frames 1 --plot-script \"\"");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path out = dir / "report";
  const std::string report = readAll(out / "report.md");
  for (const char* g : {"group1-sigma1", "group2-sigma1", "group3-sigma1", "group1-sigma5"}) {
    EXPECT_NE(report.find(std::string("| ") + g + " | FOLAR plus vs converged |"), std::string::npos) << g;
    EXPECT_NE(report.find(std::string("| ") + g + " | FOLAR plus vs step 0.01 |"), std::string::npos) << g;
    EXPECT_NE(report.find(std::string("| ") + g + " | ![](images/" + g + "-folar.png) | ![](images/" + g +
                          "-folar-plus.png) | ![](images/" + g + "-converged.png) |"),
              std::string::npos)
        << g;
  }
  // sse.csv: the SSE of each pair and channel by scene.
  std::map<std::string, double> sse;  // "scene|pair|channel"
  {
    std::ifstream in(out / "sse.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const std::vector<std::string> f = csvFields(line);
      sse[f[0] + "|" + f[1] + "|" + f[2]] = f[3] == "undefined" ? NAN : std::stod(f[3]);
    }
  }
  // failure_views.csv: the view map's SSE(L) per method, for the median and 90th percentile.
  std::map<std::string, std::vector<double>> mapL;
  int plusRows = 0;
  {
    std::ifstream in(out / "failure_views.csv");
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> head = csvFields(line);
    const size_t method = std::find(head.begin(), head.end(), "method") - head.begin();
    const size_t sseL = std::find(head.begin(), head.end(), "sse_L") - head.begin();
    ASSERT_LT(sseL, head.size());
    while (std::getline(in, line)) {
      const std::vector<std::string> f = csvFields(line);
      plusRows += f[method] == "FOLAR plus";
      if (f[sseL] != "undefined") mapL[f[method]].push_back(std::stod(f[sseL]));
    }
  }
  EXPECT_EQ(plusRows, 8);
  auto quantile = [](std::vector<double> v, double p) {
    if (v.empty()) return double(NAN);
    std::sort(v.begin(), v.end());
    const double at = p * (v.size() - 1);
    const size_t i = size_t(at);
    return i + 1 < v.size() ? v[i] + (at - i) * (v[i + 1] - v[i]) : v.back();
  };
  // What each target must read, from the other files.
  const std::pair<std::string, std::pair<double, double>> expected[] = {
      {"Group 1 SSE(L)",
       {sse["group1-sigma1|FOLAR vs converged|G"], sse["group1-sigma1|FOLAR plus vs converged|G"]}},
      {"Group 1 SSE(ln L)",
       {sse["group1-sigma1|FOLAR vs converged|B"], sse["group1-sigma1|FOLAR plus vs converged|B"]}},
      {"Group 2 SSE(L)",
       {sse["group2-sigma1|FOLAR vs converged|G"], sse["group2-sigma1|FOLAR plus vs converged|G"]}},
      {"Group 2 SSE(ln L)",
       {sse["group2-sigma1|FOLAR vs converged|B"], sse["group2-sigma1|FOLAR plus vs converged|B"]}},
      {"Group 3 SSE(L)",
       {sse["group3-sigma1|FOLAR vs converged|G"], sse["group3-sigma1|FOLAR plus vs converged|G"]}},
      {"Group 3 SSE(ln L)",
       {sse["group3-sigma1|FOLAR vs converged|B"], sse["group3-sigma1|FOLAR plus vs converged|B"]}},
      {"failure map median SSE(L)", {quantile(mapL["FOLAR"], 0.5), quantile(mapL["FOLAR plus"], 0.5)}},
      {"failure map 90th-percentile SSE(L)",
       {quantile(mapL["FOLAR"], 0.9), quantile(mapL["FOLAR plus"], 0.9)}}};
  std::ifstream in(out / "plus_targets.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "target,thesis,plus,ratio,bound,met,reference_half_step,resolved");
  int rows = 0, met = 0;
  for (const auto& [measure, numbers] : expected) {
    ASSERT_TRUE(std::getline(in, line)) << measure;
    const std::vector<std::string> f = csvFields(line);
    ASSERT_EQ(f.size(), 8u) << line;
    EXPECT_EQ(f[0], measure);
    const double thesis = f[1] == "undefined" ? NAN : std::stod(f[1]),
                 plus = f[2] == "undefined" ? NAN : std::stod(f[2]);
    const double bound = std::stod(f[4]);
    EXPECT_EQ(bound, measure.rfind("Group 2", 0) == 0 ? 1.0 : 0.5) << measure;
    // The numbers are those of sse.csv (4 decimals there) and of the map's cases.
    for (const auto& [got, want] : {std::pair{thesis, numbers.first}, std::pair{plus, numbers.second}}) {
      EXPECT_EQ(std::isfinite(got), std::isfinite(want)) << measure;
      if (std::isfinite(want)) {
        EXPECT_NEAR(got, want, 6e-5 + 1e-5 * std::fabs(want)) << measure;
      }
    }
    const bool shouldMeet = std::isfinite(thesis) && std::isfinite(plus) && plus <= bound * thesis;
    EXPECT_EQ(f[5], shouldMeet ? "1" : "0") << line;
    // The groups' targets carry the reference's own error and whether it resolves the order.
    const bool group = measure.rfind("Group", 0) == 0;
    EXPECT_EQ(f[6] != "undefined", group) << line;
    if (group && std::isfinite(thesis) && std::isfinite(plus)) {
      const double e = std::stod(f[6]);
      const bool resolved = std::fabs(std::sqrt(plus) - std::sqrt(thesis)) > 2 * std::sqrt(e);
      EXPECT_EQ(f[7], resolved ? "resolved" : "not resolved") << line;
    }
    ++rows, met += shouldMeet;
  }
  EXPECT_EQ(rows, 8);
  EXPECT_FALSE(std::getline(in, line)) << line;
  const std::string verdict =
      std::string("**Verdict: the plus variant's targets are ") + (met == 8 ? "met" : "not met") +
      "** (criterion: all 8 targets met; measured: " + std::to_string(met) + " of 8 met";
  EXPECT_NE(report.find(verdict), std::string::npos)
      << report.substr(report.find("## The plus variant"), 3000);
  // The speed chart's own series: every thesis-variant table set also with the plus variant.
  const std::string speed = readAll(out / "speed_accuracy.csv");
  for (const std::string scene : {"group1-sigma1", "group2-sigma1", "group3-sigma1"}) {
    EXPECT_NE(speed.find("FOLAR,raymap 16," + scene + ",1,"), std::string::npos) << scene;
    EXPECT_NE(speed.find("FOLAR plus,raymap 16," + scene + ",1,"), std::string::npos) << scene;
    EXPECT_NE(speed.find("FOLAR plus,tables auto "), std::string::npos) << scene;
  }
  EXPECT_NE(report.find("### The plus variant beside the thesis variant"), std::string::npos);
  EXPECT_NE(report.find("| view directions | FOLAR plus | 8 | "), std::string::npos);
  fs::remove_all(dir);
}

// A scene file without a "tables" section gets tables sized to it, and `folar render` says which
// resolutions it chose and why; explicit numbers are said to come from the file.
TEST(Cli, RenderSaysWhichTableResolutionsItChose) {
  const fs::path dir = freshDir("auto_tables");
  const std::string base = R"({"camera": {"position": [0, 1.472, 0.910], "direction": [0, -0.851, -0.526],
    "up": [0, -0.526, -0.851], "width": 8, "height": 8}, "fog": {"sigma": 1.0},
    "laser": {"origin": [-0.310, -0.252, 0], "direction": [0, 0, 1]}, "particles": [{"center": [0, 0, 0], "size": 2.0}])";
  std::ofstream(dir / "auto.json") << base << "}";
  std::ofstream(dir / "fixed.json") << base
                                    << R"(, "tables": {"raymap_res": 16, "lsm_res": 12, "ilsm_res": 12}})";
  const std::string tables = " --tables-dir " + (dir / "tables").string();
  CommandResult r =
      run("render " + (dir / "auto.json").string() + " --out " + (dir / "a.exr").string() + tables);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // 8 px: the footprint (2 * 4 * sqrt(3) / sqrt(d^2 - 1), d = 1.73) caps the ray map at 8 texels per pixel.
  EXPECT_NE(
      r.output.find("tables: raymap 96^2, LSM 128^2, ILSM 128^3 (auto: largest particle 10 px on screen"),
      std::string::npos)
      << r.output;
  r = run("render " + (dir / "fixed.json").string() + " --out " + (dir / "f.exr").string() + tables);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("tables: raymap 16^2, LSM 12^2, ILSM 12^3 (from the scene file)"),
            std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

// A small stereo scene (Group 1's view) written for the CLI tests.
std::string writeStereoScene(const fs::path& dir, const std::string& stereo) {
  const std::string path = (dir / "stereo.json").string();
  std::ofstream(path) << R"({"camera": {"position": [0, 1.472, 0.910], "direction": [0, -0.851, -0.526],
    "up": [0, -0.526, -0.851], "width": 20, "height": 16}, "fog": {"sigma": 1.0},
    "laser": {"origin": [-0.310, -0.252, 0], "direction": [0, 0, 1]}, "particles": [{"center": [0, 0, 0], "size": 2.0}],
    "tables": {"raymap_res": 16, "lsm_res": 12, "ilsm_res": 12})" +
                             (stereo.empty() ? "" : ", \"stereo\": " + stereo) + "}";
  return path;
}

TEST(Cli, StereoRenderWritesSideBySideEyesAndAnaglyphForEveryMethod) {
  const fs::path dir = freshDir("stereo");
  const std::string scene = writeStereoScene(dir, R"({"ipd": 0.064})");
  for (const char* method : {"folar", "raymarch", "particle"}) {
    const std::string m = method;
    const CommandResult r =
        run("render " + scene + " --method " + m + " --out " + (dir / (m + ".exr")).string() + " --png " +
            (dir / (m + ".png")).string() + " --eyes-out " + (dir / m).string() + " --anaglyph " +
            (dir / (m + "-anaglyph.png")).string() + " --tables-dir " + (dir / "tables").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("two eyes of 20x16"), std::string::npos) << r.output;
    const folar::ImageF pair = folar::readExr((dir / (m + ".exr")).string());
    const folar::ImageF left = folar::readExr((dir / (m + "-left.exr")).string());
    const folar::ImageF right = folar::readExr((dir / (m + "-right.exr")).string());
    ASSERT_EQ(pair.width, 40);
    ASSERT_EQ(left.width, 20);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 20; ++x) {
        ASSERT_EQ(pair.at(1, x, y), left.at(1, x, y));
        ASSERT_EQ(pair.at(1, 20 + x, y), right.at(1, x, y));
      }
    for (const char* f : {".png", "-left.png", "-right.png", "-anaglyph.png"})
      EXPECT_TRUE(fs::exists(dir / (m + f))) << m << f;
  }
  fs::remove_all(dir);
}

TEST(Cli, StereoOutputsWithoutAStereoSceneAreRefusedAndWriteNothing) {
  const fs::path dir = freshDir("stereo_refused");
  const std::string scene = writeStereoScene(dir, "");
  for (const std::string& flag :
       {" --anaglyph " + (dir / "a.png").string(), " --eyes-out " + (dir / "eyes").string()}) {
    const CommandResult r = run("render " + scene + " --out " + (dir / "out.exr").string() + flag +
                                " --tables-dir " + (dir / "tables").string());
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("no \"stereo\" section"), std::string::npos) << r.output;
  }
  const CommandResult m = run("render " + scene + " --method particles --out " + (dir / "out.exr").string());
  EXPECT_NE(m.exitCode, 0);
  EXPECT_NE(m.output.find("particle"), std::string::npos) << m.output;
  EXPECT_FALSE(fs::exists(dir / "out.exr"));
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  EXPECT_FALSE(fs::exists(dir / "eyes-left.exr"));
  EXPECT_FALSE(fs::exists(dir / "tables"));
  fs::remove_all(dir);
}

// A small scene of the shipped Group 1 at 24^2 with tiny tables, written into dir.
std::string tinyScene(const fs::path& dir) {
  std::ifstream in(std::string(FOLAR_SCENES_DIR) + "/group1-sigma1.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (const std::string key : {"\"width\": 512", "\"height\": 512"})
    s.replace(s.find(key), key.size(), key.substr(0, key.size() - 3) + "24");
  s.replace(s.rfind('}'), 1, ", \"tables\": {\"raymap_res\": 16, \"lsm_res\": 12, \"ilsm_res\": 12}}");
  const std::string path = (dir / "scene.json").string();
  std::ofstream(path) << s;
  return path;
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// No output may be an input or another output (by identity: a hard link counts), and each is
// refused before any work (no tables built, nothing written); the input keeps its bytes.
TEST(Cli, OutputsThatAreInputsOrEachOtherAreRefusedBeforeAnyWork) {
  const fs::path dir = freshDir("clobber");
  const std::string scene = tinyScene(dir), before = bytesOf(scene);
  fs::create_hard_link(scene, dir / "link.exr");
  const std::string tables = " --tables-dir " + (dir / "tables").string();
  const struct {
    std::string args, mention;
  } cases[] = {
      {"render " + scene + " --out " + scene + tables, "--out"},
      {"render " + scene + " --out " + (dir / "link.exr").string() + tables, "is the input"},
      {"render " + scene + " --out " + (dir / "a.exr").string() + " --png " + (dir / "a.exr").string() +
           tables,
       "--png"},
      {"render " + scene + " --out " + (dir / "a.png").string() + tables, "ending in .exr"},
      {"render " + scene + " --out ''" + tables, "empty"},
      {"render " + scene + " --out " + (dir / "a.exr").string() + " --png " + (dir / "." / "a.exr").string() +
           tables,
       "--png"},
  };
  for (const auto& c : cases) {
    const CommandResult r = run(c.args);
    EXPECT_NE(r.exitCode, 0) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.mention), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir / "tables")) << c.args;
    EXPECT_FALSE(fs::exists(dir / "a.exr")) << c.args;
    EXPECT_EQ(bytesOf(scene), before) << c.args;
  }
  // compare: --diff may not be either image; a file error exits 4 and leaves A as it was.
  const std::string a = (dir / "A.exr").string();
  ASSERT_EQ(run("render " + scene + " --out " + a + tables).exitCode, 0);
  const std::string imageBefore = bytesOf(a);
  for (const std::string& args :
       {"compare " + a + " " + a + " --diff " + a, "compare " + a + " " + a + " --heatmap " + a,
        "compare " + a + " " + a + " --diff " + (dir / "d.exr").string() + " --heatmap " +
            (dir / "d.exr").string()}) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exitCode, 4) << args << "\n" << r.output;
    EXPECT_EQ(bytesOf(a), imageBefore) << args;
    EXPECT_FALSE(fs::exists(dir / "d.exr")) << args;
  }
  fs::remove_all(dir);
}

// A render's files are all or nothing: when a write fails (here the file size limit, ulimit -f,
// with SIGXFSZ ignored so that the write returns an error), none of them is left, nor a temporary.
TEST(Cli, AFailedWriteLeavesNoneOfTheRendersFiles) {
  const fs::path dir = freshDir("allornothing");
  const std::string scene = tinyScene(dir);
  const std::string tables = " --tables-dir " + (dir / "tables").string();
  ASSERT_EQ(run("precompute --quiet --out " + (dir / "tables").string() +
                " --raymap-res 16 --lsm-res 12 --ilsm-res 12 --sigma 1")
                .exitCode,
            0);
  const std::string render = std::string(FOLAR_EXE) + " render " + scene + " --out " +
                             (dir / "o.exr").string() + " --png " + (dir / "o.png").string() + tables;
  const CommandResult r = folar::test::runCommand("bash -c \"trap '' XFSZ; ulimit -f 2; " + render + "\"");
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("o.exr"), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "scene.json" || name == "tables") << name << " was left behind";
  }
  fs::remove_all(dir);
}

// 20,000 full-view particles at 8192^2 (about 1.3e12 fragments: weeks at today's speed) are
// refused by the work limit before any table is built, and --work-limit 0 would allow them.
TEST(Cli, AnEnormousRenderIsRefusedBeforeAnyWork) {
  const fs::path dir = freshDir("enormous");
  std::string particles;
  for (int i = 0; i < 20000; ++i)
    particles += std::string(i ? "," : "") + "{\"center\": [0, 0, 0], \"size\": 2}";
  const std::string scene = (dir / "huge.json").string();
  std::ofstream(scene) << R"({"camera": {"position": [0, 1.472, 0.910], "direction": [0, -0.851, -0.526],
    "up": [0, -0.526, -0.851], "width": 8192, "height": 8192}, "fog": {"sigma": 1.0},
    "laser": {"origin": [-0.310, -0.252, 0], "direction": [0, 0, 1]}, "particles": [)" +
                              particles + "]}";
  for (const char* method : {"folar", "particle", "raymarch"}) {
    const CommandResult r = run("render " + scene + " --method " + method + " --out " +
                                (dir / "o.exr").string() + " --tables-dir " + (dir / "tables").string());
    EXPECT_NE(r.exitCode, 0) << method;
    EXPECT_NE(r.output.find("work limit"), std::string::npos) << method << "\n" << r.output;
    EXPECT_NE(r.output.find("--work-limit"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "tables")) << method;
    EXPECT_FALSE(fs::exists(dir / "o.exr")) << method;
  }
  fs::remove_all(dir);
}

// tests/golden is what `folar golden --no-tables` writes: every file byte for byte (the images'
// headers hold no version, time or instruction set), and the manifest's file list and tiers (its
// generator line names the commit and the set).
TEST(Cli, TheGoldenCommandReproducesTheGoldenSetBitForBit) {
  const fs::path dir = freshDir("golden_set");
  const CommandResult r = run("golden --out " + (dir / "set").string() + " --no-tables --threads 2 -q");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  int files = 0;
  for (const auto& e : fs::directory_iterator(FOLAR_GOLDEN_DIR)) {
    const std::string name = e.path().filename().string();
    if (name == "HISTORY.md") continue;
    ASSERT_TRUE(fs::exists(dir / "set" / name))
        << name << " is in tests/golden but the command did not write it";
    if (name == "manifest.json") {
      auto strip = [](std::string text) {  // drop the generator and instruction-set lines
        std::string out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
          if (line.find("\"generator\"") == std::string::npos && line.find("\"isa\"") == std::string::npos)
            out += line + "\n";
        return out;
      };
      EXPECT_EQ(strip(bytesOf(e.path().string())), strip(bytesOf((dir / "set" / name).string())));
    } else {
      EXPECT_EQ(bytesOf(e.path().string()), bytesOf((dir / "set" / name).string())) << name << " differs";
    }
    ++files;
  }
  int written = 0;
  for (const auto& e : fs::directory_iterator(dir / "set")) written += e.is_regular_file();
  EXPECT_EQ(written, files) << "the command wrote files tests/golden does not hold";
  EXPECT_GE(files, 18);
  fs::remove_all(dir);
}

// A porter's whole check, from a folder outside the repository: make a golden set (with its
// tables), render one of its scenes with the port (here folar itself), pass compare --manifest at
// the exact tier; a changed image fails it, naming the image.
TEST(Cli, AFreshGoldenSetChecksARenderOfItsSceneFromAnyFolder) {
  const fs::path dir = freshDir("porter");
  const std::string in = "cd " + dir.string() + " && " + FOLAR_EXE + " ";
  CommandResult r = folar::test::runCommand(in + "golden --out set --size 24 --tables-res 16 --threads 2 -q");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_TRUE(fs::exists(dir / "set" / "tables"));
  r = folar::test::runCommand(
      in + "render set/group2-sigma1-24.json --out port/group2-sigma1-24.exr --tables-dir set/tables -q");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = folar::test::runCommand(in +
                              "compare --manifest set/manifest.json --tier exact port/group2-sigma1-24.exr");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  // The same check fails for another scene's image under this name.
  r = folar::test::runCommand(
      in + "render set/group3-sigma1-24.json --out other/group2-sigma1-24.exr --tables-dir set/tables -q");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = folar::test::runCommand(
      in + "compare --manifest set/manifest.json --tier exact other/group2-sigma1-24.exr --json");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("\"result\": \"FAILURE\""), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// A render's header says what made it: the scene file's text, the table files, and camera matrices
// that map a world point to the NDC the rasterizer projects it to (Imath's row-vector m44f).
TEST(Cli, ARenderCarriesItsSceneTablesAndCameraMatrices) {
  const fs::path dir = freshDir("metadata");
  const std::string scene = tinyScene(dir), out = (dir / "o.exr").string();
  ASSERT_EQ(run("render " + scene + " --out " + out + " --tables-dir " + (dir / "tables").string() + " -q")
                .exitCode,
            0);
  folar::Attributes attrs;
  folar::readExr(out, &attrs);
  auto text = [&](const char* name) {
    const folar::AttributeValue* v = folar::findAttribute(attrs, name);
    return v ? folar::attributeText(*v) : std::string();
  };
  EXPECT_EQ(text("folar.sceneJson"), bytesOf(scene));
  EXPECT_NE(text("folar.tables").find("raymap-"), std::string::npos);
  EXPECT_FALSE(text("folar.version").empty());
  EXPECT_FALSE(text("folar.isa").empty());
  const folar::AttributeValue* m = folar::findAttribute(attrs, "worldToNDC");
  ASSERT_TRUE(m && std::holds_alternative<folar::Matrix44f>(*m));
  const folar::Matrix44f& M = std::get<folar::Matrix44f>(*m);
  const folar::Scene s = folar::loadScene(scene);
  const folar::Projection proj = folar::makeProjection(s);
  for (const folar::Vec3d p :
       {folar::Vec3d{0, 0, 0}, folar::Vec3d{0.3, -0.2, 0.1}, folar::Vec3d{-0.5, 0.4, 0.2}}) {
    double h[4];
    for (int c = 0; c < 4; ++c) h[c] = p.x * M[c] + p.y * M[4 + c] + p.z * M[8 + c] + M[12 + c];
    const folar::ClipVertex clip = proj.toClip(p);
    EXPECT_NEAR(h[0] / h[3], clip.x / clip.w, 1e-5);
    EXPECT_NEAR(h[1] / h[3], clip.y / clip.w, 1e-5);
    EXPECT_NEAR(h[3], clip.w, 1e-5);
  }
  fs::remove_all(dir);
}

TEST(Cli, NoSubcommandIsAnError) {
  const CommandResult r = run("");
  EXPECT_NE(r.exitCode, 0);
}

}  // namespace
