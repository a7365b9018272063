// Crash consistency: a render, a table build and a golden-set write killed (SIGKILL, as kill -9)
// at every step of putting their files in place (FOLAR_TEST_KILL_AT=k for k = 1, 2, ... until a
// run is not killed), after which every file is whole (the previous one or the new one, never a
// part), a reader refuses what is mixed, and the next run gives the clean run's bits
// (docs/reliability.md).
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "image_io.h"

namespace folar {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::readBytes;
using test::runFolar;
using test::writeBytes;

// A run the hook killed: SIGKILL seen through the shell (128 + 9) or directly.
bool killed(const CommandResult& r) { return r.exitCode == 137 || r.exitCode == -1; }

std::string killAt(int k) { return "FOLAR_TEST_KILL_AT=" + std::to_string(k); }

bool samePixels(const std::string& a, const std::string& b) {
  const ImageF x = readExr(a), y = readExr(b);
  if (x.width != y.width || x.height != y.height || x.channelNames != y.channelNames) return false;
  for (size_t c = 0; c < x.channels.size(); ++c)
    if (std::memcmp(x.channels[c].data(), y.channels[c].data(), x.channels[c].size() * sizeof(float)) != 0)
      return false;
  return true;
}

// Hidden files (temporaries, locks) in a folder, recursively.
std::vector<std::string> hiddenFiles(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& [name, bytes] : test::folderContents(dir))
    if (fs::path(name).filename().string().rfind('.', 0) == 0) out.push_back(name);
  return out;
}

// The old pair (scene A) is replaced by a render of scene B killed at each step: each file is
// A's or B's, `folar compare --preview` passes a pair of one render and refuses a mixed one, and
// the next render gives B's bits with no temporary left.
TEST(CrashConsistency, AKilledRenderLeavesWholeFilesAndAMixedPairIsRefused) {
  const fs::path dir = test::freshDir("crash_render");
  writeBytes(dir / "a.json", test::groupOneScene(16, 1.0));
  writeBytes(dir / "b.json", test::groupOneScene(16, 2.0));
  const std::string cache = (dir / "cache").string();
  fs::create_directories(dir / "clean");
  fs::create_directories(dir / "out");
  for (const char* s : {"a", "b"})
    ASSERT_EQ(runFolar({"render", (dir / (std::string(s) + ".json")).string(), "--out",
                        (dir / "clean" / (std::string(s) + ".exr")).string(), "--png",
                        (dir / "clean" / (std::string(s) + ".png")).string(), "--tables-dir", cache, "-q"})
                  .exitCode,
              0);
  const std::string exr = (dir / "out/o.exr").string(), png = (dir / "out/o.png").string();
  const std::vector<std::string> renderB = {
      "render", (dir / "b.json").string(), "--out", exr, "--png", png, "--tables-dir", cache, "-q"};
  auto whichExr = [&] {
    return samePixels(exr, (dir / "clean/a.exr").string())   ? 'a'
           : samePixels(exr, (dir / "clean/b.exr").string()) ? 'b'
                                                             : '?';
  };
  auto whichPng = [&] {
    const std::string bytes = readBytes(png);
    return bytes == readBytes(dir / "clean/a.png")   ? 'a'
           : bytes == readBytes(dir / "clean/b.png") ? 'b'
                                                     : '?';
  };
  int kills = 0, mixed = 0;
  for (int k = 1; k < 100; ++k) {
    fs::copy_file(dir / "clean/a.exr", exr, fs::copy_options::overwrite_existing);
    fs::copy_file(dir / "clean/a.png", png, fs::copy_options::overwrite_existing);
    const CommandResult r = runFolar(renderB, killAt(k));
    if (!killed(r)) {
      EXPECT_EQ(r.exitCode, 0) << r.output;
      EXPECT_EQ(whichExr(), 'b');
      EXPECT_EQ(whichPng(), 'b');
      break;
    }
    ++kills;
    const char e = whichExr(), p = whichPng();
    EXPECT_TRUE(e == 'a' || e == 'b') << "k = " << k << ": the OpenEXR is neither render's";
    EXPECT_TRUE(p == 'a' || p == 'b') << "k = " << k << ": the PNG is neither render's";
    mixed += e != p;
    const CommandResult check = runFolar({"compare", exr, exr, "--preview", png, "-q"});
    EXPECT_EQ(check.exitCode, e == p ? 0 : 4) << "k = " << k << " (" << e << p << ")\n" << check.output;
    // The next run: B's bits, nothing left over.
    const CommandResult again = runFolar(renderB);
    EXPECT_EQ(again.exitCode, 0) << again.output;
    EXPECT_EQ(whichExr(), 'b') << "k = " << k;
    EXPECT_EQ(whichPng(), 'b') << "k = " << k;
    EXPECT_TRUE(hiddenFiles(dir / "out").empty()) << "k = " << k << ": " << hiddenFiles(dir / "out").front();
  }
  // Two creates, two writes, two flushes, two renames, a folder flush: each a kill point, and a
  // kill between the renames leaves a mixed pair that the check refused.
  EXPECT_GE(kills, 9);
  EXPECT_GE(mixed, 1);
  fs::remove_all(dir);
}

