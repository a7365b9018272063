// Table files: round trips, and every refusal the loaders promise, each naming file and cause.
#include "lut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ilsm.h"
#include "lsm.h"
#include "raymap.h"
#include "reference_lookup.h"
#include "tables.h"
#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  RaymapParams raymap;
  LsmParams lsm;
  IlsmParams ilsm;
  Fixture() {
    raymap.resolution = 16;
    lsm.resolution = 12;
    ilsm.resolution = 12;
    ilsm.lsm = lsm;
  }
};

void expectRefusal(const std::function<void()>& load, const std::string& path, const std::string& cause) {
  try {
    load();
    ADD_FAILURE() << "loaded although it should refuse: " << cause;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(cause), std::string::npos) << msg;
  }
}

TEST(LutFiles, RoundTripEveryBit) {
  Fixture f;
  const fs::path dir = test::freshDir("lut_roundtrip");
  const RaymapTable r = buildRaymap(f.raymap, {2, nullptr});
  const SigmaSamples some = sigmaSamplesFor({1.0, 3.0}, f.lsm.resolution);
  const LsmTable l = buildLsm(f.lsm, some, {2, nullptr});
  const IlsmTable i = buildIlsm(f.ilsm, some, {2, nullptr});
  saveRaymap((dir / "raymap.exr").string(), r);
  saveLsm((dir / "lsm.exr").string(), l);
  saveIlsm((dir / "ilsm.exr").string(), i);
  const RaymapTable r2 = loadRaymap((dir / "raymap.exr").string(), f.raymap);
  const LsmTable l2 = loadLsm((dir / "lsm.exr").string(), f.lsm, some.indices);
  const IlsmTable i2 = loadIlsm((dir / "ilsm.exr").string(), f.ilsm, some.indices);
  for (size_t c = 0; c < r.channels.size(); ++c)
    ASSERT_EQ(0, std::memcmp(r.channels[c].data(), r2.channels[c].data(), r.channels[c].size() * 4));
  ASSERT_EQ(0, std::memcmp(l.total.data(), l2.total.data(), l.total.size() * 4));
  for (size_t e = 0; e < l.iterates.size(); ++e)
    ASSERT_EQ(0, std::memcmp(l.iterates[e].data(), l2.iterates[e].data(), l.total.size() * 4));
  ASSERT_EQ(0, std::memcmp(i.lnL.data(), i2.lnL.data(), i.lnL.size() * 4));
  EXPECT_EQ(l2.sigma.indices, some.indices);
  EXPECT_EQ(l2.sigma.requested, some.requested);
  EXPECT_DOUBLE_EQ(test::lookup(l2, 1.0, 0.1), test::lookup(l, 1.0, 0.1));
  // The header says what shaped the table.
  Attributes attrs;
  readExr((dir / "lsm.exr").string(), &attrs);
  std::map<std::string, AttributeValue> a(attrs.begin(), attrs.end());
  EXPECT_EQ(a["folar.table"], AttributeValue("lsm"));
  EXPECT_EQ(a["folar.schema"], AttributeValue(2));  // typed: ints and floats, not their text
  EXPECT_EQ(a["lsm.H"], AttributeValue(10));
  EXPECT_EQ(a["lsm.Nc"], AttributeValue(30));
  EXPECT_EQ(a["lsm.rho"], AttributeValue(1.0));
  EXPECT_EQ(a["sigma.requested"], AttributeValue("1,3"));
  EXPECT_EQ(attributeText(a["folar.checksum"]).rfind("fnv1a64:", 0), 0u);
  EXPECT_NE(attributeText(a["folar.generator"]).find("folar "), std::string::npos);
  fs::remove_all(dir);
}

class LutRefusals : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::freshDir("lut_refusals");
    path = (dir / "raymap.exr").string();
    table = buildRaymap(f.raymap, {2, nullptr});
    saveRaymap(path, table);
  }
  void TearDown() override { fs::remove_all(dir); }
  // Writes the table's image with a change, keeping the header.
  void writeModified(const std::function<void(ImageF&)>& change, const Attributes& attrs) {
    Attributes original;
    ImageF img = readExr(path, &original);
    change(img);
    writeExr(path, img, attrs.empty() ? original : attrs);
  }
  Fixture f;
  fs::path dir;
  std::string path;
  RaymapTable table;
};

