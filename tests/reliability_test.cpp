// build/folar's outputs can be trusted as a careful user tries them: a header describes the scene
// rendered, a render's files can be checked to be one render's, no output overwrites an input,
// the work limit counts the tables, long names, Ctrl-C, full disks and bad folders are handled
// and named, bytes from files are escaped, a missing table is built once (docs/reliability.md).
#include <gtest/gtest.h>
#include <png.h>
#include <sys/file.h>
#include <sys/resource.h>

#include <cstring>
#include <map>
#include <set>

#include "cli_harness.h"
#include "image_io.h"
#include "image_preview.h"
#include "output_files.h"
#include "scene.h"
#include "tables.h"

namespace folar {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::readBytes;
using test::runFolar;
using test::writeBytes;

std::string headerText(const std::string& exr, const char* name) {
  const ExrHeader h = readExrHeader(exr);
  const AttributeValue* v = findAttribute(h.attributes, name);
  return v ? attributeText(*v) : std::string();
}

bool hasAttribute(const std::string& exr, const char* name) {
  return findAttribute(readExrHeader(exr).attributes, name) != nullptr;
}

// The header records the text that was parsed and rendered, even when the file changes during
// the render: here the render is stopped (FOLAR_TEST_STOP_AT=1, its first file step, after the
// scene is read and before any table or pixel) and the scene file replaced by another scene.
TEST(SceneText, TheHeaderHoldsTheTextRenderedNotTheFileAfterwards) {
  const fs::path dir = test::freshDir("scenetext");
  const std::string first = test::groupOneScene(24, 1.0), second = test::groupOneScene(12, 3.0);
  writeBytes(dir / "s.json", first);
  const pid_t pid = test::spawn(test::folarExe(),
                                {"render", (dir / "s.json").string(), "--out", (dir / "o.exr").string(),
                                 "--tables-dir", (dir / "tables").string()},
                                {"FOLAR_TEST_STOP_AT=1"}, (dir / "log").string());
  const test::Ended stopped = test::waitFor(pid, 60, true);
  ASSERT_TRUE(stopped.stopped) << readBytes(dir / "log");
  writeBytes(dir / "s.json", second);
  ::kill(pid, SIGCONT);
  const test::Ended ended = test::waitFor(pid, 120);
  ASSERT_TRUE(ended.exited && ended.code == 0) << readBytes(dir / "log");
  EXPECT_EQ(headerText((dir / "o.exr").string(), "folar.sceneJson"), first);
  EXPECT_EQ(readExrHeader((dir / "o.exr").string()).width, 24);
  fs::remove_all(dir);
}

// A scene file over 64 MiB is refused before any work; one over the 1 MiB a header holds (here
// valid JSON padded with 2 MiB of spaces) is rendered and its text left out of the header, which
// says how long it was.
TEST(SceneText, AHugeSceneIsRefusedAndALargeOneIsLeftOutOfTheHeader) {
  const fs::path dir = test::freshDir("scenesize");
  const std::string scene = test::groupOneScene(8, 1.0);
  writeBytes(dir / "huge.json", scene + std::string((size_t(64) << 20) + 1, ' '));
  CommandResult r = runFolar({"render", (dir / "huge.json").string(), "--out", (dir / "h.exr").string(),
                              "--tables-dir", (dir / "tables").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("huge.json: the scene file is larger than 64 MiB"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "h.exr"));
  EXPECT_FALSE(fs::exists(dir / "tables"));
  const std::string padded = scene + std::string(size_t(2) << 20, ' ');
  writeBytes(dir / "large.json", padded);
  r = runFolar({"render", (dir / "large.json").string(), "--out", (dir / "l.exr").string(), "--tables-dir",
                (dir / "tables").string(), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string out = (dir / "l.exr").string();
  EXPECT_FALSE(hasAttribute(out, "folar.sceneJson"));
  EXPECT_NE(headerText(out, "folar.sceneJsonOmitted").find(std::to_string(padded.size()) + " bytes"),
            std::string::npos);
  EXPECT_LT(fs::file_size(out), size_t(1) << 20);
  EXPECT_EQ(headerText(out, "folar.sceneSha256").size(), 64u);
  fs::remove_all(dir);
}

// Every file of one render carries the same render id; a different scene gives a different id,
// the same scene rendered again the same id (and the same PNG bytes); `folar compare --preview`
// refuses an image with another render's PNG, naming both.
TEST(RenderId, EveryFileOfARenderCarriesOneIdAndAMixedPairIsRefused) {
  const fs::path dir = test::freshDir("renderid");
  const std::string stereo = R"(, "stereo": {"ipd": 0.064})";
  writeBytes(dir / "a.json", test::groupOneScene(16, 1.0, 16, 12, 12, stereo));
  writeBytes(dir / "b.json", test::groupOneScene(16, 2.0, 16, 12, 12, stereo));
  auto render = [&](const std::string& scene, const std::string& name) {
    const std::string p = (dir / name).string();
    const CommandResult r =
        runFolar({"render", (dir / scene).string(), "--out", p + ".exr", "--png", p + ".png", "--eyes-out", p,
                  "--anaglyph", p + "-anaglyph.png", "--tables-dir", (dir / "tables").string(), "-q"});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return std::vector<std::string>{p + ".exr",       p + ".png",       p + "-left.exr",    p + "-left.png",
                                    p + "-right.exr", p + "-right.png", p + "-anaglyph.png"};
  };
  const std::vector<std::string> a = render("a.json", "a"), again = render("a.json", "again"),
                                 b = render("b.json", "b");
  const std::string id = renderIdOf(a[0]);
  EXPECT_EQ(id.size(), 32u);
  for (const std::string& f : a) EXPECT_EQ(renderIdOf(f), id) << f;
  EXPECT_EQ(renderIdOf(again[0]), id);
  EXPECT_EQ(readBytes(again[1]), readBytes(a[1]));
  EXPECT_NE(renderIdOf(b[0]), id);
  EXPECT_NO_THROW(requireOneRender(a));
  EXPECT_THROW(requireOneRender({a[0], b[1]}), InputError);
  CommandResult r = runFolar({"compare", a[0], a[0], "--preview", a[1], "-q"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  r = runFolar({"compare", a[0], a[0], "--preview", b[1], "-q"});
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("are not one render"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(b[1]), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// The RGB pixels of a PNG file.
std::vector<unsigned char> pngPixels(const std::string& path, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return {};
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) return {};
  width = int(image.width), height = int(image.height);
  return rgb;
}

// Six processes rendering six scenes to the same --out and --png at once end, round after round,
// with a pair of one render: the ids agree and the PNG is the preview of the OpenEXR's pixels.
TEST(RenderId, ConcurrentRendersToTheSameOutputsLeaveOneRendersPair) {
  const fs::path dir = test::freshDir("concurrent_outputs");
  const int kWriters = 6, kRounds = 3;
  for (int i = 0; i < kWriters; ++i)
    writeBytes(dir / ("s" + std::to_string(i) + ".json"), test::groupOneScene(24, 0.5 + i));
  // The tables first, so that the renders race over their outputs only.
  for (int i = 0; i < kWriters; ++i)
    ASSERT_EQ(runFolar({"render", (dir / ("s" + std::to_string(i) + ".json")).string(), "--out",
                        (dir / "warm.exr").string(), "--tables-dir", (dir / "tables").string(), "-q"})
                  .exitCode,
              0);
  const std::string exr = (dir / "o.exr").string(), png = (dir / "o.png").string();
  for (int round = 0; round < kRounds; ++round) {
    std::vector<pid_t> pids;
    for (int i = 0; i < kWriters; ++i)
      pids.push_back(test::spawn(test::folarExe(),
                                 {"render", (dir / ("s" + std::to_string(i) + ".json")).string(), "--out",
                                  exr, "--png", png, "--tables-dir", (dir / "tables").string(), "-q"},
                                 {}, (dir / ("log" + std::to_string(i))).string()));
    for (int i = 0; i < kWriters; ++i) {
      const test::Ended e = test::waitFor(pids[i], 120);
      EXPECT_TRUE(e.exited && e.code == 0) << readBytes(dir / ("log" + std::to_string(i)));
    }
    EXPECT_NO_THROW(requireOneRender({exr, png})) << "round " << round;
    int w = 0, h = 0;
    const std::vector<unsigned char> shown = pngPixels(png, w, h);
    EXPECT_EQ(shown, previewRgb(readExr(exr), false)) << "round " << round << ": the PNG is not this image's";
  }
  fs::remove_all(dir);
}

// No output may be a table the render reads (it would be replaced by the image while being
// read), whether the table is in the cache or about to be built, nor the table folder; refused
// before any work, by folar render and folar-gl, the tables keeping their bytes.
TEST(Inputs, AnOutputThatIsATableTheRenderReadsIsRefusedBeforeAnyWork) {
  const fs::path dir = test::freshDir("table_outputs");
  writeBytes(dir / "s.json", test::groupOneScene(8, 1.0));
  const std::string cache = (dir / "cache").string(), fresh = (dir / "fresh").string();
  ASSERT_EQ(runFolar({"render", (dir / "s.json").string(), "--out", (dir / "o.exr").string(), "--tables-dir",
                      cache, "-q"})
                .exitCode,
            0);
  const TableRequest request = tableRequestFor(loadScene((dir / "s.json").string()), 1);
  for (const std::string& table : tableFiles(cache, request)) {
    ASSERT_TRUE(fs::exists(table)) << table;
    const std::string before = readBytes(table);
    for (const std::string& exe : {test::folarExe(), test::folarGlExe()}) {
      const CommandResult r = test::runCommand("'" + exe + "' render '" + (dir / "s.json").string() +
                                               "' --out '" + table + "' --tables-dir '" + cache + "'");
      EXPECT_NE(r.exitCode, 0) << exe << " " << table;
      EXPECT_NE(r.output.find("is the input " + table), std::string::npos) << r.output;
      EXPECT_EQ(readBytes(table), before) << exe << " replaced " << table;
    }
  }
  // A table not built yet: refused too, and nothing is built.
  for (const std::string& table : tableFiles(fresh, request)) {
    const CommandResult r = runFolar({"render", (dir / "s.json").string(), "--out", table, "--png",
                                      (dir / "p.png").string(), "--tables-dir", fresh});
    EXPECT_NE(r.exitCode, 0) << table;
    EXPECT_NE(r.output.find("is the input"), std::string::npos) << r.output;
  }
  // The table folder itself, named as the output before it exists.
  const CommandResult r = runFolar({"render", (dir / "s.json").string(), "--out", (dir / "t.exr").string(),
                                    "--tables-dir", (dir / "t.exr").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("is the input"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_FALSE(fs::exists(dir / "p.png"));
  EXPECT_FALSE(fs::exists(dir / "t.exr"));
  fs::remove_all(dir);
}

// A 1 x 1 render whose scene asks for tables 4096 / 2048 / 512 (a minute and gigabytes to
// build) is refused by a work limit far below their estimate before any is built, naming each
// table; with the tables in the cache, only the frame counts.
TEST(WorkLimit, CountsTheTablesARenderMustBuildAndOnlyThose) {
  const fs::path dir = test::freshDir("worklimit");
  writeBytes(dir / "big.json", test::groupOneScene(1, 1.0, 4096, 2048, 512));
  writeBytes(dir / "small.json", test::groupOneScene(1, 1.0));
  // timeout: a build that ignored the limit would take over a minute.
  CommandResult r = test::runCommand(
      "timeout 60 " +
      test::folarCommand({"render", (dir / "big.json").string(), "--out", (dir / "o.exr").string(),
                          "--tables-dir", (dir / "tables").string(), "--work-limit", "1000000"}));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  for (const char* what :
       {"raymap 4096^2", "LSM 2048^2", "ILSM 512^3", "work limit of 1000000", "--work-limit"})
    EXPECT_NE(r.output.find(what), std::string::npos) << what << "\n" << r.output;
  EXPECT_TRUE(test::folderContents(dir / "tables").empty());
  EXPECT_FALSE(fs::exists(dir / "o.exr"));
  // The small tables' estimate (about 2e5) is refused under 5e4 and allowed under 1e7; once
  // cached, a limit of 10 lets the one-pixel frame through.
  const std::vector<std::string> small = {"render",       (dir / "small.json").string(),
                                          "--out",        (dir / "o.exr").string(),
                                          "--tables-dir", (dir / "tables").string()};
  auto withLimit = [&](const char* limit) {
    std::vector<std::string> args = small;
    args.insert(args.end(), {"--work-limit", limit});
    return runFolar(args);
  };
  r = withLimit("50000");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("raymap 16^2"), std::string::npos) << r.output;
  r = withLimit("10000000");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  r = withLimit("10");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  fs::remove_all(dir);
}

// An output name of 250 bytes (legal: the limit is 255) is written; its temporary, which would
// be 263 bytes as .NAME.tmp.PID, takes a shorter form. A 256-byte name is refused before any
// work, the message naming the flag and the limit.
TEST(Names, ALongLegalOutputNameIsWrittenAndAnIllegalOneRefusedBeforeWork) {
  const fs::path dir = test::freshDir("longname");
  writeBytes(dir / "s.json", test::groupOneScene(8, 1.0));
  const std::string legal = (dir / (std::string(246, 'a') + ".exr")).string();
  const std::string legalPng = (dir / (std::string(246, 'b') + ".png")).string();
  CommandResult r = runFolar({"render", (dir / "s.json").string(), "--out", legal, "--png", legalPng,
                              "--tables-dir", (dir / "tables").string(), "-q"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(legal));
  EXPECT_TRUE(fs::exists(legalPng));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  const std::string illegal = (dir / (std::string(252, 'c') + ".exr")).string();
  r = runFolar(
      {"render", (dir / "s.json").string(), "--out", illegal, "--tables-dir", (dir / "fresh").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--out " + illegal + ": the file name is 256 bytes, more than the 255"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "fresh"));
  fs::remove_all(dir);
}

// Ctrl-C while folar reproduce runs its chart script: folar stops the script and ends by SIGINT
// (exit status 130 in a shell) within seconds, blaming nothing; the log it wrote to a file holds
// its lines. The script here writes its pid and sleeps a minute.
TEST(Interrupt, CtrlCDuringTheChartsStopsTheScriptAndFolar) {
  const fs::path dir = test::freshDir("interrupt");
  writeBytes(dir / "slow_plot.py",
             "import os, time\n"
             "open(os.environ['CHART_PID_FILE'], 'w').write(str(os.getpid()))\n"
             "time.sleep(60)\n");
  const fs::path marker = dir / "chart-pid";
  const pid_t pid = test::spawn(test::folarExe(),
                                {"reproduce",
                                 "--out",
                                 (dir / "report").string(),
                                 "--tables-dir",
                                 (dir / "tables").string(),
                                 "--scenes",
                                 FOLAR_SCENES_DIR,
                                 "--size",
                                 "8",
                                 "--budget",
                                 "0",
                                 "--raymap-res",
                                 "16",
                                 "--lsm-res",
                                 "12",
                                 "--ilsm-res",
                                 "12",
                                 "--converged-step",
                                 "0.01",
                                 "--threads",
                                 "2",
                                 "--map-directions",
                                 "0",
                                 "--map-size",
                                 "4",
                                 "--timing-frames",
                                 "1",
                                 "--plot-script",
                                 (dir / "slow_plot.py").string()},
                                {"CHART_PID_FILE=" + marker.string()}, (dir / "log").string());
  ASSERT_TRUE(test::waitForFile(marker, 300)) << readBytes(dir / "log");
  test::waitFor(pid, 0.2);  // the script has written its pid: give it a moment to be sleeping
  const pid_t chart = static_cast<pid_t>(std::stol(readBytes(marker)));
  const auto start = std::chrono::steady_clock::now();
  ::kill(pid, SIGINT);
  const test::Ended ended = test::waitFor(pid, 10);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (ended.timedOut) ::kill(pid, SIGKILL), test::waitFor(pid, 5);
  ASSERT_TRUE(ended.signalled || ended.exited) << "still running 10 s after SIGINT";
  EXPECT_TRUE((ended.signalled && ended.code == SIGINT) || (ended.exited && ended.code == 130))
      << ended.signalled << " " << ended.code;
  EXPECT_LT(seconds, 5.0);
  EXPECT_TRUE(::kill(chart, 0) != 0 && errno == ESRCH) << "the chart script still runs";
  if (::kill(chart, 0) == 0) ::kill(chart, SIGKILL);
  const std::string log = readBytes(dir / "log");
  EXPECT_NE(log.find("built ray-mapped textures"), std::string::npos) << "the log lost its lines:\n" << log;
  EXPECT_EQ(log.find("matplotlib"), std::string::npos) << log;
  EXPECT_EQ(log.find("chart was not drawn"), std::string::npos) << log;
  fs::remove_all(dir);
}

// A write that fails for lack of room names the system's reason, also when it fails in the
// middle of the PNG's data (a full disk said "Write Error" there): here a 128^2 PNG of noise
// (about 50 KB) under a file size limit of 1 KB (RLIMIT_FSIZE, SIGXFSZ ignored so that the write
// returns EFBIG, as a full disk returns ENOSPC), in a child process; nothing is left behind.
TEST(Messages, APngWriteFailingMidwayNamesTheSystemsReason) {
  const fs::path dir = test::freshDir("pngfull");
  const std::string png = (dir / "noise.png").string();
  int pipeFds[2];
  ASSERT_EQ(::pipe(pipeFds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1024, 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    std::vector<unsigned char> pixels(size_t(3) * 128 * 128);
    test::Random random(7);
    for (unsigned char& p : pixels) p = static_cast<unsigned char>(random.bits());
    std::string message = "written";
    try {
      writePng(png, 128, 128, 3, pixels);
    } catch (const std::exception& e) {
      message = e.what();
    }
    [[maybe_unused]] const ssize_t n = ::write(pipeFds[1], message.data(), message.size());
    ::_exit(0);
  }
  ::close(pipeFds[1]);
  std::string message;
  char buf[512];
  for (ssize_t n; (n = ::read(pipeFds[0], buf, sizeof buf)) > 0;) message.append(buf, size_t(n));
  ::close(pipeFds[0]);
  test::waitFor(pid, 30);
  EXPECT_EQ(message, png + ": cannot write PNG: File too large");
  EXPECT_TRUE(test::folderContents(dir).empty()) << test::folderContents(dir).front().first;
  fs::remove_all(dir);
}

// A table folder that cannot be one is refused naming the flag or the variable it came from and
// the reason, never as a raw "filesystem error"; with none of FOLAR_CACHE_DIR, XDG_CACHE_HOME
// and HOME set there is no default folder (not one in /tmp shared with other users).
TEST(Messages, BadTableFoldersAreRefusedNamingTheFlagOrVariable) {
  const fs::path dir = test::freshDir("badfolders");
  writeBytes(dir / "s.json", test::groupOneScene(8, 1.0));
  writeBytes(dir / "file", "x");
  fs::create_symlink(dir / "loop", dir / "loop");
  fs::create_symlink(dir / "loop.exr", dir / "loop.exr");
  const std::string scene = (dir / "s.json").string(), out = (dir / "o.exr").string();
  const std::string file = (dir / "file").string(), loop = (dir / "loop").string();
  const struct {
    std::vector<std::string> args;
    std::string environment;
    std::vector<std::string> mentions;
  } cases[] = {
      {{"render", scene, "--out", out, "--tables-dir", file}, "", {"--tables-dir " + file, "is a file"}},
      {{"render", scene, "--out", out, "--tables-dir", file + "/sub"}, "", {"--tables-dir " + file + "/sub"}},
      {{"render", scene, "--out", out, "--tables-dir", ""}, "", {"--tables-dir", "empty"}},
      {{"render", scene, "--out", out, "--tables-dir", loop},
       "",
       {"--tables-dir " + loop, "Too many levels of symbolic links"}},
      {{"render", scene, "--out", out}, "FOLAR_CACHE_DIR=" + file, {"$FOLAR_CACHE_DIR", "is a file"}},
      {{"precompute", "--out", file, "--raymap-res", "16", "--lsm-res", "12", "--ilsm-res", "12", "--sigma",
        "1"},
       "",
       {"--out " + file, "is a file"}},
      {{"render", scene, "--out", out},
       "-u FOLAR_CACHE_DIR -u XDG_CACHE_HOME -u HOME",
       {"FOLAR_CACHE_DIR", "XDG_CACHE_HOME", "HOME", "--tables-dir DIR"}},
      {{"render", scene, "--out", loop + ".exr"}, "", {"--out " + loop + ".exr", "symbolic link loop"}},
      {{"render", loop, "--out", out},
       "",
       {loop + ": cannot read the scene file: Too many levels of symbolic links"}},
  };
  for (const auto& c : cases) {
    const CommandResult r = runFolar(c.args, c.environment);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    for (const std::string& m : c.mentions)
      EXPECT_NE(r.output.find(m), std::string::npos) << m << "\n" << r.output;
    EXPECT_EQ(r.output.find("filesystem error"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove_all(dir);
}

// A scene's 8 MB string value is quoted cut, not whole, in the refusal.
TEST(Messages, AHugeStringValueIsCutInTheRefusal) {
  const fs::path dir = test::freshDir("hugevalue");
  const std::string value(8 << 20, 'x');
  writeBytes(dir / "s.json", test::groupOneScene(8, 1.0, 16, 12, 12, ", \"coloring\": \"" + value + "\""));
  const CommandResult r = runFolar({"render", (dir / "s.json").string(), "--out", (dir / "o.exr").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_LT(r.output.size(), 2000u);
  EXPECT_NE(r.output.find("/coloring"), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("(" + std::to_string(value.size()) + " bytes in all)"), std::string::npos)
      << r.output.substr(0, 2000);
  fs::remove_all(dir);
}

// Bytes from a table's header (a terminal escape that would retitle the window and ring the
// bell, and bytes that are not UTF-8) are escaped by lut-info and by the cache's "unusable"
// message; valid UTF-8 is kept.
TEST(Messages, TableHeaderBytesAreEscapedByLutInfoAndTheCache) {
  const fs::path dir = test::freshDir("hostileheader");
  writeBytes(dir / "s.json", test::groupOneScene(8, 1.0));
  const std::string cache = (dir / "cache").string();
  ASSERT_EQ(runFolar({"render", (dir / "s.json").string(), "--out", (dir / "o.exr").string(), "--tables-dir",
                      cache, "-q"})
                .exitCode,
            0);
  const std::string lsm = tableFiles(cache, tableRequestFor(loadScene((dir / "s.json").string()), 1))[1];
  Attributes attrs;
  const ImageF table = readExr(lsm, &attrs);
  const std::string hostile = "\x1b]0;pwned\x07\xff\xfe caf\xc3\xa9";
  for (auto& [k, v] : attrs)
    if (k == "folar.checksum") v = hostile;
  writeExr(lsm, table, attrs);
  CommandResult r = runFolar({"lut-info", lsm});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.output.find('\xff'), std::string::npos);
  EXPECT_NE(r.output.find("folar.checksum = \\x1b]0;pwned\\x07\\xff\\xfe caf\xc3\xa9"), std::string::npos)
      << r.output;
  r = runFolar(
      {"render", (dir / "s.json").string(), "--out", (dir / "o.exr").string(), "--tables-dir", cache});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("unusable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\\x1b]0;pwned\\x07\\xff\\xfe"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos);
  fs::remove_all(dir);
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Four processes needing the same missing tables at once build each table once: the others wait
// for the builder and then reuse its file. No lock file is left.
TEST(TableLocks, ConcurrentProcessesBuildAMissingTableOnce) {
  const fs::path dir = test::freshDir("buildonce");
  const int kProcesses = 4;
  std::vector<pid_t> pids;
  for (int i = 0; i < kProcesses; ++i)
    pids.push_back(
        test::spawn(test::folarExe(),
                    {"precompute", "--out", (dir / "cache").string(), "--raymap-res", "160", "--lsm-res",
                     "24", "--ilsm-res", "24", "--sigma", "1", "--threads", "1", "-v"},
                    {}, (dir / ("log" + std::to_string(i))).string()));
  std::string logs;
  for (int i = 0; i < kProcesses; ++i) {
    const test::Ended e = test::waitFor(pids[i], 300);
    EXPECT_TRUE(e.exited && e.code == 0);
    logs += readBytes(dir / ("log" + std::to_string(i)));
  }
  EXPECT_EQ(count(logs, "built ray-mapped textures"), 1u) << logs;
  EXPECT_EQ(count(logs, "built light scattering model"), 1u) << logs;
  EXPECT_EQ(count(logs, "built integrated light scattering model"), 1u) << logs;
  EXPECT_EQ(count(logs, "reusing ray-mapped textures"), size_t(kProcesses - 1)) << logs;
  for (const auto& e : fs::directory_iterator(dir / "cache"))
    EXPECT_EQ(e.path().extension(), ".exr") << e.path();
  fs::remove_all(dir);
}

// A process waiting for a table's lock says so and goes on once the holder lets go; a holder
// killed while holding it (kill -9) does not block the next build.
TEST(TableLocks, AWaitingProcessSaysSoAndAKilledHolderBlocksNothing) {
  const fs::path dir = test::freshDir("lockholder");
  const std::string cache = (dir / "cache").string();
  fs::create_directories(cache);
  TableRequest request;
  request.raymap.resolution = 16, request.lsm.resolution = 12, request.ilsm.resolution = 12;
  request.sigmas = {1.0};
  const std::string raymap = tableFiles(cache, request)[0];
  const std::vector<std::string> precompute = {"precompute", "--out",     cache, "--raymap-res",
                                               "16",         "--lsm-res", "12",  "--ilsm-res",
                                               "12",         "--sigma",   "1"};
  pid_t pid = 0;
  {
    const EntryLock held(raymap, {});
    pid = test::spawn(test::folarExe(), precompute, {}, (dir / "log").string());
    for (int i = 0;
         i < 3000 && readBytes(dir / "log").find("waiting for another process") == std::string::npos; ++i)
      test::waitFor(pid, 0.01);
    EXPECT_NE(readBytes(dir / "log").find("waiting for another process building ray-mapped textures"),
              std::string::npos)
        << readBytes(dir / "log");
    EXPECT_FALSE(fs::exists(raymap));
  }  // released: the waiting process builds
  const test::Ended waited = test::waitFor(pid, 120);
  EXPECT_TRUE(waited.exited && waited.code == 0) << readBytes(dir / "log");
  EXPECT_NE(readBytes(dir / "log").find("built ray-mapped textures"), std::string::npos)
      << readBytes(dir / "log");
  fs::remove_all(cache);
  fs::create_directories(cache);
  const pid_t holder = ::fork();
  if (holder == 0) {
    const EntryLock held(raymap, {});
    ::pause();
    ::_exit(0);
  }
  ::usleep(200000);
  ::kill(holder, SIGKILL);
  test::waitFor(holder, 10);
  const CommandResult r = runFolar(precompute);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("built ray-mapped textures"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("waiting"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// A symbolic link given as an output keeps being a link: the file it names is replaced (created
// when missing), atomically like any output.
TEST(Links, ASymbolicLinkGivenAsAnOutputHasItsTargetReplaced) {
  const fs::path dir = test::freshDir("outlink");
  writeBytes(dir / "s.json", test::groupOneScene(8, 1.0));
  fs::create_directories(dir / "real");
  writeBytes(dir / "real/old.exr", "previous");
  fs::create_symlink("real/old.exr", dir / "latest.exr");
  fs::create_symlink(dir / "real/new.png", dir / "latest.png");  // dangling: its target is created
  const CommandResult r =
      runFolar({"render", (dir / "s.json").string(), "--out", (dir / "latest.exr").string(), "--png",
                (dir / "latest.png").string(), "--tables-dir", (dir / "tables").string(), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir / "latest.exr"));
  EXPECT_TRUE(fs::is_symlink(dir / "latest.png"));
  EXPECT_EQ(readExr((dir / "real/old.exr").string()).width, 8);
  EXPECT_NO_THROW(requireOneRender({(dir / "real/old.exr").string(), (dir / "real/new.png").string()}));
  fs::remove_all(dir);
}

// Each file is flushed to the disk (fsync) before it is renamed into place and each folder
// after the renames: the order of a render's steps as the step log (FOLAR_TEST_STEPS) records
// them.
TEST(Durability, FilesAreFlushedBeforeTheirRenameAndFoldersAfter) {
  const fs::path dir = test::freshDir("fsync");
  writeBytes(dir / "s.json", test::groupOneScene(8, 1.0));
  const CommandResult r =
      runFolar({"render", (dir / "s.json").string(), "--out", (dir / "o.exr").string(), "--png",
                (dir / "o.png").string(), "--tables-dir", (dir / "tables").string(), "-q"},
               "FOLAR_TEST_STEPS=" + (dir / "steps").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::istringstream log(readBytes(dir / "steps"));
  std::vector<std::pair<std::string, std::string>> steps;  // step, path
  for (std::string line; std::getline(log, line);) {
    std::istringstream fields(line);
    std::string k, step, path;
    fields >> k >> step;
    std::getline(fields >> std::ws, path);
    steps.emplace_back(step, path);
  }
  // Tables and outputs alike: write, sync, rename, sync-folder; the renames after every sync.
  int renames = 0;
  for (const char* target : {"o.exr", "o.png"}) {
    int synced = -1, renamed = -1, folder = -1;
    for (int i = 0; i < int(steps.size()); ++i) {
      const fs::path p(steps[i].second);
      if (steps[i].first == "sync" &&
          p.filename().string().rfind(std::string(".") + target + ".tmp.", 0) == 0)
        synced = i;
      if (steps[i].first == "rename" && p.filename() == target) renamed = i, ++renames;
      if (steps[i].first == "sync-folder" && renamed >= 0 && folder < 0 && fs::equivalent(p, dir)) folder = i;
    }
    EXPECT_GE(synced, 0) << target;
    EXPECT_GT(renamed, synced) << target;
    EXPECT_GT(folder, renamed) << target;
  }
  EXPECT_EQ(renames, 2);
  int tablesRenamed = 0;
  for (size_t i = 0; i < steps.size(); ++i)
    if (steps[i].first == "rename" && steps[i].second.find("/tables/") != std::string::npos) {
      ++tablesRenamed;
      EXPECT_EQ(steps[i - 1].first, "sync");
      EXPECT_EQ(steps[i + 1].first, "sync-folder");
    }
  EXPECT_EQ(tablesRenamed, 3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
