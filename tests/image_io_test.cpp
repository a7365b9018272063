#include "image_io.h"

#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfStringAttribute.h>
#include <gtest/gtest.h>

#include "test_util.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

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
    const size_t src = std::find(img.channelNames.begin(), img.channelNames.end(), back.channelNames[c]) - img.channelNames.begin();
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
  EXPECT_THROW(writeAtomically(path, [](const std::string&) { throw std::runtime_error("x"); }), std::runtime_error);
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

}  // namespace
}  // namespace folar
