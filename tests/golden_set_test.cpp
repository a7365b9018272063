// A golden set checks itself: folar compare --manifest uses a golden file only once it matches the
// manifest's SHA-256 (tables too: shipped ones by their hash, others by the data checksum the
// manifest records), and folar golden writes a set so that a reader never finds a manifest that
// does not describe the files beside it, whenever the writer stops.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "image_io.h"
#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;

std::string folar(const std::string& args) { return std::string(FOLAR_EXE) + " " + args; }

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file the set's manifest lists, with the SHA-256 of its bytes (by sha256sum).
std::string sha256(const fs::path& p) {
  const CommandResult r = test::runCommand("sha256sum '" + p.string() + "'");
  return r.output.substr(0, 64);
}

// True when manifest.json is absent (a reader refuses the set) or every file it lists is there
// with the bytes it names.
::testing::AssertionResult manifestDescribesItsFiles(const fs::path& set) {
  const fs::path m = set / "manifest.json";
  if (!fs::exists(m)) return ::testing::AssertionSuccess() << "no manifest";
  const nlohmann::json j = nlohmann::json::parse(bytesOf(m));
  for (const auto& f : j["files"]) {
    const fs::path p = set / f["path"].get<std::string>();
    if (!fs::exists(p)) return ::testing::AssertionFailure() << p << " is listed but missing";
    if (sha256(p) != f["sha256"].get<std::string>())
      return ::testing::AssertionFailure() << p << " is not the file the manifest describes";
  }
  return ::testing::AssertionSuccess();
}

