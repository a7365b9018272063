#include "image_io.h"

#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfStringAttribute.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "errors.h"
#include "output_files.h"
#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;

using folar::test::freshDir;

TEST(Exr, RoundTripsEveryBitIncludingNonFiniteValues) {
  const fs::path dir = freshDir("exr");
  ImageF img(5, 3, {"R", "G", "B", "A"});
  const float special[] = {0.0f, -0.0f, 1e-45f, 3.4e38f, -INFINITY, INFINITY, 0.1f, -7.25f};
  int k = 0;
  for (auto& ch : img.channels)
    for (float& v : ch) v = special[k++ % 8];
  const std::string path = (dir / "a.exr").string();
  writeExr(path, img, {{"folar.note", "hello"}});
  const ImageF back = readExr(path);
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  ASSERT_EQ(back.channelNames.size(), 4u);
  for (size_t c = 0; c < 4; ++c) {
    // OpenEXR sorts channels by name: A B G R.
    const size_t src = std::find(img.channelNames.begin(), img.channelNames.end(), back.channelNames[c]) -
                       img.channelNames.begin();
    ASSERT_EQ(0, std::memcmp(back.channels[c].data(), img.channels[src].data(), 15 * sizeof(float)));
  }
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);
  EXPECT_EQ(file.header().typedAttribute<Imf::StringAttribute>("folar.note").value(), "hello");
  fs::remove_all(dir);
}

TEST(AtomicWrite, AFailedWriteLeavesNeitherTargetNorTemporary) {
  const fs::path dir = freshDir("atomic");
  const std::string path = (dir / "out.exr").string();
  EXPECT_THROW(writeAtomically(path,
                               [](const std::string& temp) {
                                 std::ofstream(temp) << "half";
                                 throw std::runtime_error("interrupted");
                               }),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(AtomicWrite, AFailedWriteKeepsThePreviousFile) {
  const fs::path dir = freshDir("keep");
  const std::string path = (dir / "out.txt").string();
  std::ofstream(path) << "previous";
  EXPECT_THROW(writeAtomically(path, [](const std::string&) { throw std::runtime_error("x"); }),
               std::runtime_error);
  std::ifstream in(path);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "previous");
  fs::remove_all(dir);
}

TEST(Exr, UnwritableFolderIsAnErrorNamingTheFile) {
  ImageF img(1, 1, {"Y"});
  try {
    writeExr("/nonexistent-folder/x.exr", img);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.exr"), std::string::npos) << e.what();
  }
}

TEST(Png, WritesAValidFileWithTheSignature) {
  const fs::path dir = freshDir("png");
  const std::string path = (dir / "a.png").string();
  writePng(path, 2, 2, 3, std::vector<unsigned char>(12, 200));
  std::ifstream in(path, std::ios::binary);
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  const unsigned char expected[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_EQ(0, std::memcmp(sig, expected, 8));
  EXPECT_THROW(writePng(path, 2, 2, 3, std::vector<unsigned char>(5)), std::runtime_error);
  fs::remove_all(dir);
}

// The hostile files of tests/fuzz/regressions/exr (tests/fuzz/make_hostile_exr.py says how each
// was made): each is refused, naming the file, without the memory it declares. Before the bounds,
// window-16000.exr (8.7 KB) made the reader allocate 4 GiB and run for 18 s.
TEST(Exr, HostileFilesAreRefusedWithBoundedMemory) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(FOLAR_EXR_REGRESSIONS_DIR)) {
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    try {
      readExr(e.path().string());
      ADD_FAILURE() << e.path() << " was read";
    } catch (const std::runtime_error& err) {
      EXPECT_NE(std::string(err.what()).find(e.path().string()), std::string::npos) << err.what();
    }
    getrusage(RUSAGE_SELF, &after);
    EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 100 * 1024)
        << e.path() << ": peak memory grew by " << after.ru_maxrss - before.ru_maxrss << " KiB";
    ++files;
  }
  EXPECT_GE(files, 8);
}

// A pipe where a file is expected is refused, not read (it could block forever).
TEST(Exr, APipeIsRefusedNotRead) {
  const fs::path dir = freshDir("fifo");
  const std::string fifo = (dir / "table.exr").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(readExr(fifo), std::runtime_error);
  fs::remove_all(dir);
}

// A set of outputs is all or nothing: when one file fails to write, none is put in place and
// no temporary is left; an existing target keeps its bytes.
TEST(OutputFiles, AFailedWriteLeavesNoTargetAndNoTemporary) {
  const fs::path dir = test::freshDir("outputs");
  const std::string exr = (dir / "a.exr").string(), png = (dir / "a.png").string();
  std::ofstream(png) << "previous";
  {
    OutputFiles out({});
    out.claim("--out", exr);
    out.claim("--png", png);
    out.writeExr(exr, ImageF(4, 4, {"R"}));
    EXPECT_THROW(out.writePng(png, 4, 4, 3, std::vector<unsigned char>(5)),
                 std::runtime_error);  // wrong size
  }
  EXPECT_FALSE(fs::exists(exr));
  std::ifstream kept(png);
  std::string text;
  kept >> text;
  EXPECT_EQ(text, "previous");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename() != "a.png";
  EXPECT_EQ(entries, 0) << "a temporary was left behind";
  // Committed: both in place.
  OutputFiles out({});
  out.claim("--out", exr);
  out.claim("--png", png);
  out.writeExr(exr, ImageF(4, 4, {"R"}));
  out.writePng(png, 4, 4, 3, std::vector<unsigned char>(48));
  out.commit();
  EXPECT_TRUE(fs::exists(exr));
  EXPECT_EQ(readExr(exr).width, 4);
  fs::remove_all(dir);
}

// Outputs are refused when they are an input (by name, through a hard or symbolic link) or
// another output, a directory, or empty.
TEST(OutputFiles, AnOutputThatIsAnInputOrAnotherOutputIsRefused) {
  const fs::path dir = test::freshDir("claims");
  const std::string input = (dir / "scene.json").string();
  std::ofstream(input) << "{}";
  fs::create_hard_link(input, dir / "hard.exr");
  fs::create_symlink(input, dir / "soft.exr");
  OutputFiles out({input});
  for (const std::string& bad : {input, (dir / "hard.exr").string(), (dir / "soft.exr").string(),
                                 (dir / "." / "scene.json").string()}) {
    try {
      out.claim("--out", bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("is the input"), std::string::npos) << e.what();
    }
  }
  out.claim("--out", (dir / "x.exr").string());
  EXPECT_THROW(out.claim("--png", (dir / "sub" / ".." / "x.exr").string()),
               InputError);  // the same file again
  EXPECT_THROW(out.claim("--out", ""), InputError);
  EXPECT_THROW(out.claim("--out", dir.string()), InputError);
  fs::remove_all(dir);
}

// A temporary left by a process that died between write and rename is removed by the next write
// of the same file; one of a live process is not.
TEST(AtomicWrite, StaleTemporariesOfDeadProcessesAreRemoved) {
  const fs::path dir = test::freshDir("stale");
  const std::string target = (dir / "t.exr").string();
  // A pid that does not run: the largest pid_t the kernel could not have given out.
  const fs::path dead = dir / ".t.exr.tmp.999999999",
                 live = dir / (".t.exr.tmp." + std::to_string(::getppid()));
  std::ofstream(dead) << "x";
  std::ofstream(live) << "x";
  writeExr(target, ImageF(2, 2, {"R"}));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
