// Crash consistency: a render, a table build and a golden-set write killed (SIGKILL, as kill -9)
// at every step of putting their files in place (FOLAR_TEST_KILL_AT=k for k = 1, 2, ... until a
// run is not killed), after which every file is whole (the previous one or the new one, never a
// part), a reader refuses what is mixed, and the next run gives the clean run's bits
// (docs/reliability.md).
#include <gtest/gtest.h>
#include <openssl/evp.h>

#include <cstring>
#include <functional>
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

// A golden set (one scene, its images, manifest, README and tables) written from scene B over
// the set of scene A, killed at each step k (check sees the set left behind), then written again
// unkilled. Returns the number of kills.
struct GoldenRun {
  fs::path dir, set;
  std::vector<std::pair<std::string, std::string>> cleanA, cleanB;
  std::vector<std::string> golden(const char* scene, const fs::path& out) const {
    return {"golden", "--scenes", (dir / scene / "s.json").string(), "--out", out.string(), "--threads",
            "2",      "-q"};
  }
  bool isOneOf(const std::string& name, const std::string& bytes) const {
    for (const auto* files : {&cleanA, &cleanB})
      for (const auto& [n, b] : *files)
        if (n == name && b == bytes) return true;
    return false;
  }
};

int killGoldenWrites(const std::string& name, const std::function<void(const GoldenRun&, int)>& check) {
  GoldenRun g;
  g.dir = test::freshDir(name);
  g.set = g.dir / "set";
  fs::create_directories(g.dir / "a");
  fs::create_directories(g.dir / "b");
  writeBytes(g.dir / "a/s.json", test::groupOneScene(8, 1.0, 12, 12, 12));
  writeBytes(g.dir / "b/s.json", test::groupOneScene(8, 2.0, 12, 12, 12));
  EXPECT_EQ(runFolar(g.golden("a", g.dir / "cleanA")).exitCode, 0);
  EXPECT_EQ(runFolar(g.golden("b", g.dir / "cleanB")).exitCode, 0);
  g.cleanA = test::folderContents(g.dir / "cleanA"), g.cleanB = test::folderContents(g.dir / "cleanB");
  int kills = 0;
  for (int k = 1; k < 200; ++k) {
    fs::remove_all(g.set);
    fs::copy(g.dir / "cleanA", g.set, fs::copy_options::recursive);
    const CommandResult r = runFolar(g.golden("b", g.set), killAt(k));
    if (!killed(r)) {
      EXPECT_EQ(r.exitCode, 0) << r.output;
      break;
    }
    ++kills;
    check(g, k);
  }
  fs::remove_all(g.dir);
  return kills;
}

// Killed at each step, every file of the set is A's or B's whole, and the next `folar golden`
// gives B's set bit for bit (A's tables that B does not use stay, as files the set does not own).
TEST(CrashConsistency, AKilledGoldenSetWriteLeavesWholeFilesAndIsRewrittenWithTheCleanBits) {
  const int kills = killGoldenWrites("crash_golden", [](const GoldenRun& g, int k) {
    for (const auto& [name, bytes] : test::folderContents(g.set)) {
      if (fs::path(name).filename().string().rfind('.', 0) == 0) continue;  // a temporary or a lock
      EXPECT_TRUE(g.isOneOf(name, bytes)) << "k = " << k << ": " << name << " is neither set's";
    }
    const CommandResult again = runFolar(g.golden("b", g.set));
    EXPECT_EQ(again.exitCode, 0) << again.output;
    const auto now = test::folderContents(g.set);
    for (const auto& [name, bytes] : g.cleanB) {
      bool same = false;
      for (const auto& [n, b] : now) same = same || (n == name && b == bytes);
      EXPECT_TRUE(same) << "k = " << k << ": " << name << " is not the clean run's";
    }
    for (const auto& [name, bytes] : now) {
      EXPECT_NE(fs::path(name).filename().string().rfind('.', 0), 0u)
          << "k = " << k << ": " << name << " left";
      EXPECT_TRUE(g.isOneOf(name, bytes)) << "k = " << k << ": " << name;
    }
  });
  EXPECT_GE(kills, 20);
}

std::string sha256Hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  std::string out;
  for (unsigned int i = 0; i < length; ++i)
    out += "0123456789abcdef"[digest[i] >> 4], out += "0123456789abcdef"[digest[i] & 15];
  return out;
}

// Killed at each step, `folar compare --manifest` passes a port's image only where the set's
// manifest describes its files: a clean render of either scene passes against the killed set
// only if every file the manifest lists has the manifest's SHA-256 (else compare refuses).
// Disabled until compare verifies the golden files against the manifest and `folar golden` puts
// the manifest in place last (the golden set's own work, merged separately).
TEST(CrashConsistency, DISABLED_AKilledGoldenSetWritePassesPortsOnlyAgainstAManifestThatDescribesItsFiles) {
  const int kills = killGoldenWrites("crash_manifest", [](const GoldenRun& g, int k) {
    const nlohmann::json manifest = nlohmann::json::parse(readBytes(g.set / "manifest.json"));
    bool describes = true;
    for (const auto& f : manifest["files"])
      describes = describes && sha256Hex(readBytes(g.set / f["path"].get<std::string>())) == f["sha256"];
    for (const fs::path& clean : {g.dir / "cleanA", g.dir / "cleanB"})
      for (const auto& f : manifest["files"]) {
        if (f["kind"] != "image") continue;
        const std::string image = (clean / f["path"].get<std::string>()).string();
        const CommandResult r = runFolar(
            {"compare", "--manifest", (g.set / "manifest.json").string(), "--tier", "exact", image, "-q"});
        if (r.exitCode == 0) {
          EXPECT_TRUE(describes) << "k = " << k << ": " << image
                                 << " passed against a manifest that does not "
                                 << "describe its files";
        }
      }
  });
  EXPECT_GE(kills, 20);
}

}  // namespace
}  // namespace folar