// A porter renders the right scene, but the set's golden image was replaced by another scene's:
// the check must refuse the set (file error, exit 4), not pass the port against the wrong image.
TEST(GoldenSet, CompareRefusesAGoldenImageThatIsNotTheOneTheManifestDescribes) {
  const fs::path dir = test::freshDir("golden_swap");
  const std::string in = "cd " + dir.string() + " && ";
  CommandResult r = test::runCommand(in + folar("golden --out set --size 16 --tables-res 16 --threads 2 -q"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = test::runCommand(in + folar("render set/group3-sigma1-16.json --out port/group2-sigma1-16.exr "
                                  "--tables-dir set/tables -q"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  fs::copy_file(dir / "set/group3-sigma1-16.exr", dir / "set/group2-sigma1-16.exr",
                fs::copy_options::overwrite_existing);
  r = test::runCommand(in +
                       folar("compare --manifest set/manifest.json --tier exact port/group2-sigma1-16.exr"));
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("set/group2-sigma1-16.exr: its SHA-256 is"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// Tables: a set that ships them has each checked by its SHA-256; a set that does not records their
// data checksums, which compare checks in the folder the port says it used (--tables-dir).
TEST(GoldenSet, CompareChecksShippedTablesByHashAndOtherTablesByTheirDataChecksum) {
  const fs::path dir = test::freshDir("golden_tables");
  const std::string in = "cd " + dir.string() + " && ";
  CommandResult r = test::runCommand(in + folar("golden --out set --size 16 --tables-res 16 --threads 2 -q"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = test::runCommand(in + folar("render set/group2-sigma1-16.json --out port/group2-sigma1-16.exr "
                                  "--tables-dir set/tables -q"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string check =
      in + folar("compare --manifest set/manifest.json --tier exact port/group2-sigma1-16.exr");
  ASSERT_EQ(test::runCommand(check).exitCode, 0);
  // The tables this image was made with, as the manifest names them.
  fs::path lsm, ilsm;
  const nlohmann::json manifest = nlohmann::json::parse(bytesOf(dir / "set/manifest.json"));
  for (const auto& f : manifest["files"])
    if (f["path"] == "group2-sigma1-16.exr")
      for (const auto& t : f["tables"]) {
        const std::string name = t.get<std::string>();
        if (name.rfind("lsm-", 0) == 0) lsm = dir / "set/tables" / name;
        if (name.rfind("ilsm-", 0) == 0) ilsm = dir / "set/tables" / name;
      }
  ASSERT_FALSE(lsm.empty() || ilsm.empty());
  const std::string original = bytesOf(lsm);
  std::ofstream(lsm, std::ios::binary | std::ios::app) << '\0';  // one byte more: another file
  r = test::runCommand(check);
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find(lsm.filename().string() + ": its SHA-256 is"), std::string::npos) << r.output;
  std::ofstream(lsm, std::ios::binary | std::ios::trunc) << original;

  // The same set without its tables: the port's folder is checked by the tables' data.
  r = test::runCommand(in + folar("golden --out bare --no-tables --size 16 --tables-res 16 --threads 2 -q"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string bare =
      in + folar("compare --manifest bare/manifest.json --tier exact port/group2-sigma1-16.exr");
  EXPECT_EQ(test::runCommand(bare + " --tables-dir set/tables").exitCode, 0);
  // Another table's data under this table's name: the data checksum tells them apart.
  fs::create_directories(dir / "wrong");
  for (const auto& e : fs::directory_iterator(dir / "set/tables"))
    fs::copy_file(e.path(), dir / "wrong" / e.path().filename());
  fs::copy_file(ilsm, dir / "wrong" / lsm.filename(), fs::copy_options::overwrite_existing);
  r = test::runCommand(bare + " --tables-dir wrong");
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("its data checksum is"), std::string::npos) << r.output;
  fs::remove(dir / "wrong" / lsm.filename());
  r = test::runCommand(bare + " --tables-dir wrong");
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("it has no " + lsm.filename().string()), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// Two versions of the same two scenes (same file names, other bytes).
void writeScenes(const fs::path& dir, const std::string& direction) {
  fs::create_directories(dir);
  for (const char* name : {"a", "b"})
    std::ofstream(dir / (std::string(name) + ".json"))
        << R"({"camera": {"position": [0, 0, 1.73], "direction": )" << direction
        << R"(, "up": [0, 1, 0], "width": 12, "height": 12},
  "fog": {"sigma": 1}, "laser": {"origin": [-0.31, -0.252, 0], "direction": [0, 0, 1]},
  "particles": [{"center": [0, 0, 0], "size": 2}], "tables": {"raymap_res": 16, "lsm_res": 16, "ilsm_res": 16}})";
}

// folar golden rewriting a set is stopped before each of its renames in turn (a preloaded library
// exits the process there, as kill -9 would): whatever is left, a manifest is either absent (a
// reader refuses the set) or describes every file it lists, bit for bit.
TEST(GoldenSet, AStoppedRewriteNeverLeavesAManifestThatDoesNotDescribeItsFiles) {
  const fs::path dir = test::freshDir("golden_kill");
  writeScenes(dir / "v1", "[0, 0, -1]");
  writeScenes(dir / "v2", "[0.1, 0, -1]");
  const std::string env = "cd " + dir.string() + " && FOLAR_CACHE_DIR=" + (dir / "cache").string() + " ";
  const std::string v1 = folar("golden --out set --scenes v1/a.json v1/b.json --no-tables --threads 2 -q");
  const std::string v2 = folar("golden --out set --scenes v2/a.json v2/b.json --no-tables --threads 2 -q");
  // A clean run of the new version (which also fills the cache: the stopped runs below rename only
  // the set's own files).
  ASSERT_EQ(test::runCommand(env + folar("golden --out v2set --scenes v2/a.json v2/b.json --no-tables -q"))
                .exitCode,
            0);
  ASSERT_EQ(test::runCommand(env + v1).exitCode, 0);
  fs::copy(dir / "set", dir / "v1set", fs::copy_options::recursive);
  const std::string preload = "LD_PRELOAD=" + std::string(FOLAR_RENAME_KILL_SHIM) +
                              " ASAN_OPTIONS=verify_asan_link_order=0 FOLAR_TEST_KILL_AT_RENAME=";
  int stopped = 0;
  for (int k = 1; k < 40; ++k) {
    fs::remove_all(dir / "set");
    fs::copy(dir / "v1set", dir / "set", fs::copy_options::recursive);
    const CommandResult r = test::runCommand(env + preload + std::to_string(k) + " " + v2);
    EXPECT_TRUE(manifestDescribesItsFiles(dir / "set")) << "stopped before rename " << k;
    if (r.exitCode == 0) break;  // fewer renames than k: the whole rewrite ran
    EXPECT_EQ(r.exitCode, 137) << r.output;
    ++stopped;
  }
  EXPECT_GE(stopped, 6) << "the rewrite renames every scene's four files and the README";
  // The finished rewrite is the set a fresh run writes.
  for (const char* f : {"manifest.json", "a.exr", "b-raymarch.exr"})
    EXPECT_EQ(bytesOf(dir / "set" / f), bytesOf(dir / "v2set" / f)) << f;
  fs::remove_all(dir);
}

// Rewriting a set with fewer scenes removes the files only the old manifest listed and keeps every
// file the set never listed (a folder's own notes, such as tests/golden/HISTORY.md).
TEST(GoldenSet, ARewriteRemovesItsStaleFilesAndKeepsFilesTheSetDoesNotOwn) {
  const fs::path dir = test::freshDir("golden_stale");
  writeScenes(dir / "v1", "[0, 0, -1]");
  const std::string in = "cd " + dir.string() + " && ";
  ASSERT_EQ(
      test::runCommand(in + folar("golden --out set --scenes v1/a.json v1/b.json --no-tables -q")).exitCode,
      0);
  std::ofstream(dir / "set/HISTORY.md") << "notes\n";
  ASSERT_TRUE(fs::exists(dir / "set/b-realistic.exr"));
  ASSERT_EQ(test::runCommand(in + folar("golden --out set --scenes v1/a.json --no-tables -q")).exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "set/b.json"));
  EXPECT_FALSE(fs::exists(dir / "set/b-realistic.exr"));
  EXPECT_TRUE(fs::exists(dir / "set/a.exr"));
  EXPECT_EQ(bytesOf(dir / "set/HISTORY.md"), "notes\n");
  EXPECT_TRUE(manifestDescribesItsFiles(dir / "set"));
  fs::remove_all(dir);
}

// A port that fails the port tier is told where, in its own terms: the worst pixels with the
// golden value, its range, what is allowed and the port's value, and which stage's output differs
// most (tau: steps 1-4, or L with tau agreeing: steps 5-10; a realistic image failing where the raw
// one passes: the coloring). Here the port is folar itself, with one stage's output spoiled.
TEST(GoldenSet, ThePortTierNamesTheWorstPixelsAndTheStageToLookAt) {
  const fs::path dir = test::freshDir("golden_explain");
  const fs::path golden(FOLAR_GOLDEN_DIR);
  const std::string tables = " --tables-dir " + (dir / "tables").string() + " -q";
  const std::string raw = (dir / "group2-sigma1-64.exr").string(),
                    realistic = (dir / "group2-sigma1-64-realistic.exr").string();
  const std::string scene = (golden / "group2-sigma1-64.json").string();
  ASSERT_EQ(test::runCommand(folar("render " + scene + " --out " + raw + tables)).exitCode, 0);
  ASSERT_EQ(test::runCommand(folar("render " + scene + " --coloring realistic --out " + realistic + tables))
                .exitCode,
            0);
  const std::string check = folar("compare --manifest " + (golden / "manifest.json").string() +
                                  " --tier port " + raw + " " + realistic);
  CommandResult r = test::runCommand(check);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("worst pixels"), std::string::npos) << r.output;
  // L 20% too bright at one lit pixel whose range is narrow, tau right: the laser stages.
  ImageF img = readExr(raw);
  const int g = img.channelIndex("G"), b = img.channelIndex("B"), red = img.channelIndex("R");
  const ImageF ranges = readExr((golden / "group2-sigma1-64.ranges.exr").string());
  const std::vector<float>&lo = ranges.channel("G.lo"), &hi = ranges.channel("G.hi");
  size_t at = 0;
  while (!(lo[at] > 0 && std::isfinite(hi[at]) && hi[at] - lo[at] < 0.01f * lo[at])) ++at;
  const std::string pixel = "(" + std::to_string(at % 64) + ", " + std::to_string(at / 64) + ")";
  img.channels[g][at] *= 1.2f, img.channels[b][at] = std::log(img.channels[g][at]);
  writeExr(raw, img);
  r = test::runCommand(check);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("worst pixels (golden, its range, what is allowed, the port's):"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(pixel + " G (L): golden "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(20% of the golden)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("where to look: tau agrees, L (G, and B = ln L) differs"), std::string::npos)
      << r.output;
  // tau 10% low at a few pixels: steps 1-4 first.
  for (size_t i = 0; i < 5; ++i) img.channels[red][100 * i + 7] *= 0.9f;
  writeExr(raw, img);
  r = test::runCommand(check);
  EXPECT_NE(r.output.find("where to look: tau (R) differs"), std::string::npos) << r.output;
  // The raw image right and the realistic one's alpha wrong: the coloring.
  ASSERT_EQ(test::runCommand(folar("render " + scene + " --out " + raw + tables)).exitCode, 0);
  img = readExr(realistic);
  img.channels[img.channelIndex("A")][at] *= 0.5f;
  writeExr(realistic, img);
  r = test::runCommand(check);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("where to look: alpha (A) differs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("group2-sigma1-64.json: the raw image passes and the realistic one fails"),
            std::string::npos)
      << r.output;
  // The same in --json: the worst pixels and the stage.
  r = test::runCommand(check + " --json");
  EXPECT_NE(r.output.find("\"worstPixels\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"stage\": \"alpha (A) differs"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
