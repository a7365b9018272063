// The Python reader (examples/python/folar_tables.py, written from docs/lut-format.md alone)
// samples the tables as folar's C++ samplers do: random points of each table through both, within
// float precision (1e-4 relative; the C++ samplers work in float, the reader in double).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "lut_sampling.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;

TEST(PythonReader, SamplesEveryTableAsTheCppSamplersDo) {
  const fs::path dir = test::freshDir("python_reader");
  const test::TestTables t = test::buildTestTables(32, 24);
  const std::string raymapPath = (dir / "raymap.exr").string(), lsmPath = (dir / "lsm.exr").string(),
                    ilsmPath = (dir / "ilsm.exr").string(), points = (dir / "points.csv").string();
  saveRaymap(raymapPath, t.raymap);
  saveLsm(lsmPath, t.lsm);
  saveIlsm(ilsmPath, t.ilsm);
  const RaymapSampler raymap(t.raymap);
  const LsmSampler lsm(t.lsm, 1.0);
  const IlsmSampler ilsm(t.ilsm, 1.0);
  test::Random rng(77);
  std::ofstream csv(points);
  csv.precision(9);
  csv << "kind,a,b,c,value\n";
  for (int i = 0; i < 600; ++i) {
    const int group = static_cast<int>(rng.bits() % 12);
    const float a = rng.uniform(-1.4f, 1.4f), b = rng.uniform(-1.4f, 1.4f);
    csv << "raymap," << group << "," << a << "," << b << "," << raymap.sample<float>(group, a, b).tau << "\n";
    const float x = std::exp(rng.uniform(-11.0f, 3.0f));
    csv << "lsm," << x << ",0,0," << lsm.radiance(x) << "\n";
    const float mu = rng.uniform(-1.0f, 1.0f) * std::exp(rng.uniform(-12.0f, 2.0f));
    csv << "ilsm," << x << "," << mu << ",0," << ilsm.integrated(x, mu) << "\n";
  }
  csv.close();
  const test::CommandResult r =
      test::runCommand("/usr/bin/python3 " + std::string(FOLAR_PYTHON_READER) + " check " + raymapPath + " " +
                       lsmPath + " " + ilsmPath + " 1 " + points);
  EXPECT_EQ(r.exitCode, 0)
      << r.output
      << "\n(the reader needs Debian's python3-openimageio and python3-numpy: bash .ci/setup installs them)";
  EXPECT_NE(r.output.find("1800 samples"), std::string::npos) << r.output;
  std::printf("%s", r.output.c_str());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