// A table build killed at each step leaves no partial table: every table file present is the
// clean build's, byte for byte; the next render builds what is missing and gives the clean
// image, the cache then holding exactly the clean tables and nothing hidden.
TEST(CrashConsistency, AKilledTableBuildIsRebuiltOrReusedWithTheCleanBits) {
  const fs::path dir = test::freshDir("crash_tables");
  writeBytes(dir / "s.json", test::groupOneScene(16, 1.0));
  const std::vector<std::string> precompute = {"precompute", "--raymap-res", "16",      "--lsm-res", "12",
                                               "--ilsm-res", "12",           "--sigma", "1",         "-q"};
  auto withOut = [&](const fs::path& cache) {
    std::vector<std::string> args = precompute;
    args.insert(args.begin() + 1, {"--out", cache.string()});
    return args;
  };
  ASSERT_EQ(runFolar(withOut(dir / "clean")).exitCode, 0);
  ASSERT_EQ(runFolar({"render", (dir / "s.json").string(), "--out", (dir / "clean.exr").string(),
                      "--tables-dir", (dir / "clean").string(), "-q"})
                .exitCode,
            0);
  const auto clean = test::folderContents(dir / "clean");
  ASSERT_EQ(clean.size(), 3u);
  int kills = 0;
  for (int k = 1; k < 100; ++k) {
    const fs::path cache = dir / "cache";
    fs::remove_all(cache);
    const CommandResult r = runFolar(withOut(cache), killAt(k));
    if (!killed(r)) {
      EXPECT_EQ(r.exitCode, 0) << r.output;
      EXPECT_EQ(test::folderContents(cache), clean);
      break;
    }
    ++kills;
    for (const auto& [name, bytes] : test::folderContents(cache)) {
      if (fs::path(name).filename().string().rfind('.', 0) == 0) continue;  // a temporary or a lock
      bool known = false;
      for (const auto& [cleanName, cleanBytes] : clean)
        known = known || (name == cleanName && bytes == cleanBytes);
      EXPECT_TRUE(known) << "k = " << k << ": " << name << " is not the clean build's";
    }
    const CommandResult again = runFolar({"render", (dir / "s.json").string(), "--out",
                                          (dir / "o.exr").string(), "--tables-dir", cache.string(), "-q"});
    EXPECT_EQ(again.exitCode, 0) << again.output;
    EXPECT_TRUE(samePixels((dir / "o.exr").string(), (dir / "clean.exr").string())) << "k = " << k;
    EXPECT_EQ(test::folderContents(cache), clean) << "k = " << k;
  }
  EXPECT_GE(kills, 12);  // three tables: write, flush, rename, folder flush
  fs::remove_all(dir);
}

// A golden set (one scene, its images, manifest, README and tables) rewritten from scene B over
// the set of scene A, killed at each step: every file is A's or B's whole, and the next `folar
// golden` gives B's set bit for bit.
TEST(CrashConsistency, AKilledGoldenSetWriteLeavesWholeFilesAndIsRewrittenWithTheCleanBits) {
  const fs::path dir = test::freshDir("crash_golden");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  writeBytes(dir / "a/s.json", test::groupOneScene(8, 1.0, 12, 12, 12));
  writeBytes(dir / "b/s.json", test::groupOneScene(8, 2.0, 12, 12, 12));
  auto golden = [&](const char* scene, const fs::path& out) {
    return std::vector<std::string>{"golden", "--scenes",   (dir / scene / "s.json").string(),
                                    "--out",  out.string(), "--threads",
                                    "2",      "-q"};
  };
  ASSERT_EQ(runFolar(golden("a", dir / "cleanA")).exitCode, 0);
  ASSERT_EQ(runFolar(golden("b", dir / "cleanB")).exitCode, 0);
  const auto cleanA = test::folderContents(dir / "cleanA"), cleanB = test::folderContents(dir / "cleanB");
  auto isOneOf = [&](const std::string& name, const std::string& bytes) {
    for (const auto* set : {&cleanA, &cleanB})
      for (const auto& [n, b] : *set)
        if (n == name && b == bytes) return true;
    return false;
  };
  const fs::path set = dir / "set";
  int kills = 0;
  for (int k = 1; k < 200; ++k) {
    fs::remove_all(set);
    fs::copy(dir / "cleanA", set, fs::copy_options::recursive);
    const CommandResult r = runFolar(golden("b", set), killAt(k));
    if (!killed(r)) {
      EXPECT_EQ(r.exitCode, 0) << r.output;
      break;
    }
    ++kills;
    for (const auto& [name, bytes] : test::folderContents(set)) {
      if (fs::path(name).filename().string().rfind('.', 0) == 0) continue;  // a temporary or a lock
      EXPECT_TRUE(isOneOf(name, bytes)) << "k = " << k << ": " << name << " is neither set's";
    }
    const CommandResult again = runFolar(golden("b", set));
    EXPECT_EQ(again.exitCode, 0) << again.output;
    const auto now = test::folderContents(set);
    for (const auto& [name, bytes] : cleanB) {
      bool same = false;
      for (const auto& [n, b] : now) same = same || (n == name && b == bytes);
      EXPECT_TRUE(same) << "k = " << k << ": " << name << " is not the clean run's";
    }
    for (const auto& [name, bytes] : now) {
      EXPECT_NE(fs::path(name).filename().string().rfind('.', 0), 0u)
          << "k = " << k << ": " << name << " left";
      EXPECT_TRUE(isOneOf(name, bytes)) << "k = " << k << ": " << name;
    }
  }
  EXPECT_GE(kills, 20);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