TEST_F(LutRefusals, MissingFile) {
  const std::string missing = (dir / "nope.exr").string();
  expectRefusal([&] { loadRaymap(missing, f.raymap); }, missing, "does not exist");
}

TEST_F(LutRefusals, TruncatedFile) {
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  expectRefusal([&] { loadRaymap(path, f.raymap); }, path, "cannot read OpenEXR");
}

TEST_F(LutRefusals, NotAnExrFile) {
  std::ofstream(path, std::ios::trunc) << "not an image";
  expectRefusal([&] { loadRaymap(path, f.raymap); }, path, "cannot read OpenEXR");
}

TEST_F(LutRefusals, MissingChannel) {
  writeModified(
      [](ImageF& img) {
        for (size_t c = 0; c < img.channelNames.size(); ++c)
          if (img.channelNames[c] == "g07.r") {
            img.channelNames.erase(img.channelNames.begin() + c);
            img.channels.erase(img.channels.begin() + c);
            break;
          }
      },
      {});
  expectRefusal([&] { loadRaymap(path, f.raymap); }, path, "channel 'g07.r' is missing");
}

TEST_F(LutRefusals, WrongResolution) {
  // The header says 16 but the image is 8 x 8.
  writeModified(
      [](ImageF& img) {
        img.width = img.height = 8;
        for (auto& ch : img.channels) ch.resize(64);
      },
      {});
  expectRefusal([&] { loadRaymap(path, f.raymap); }, path, "image is 8x8, expected 16x16");
}

TEST_F(LutRefusals, ParameterMismatchNamesTheParameter) {
  RaymapParams other = f.raymap;
  other.fog.alpha = 0.5f;
  expectRefusal([&] { loadRaymap(path, other); }, path, "parameter 'fog.alpha' is '1', expected '0.5'");
  other = f.raymap;
  other.resolution = 32;
  expectRefusal([&] { loadRaymap(path, other); }, path,
                "parameter 'raymap.resolution' is '16', expected '32'");
  other = f.raymap;
  other.step = 0.01f;
  expectRefusal([&] { loadRaymap(path, other); }, path, "parameter 'raymap.step'");
}

TEST_F(LutRefusals, WrongTableKindAndSchema) {
  LsmParams lsm;
  expectRefusal([&] { loadLsm(path, lsm, {}); }, path, "parameter 'folar.table' is 'raymap', expected 'lsm'");
  Attributes attrs = describe(f.raymap);
  for (auto& kv : attrs)
    if (kv.first == "folar.schema") kv.second = 1;
  writeModified([](ImageF&) {}, attrs);
  expectRefusal([&] { loadRaymap(path, f.raymap); }, path, "parameter 'folar.schema' is '1', expected '2'");
}

TEST_F(LutRefusals, NonFiniteValue) {
  writeModified([](ImageF& img) { img.channels[3][5 * 16 + 9] = NAN; }, {});
  expectRefusal([&] { loadRaymap(path, f.raymap); }, path, "non-finite value at column 9, row 5");
}

// A file whose header is intact but whose data changed after it was written (tau times 10) is
// refused by its checksum; without the checksum it would load and render wrong.
TEST_F(LutRefusals, DataChangedUnderAnIntactHeaderFailsItsChecksum) {
  writeModified(
      [](ImageF& img) {
        for (float& v : img.channels[0]) v *= 10.0f;
      },
      {});
  expectRefusal([&] { loadRaymap(path, f.raymap); }, path, "does not match its checksum");
  // An untouched rewrite of the same data keeps it loadable.
  saveRaymap(path, table);
  EXPECT_NO_THROW(loadRaymap(path, f.raymap));
}

TEST_F(LutRefusals, DensitySampleNotBuilt) {
  const std::string lsmPath = (dir / "lsm.exr").string();
  const SigmaSamples some = sigmaSamplesFor({1.0}, f.lsm.resolution);
  saveLsm(lsmPath, buildLsm(f.lsm, some, {1, nullptr}));
  const SigmaSamples other = sigmaSamplesFor({50.0}, f.lsm.resolution);
  expectRefusal([&] { loadLsm(lsmPath, f.lsm, other.indices); }, lsmPath, "is not in this table");
}

TEST(SigmaSamples, BracketTheDensityCoordinate) {
  // v(1) = 0.5: index 127.5 at N = 256 -> samples 127 and 128.
  EXPECT_EQ(sigmaSamplesFor({1.0}, 256).indices, (std::vector<int>{127, 128}));
  EXPECT_EQ(sigmaSamplesFor({0.01}, 256).indices, (std::vector<int>{0}));
  EXPECT_EQ(sigmaSamplesFor({100.0}, 256).indices, (std::vector<int>{255}));
  EXPECT_EQ(sigmaSamplesFor({1.0, 1.0, 100.0}, 256).indices, (std::vector<int>{127, 128, 255}));
  EXPECT_EQ(sigmaSamplesFor({}, 4).indices, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_THROW(sigmaSamplesFor({0.001}, 256), std::invalid_argument);
  EXPECT_THROW(sigmaSamplesFor({NAN}, 256), std::invalid_argument);
}

TEST(LutAxes, MappingsAndInverses) {
  EXPECT_DOUBLE_EQ(lut::axisX(0.5), 1.0);
  EXPECT_DOUBLE_EQ(lut::axisSigma(0.5), 1.0);
  EXPECT_NEAR(lut::coordOfX(lut::axisX(0.3)), 0.3, 1e-15);
  EXPECT_NEAR(lut::coordOfSigma(lut::axisSigma(0.7)), 0.7, 1e-15);
  EXPECT_EQ(lut::sampleT(0, 32), 0.0);
  EXPECT_EQ(lut::sampleT(31, 32), 1.0);
  const double samples[] = {1, 3, 7};
  EXPECT_EQ(lut::interpolate(samples, 3, -1.0), 1.0);
  EXPECT_EQ(lut::interpolate(samples, 3, 0.25), 2.0);
  EXPECT_EQ(lut::interpolate(samples, 3, 0.75), 5.0);
  EXPECT_EQ(lut::interpolate(samples, 3, 2.0), 7.0);
  EXPECT_EQ(lut::interpolate(samples, 3, -INFINITY), 1.0);  // x = 0 reads the first sample
}

TEST(TableCache, SecondRunReusesAndAChangedDensityRebuildsOnlyItsTables) {
  const fs::path dir = test::freshDir("cache");
  TableRequest request;
  request.raymap.resolution = 16;
  request.lsm.resolution = 12;
  request.ilsm.resolution = 12;
  request.sigmas = {1.0};
  request.threads = 2;
  request.quiet = true;
  std::ostringstream log1, log2, log3, log4;
  const TableSet first = ensureTables(dir.string(), request, log1);
  EXPECT_FALSE(first.raymapReused || first.lsmReused || first.ilsmReused) << log1.str();
  const TableSet second = ensureTables(dir.string(), request, log2);
  EXPECT_TRUE(second.raymapReused && second.lsmReused && second.ilsmReused) << log2.str();
  EXPECT_NE(log2.str().find("reusing light scattering model"), std::string::npos) << log2.str();
  EXPECT_EQ(0, std::memcmp(first.ilsm.lnL.data(), second.ilsm.lnL.data(), first.ilsm.lnL.size() * 4));
  request.sigmas = {4.0};
  const TableSet third = ensureTables(dir.string(), request, log3);
  EXPECT_TRUE(third.raymapReused);
  EXPECT_FALSE(third.lsmReused || third.ilsmReused);
  EXPECT_NE(third.lsmPath, first.lsmPath);
  // A damaged cached file is rebuilt, and the log says why.
  fs::resize_file(third.lsmPath, 100);
  const TableSet fourth = ensureTables(dir.string(), request, log4);
  EXPECT_FALSE(fourth.lsmReused);
  EXPECT_NE(log4.str().find("unusable"), std::string::npos) << log4.str();
  // No temporary files are left behind.
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
