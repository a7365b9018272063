// Every correct port passes the port tier on every image of the golden set it renders, checked as a
// porter checks: the port's tool renders each scene file of tests/golden (the realistic image with
// the scene's coloring set to realistic), then `folar compare --manifest --tier port` judges them.
// Each port is one line of kPorts (a command with {scene}, {out} and {tables}); a port that renders
// neither the plus variant nor an eye inside a particle skips those scenes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;

struct PortUnderTest {
  const char* name;
  std::string command;   // {scene}, {out}, {tables} are replaced
  bool plus, eyeInside;  // renders the plus variant / an eye inside a particle
};
const std::string kGl =
    std::string("LP_NUM_THREADS=2 ") + FOLAR_GL_EXE + " render {scene} --out {out} --tables-dir {tables}";
const PortUnderTest kPorts[] = {
    {"GLSL, exact filtering, exact raster", kGl + " --filtering exact --raster exact", false, false},
    {"GLSL, hardware filtering, exact raster", kGl + " --filtering hardware --raster exact", false, false},
    {"GLSL, exact filtering, GL raster", kGl + " --filtering exact --raster gl", false, false},
    {"GLSL, hardware filtering, GL raster", kGl + " --filtering hardware --raster gl", false, false},
};

std::string replaced(std::string s, const std::string& key, const std::string& value) {
  for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  return s;
}
std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PortTierGl, EveryGlslModePassesThePortTierOnEveryGoldenImageItRenders) {
  const fs::path golden(FOLAR_GOLDEN_DIR);
  const fs::path dir = test::freshDir("port_tier_gl");
  const std::string tables = (dir / "tables").string();
  for (const PortUnderTest& port : kPorts) {
    const fs::path out = dir / "out";
    fs::remove_all(out);
    fs::create_directories(out / "scenes");
    std::string images;
    for (const auto& e : fs::directory_iterator(golden)) {
      const std::string name = e.path().stem().string();
      if (e.path().extension() != ".json" || name == "manifest") continue;
      if ((name.find("-plus") != std::string::npos && !port.plus) ||
          (name.find("-inside") != std::string::npos && !port.eyeInside))
        continue;
      const std::string text = bytesOf(e.path());
      std::ofstream(out / "scenes" / (name + ".json")) << text;
      std::ofstream(out / "scenes" / (name + "-realistic.json"))
          << replaced(text, "\"coloring\": \"raw\"", "\"coloring\": \"realistic\"");
      for (const std::string& n : {name, name + "-realistic"}) {
        std::string cmd = replaced(port.command, "{scene}", (out / "scenes" / (n + ".json")).string());
        cmd = replaced(replaced(cmd, "{out}", (out / (n + ".exr")).string()), "{tables}", tables);
        const test::CommandResult r = test::runCommand(cmd);
        ASSERT_EQ(r.exitCode, 0) << port.name << ": " << cmd << "\n" << r.output;
        images += " " + (out / (n + ".exr")).string();
      }
    }
    const test::CommandResult c = test::runCommand(std::string(FOLAR_EXE) + " compare --manifest " +
                                                   (golden / "manifest.json").string() +
                                                   " --tier port --json --tables-dir " + tables + images);
    EXPECT_EQ(c.exitCode, 0) << port.name << "\n" << c.output;
    const size_t start = c.output.find('{');
    ASSERT_NE(start, std::string::npos) << c.output;
    const nlohmann::json j = nlohmann::json::parse(c.output.substr(start));
    double worst = 0;
    std::string where;
    int judged = 0;
    for (const auto& im : j["images"]) {
      ++judged;
      for (const auto& ch : im["channels"])
        if (ch["worstScore"].is_number() && ch["worstScore"].get<double>() > worst)
          worst = ch["worstScore"], where = fs::path(im["image"].get<std::string>()).stem().string() + " " +
                                            ch["name"].get<std::string>();
    }
    EXPECT_GE(judged, 20) << port.name;
    std::printf("[ correct port ] %-40s %d images, worst %.3g of the margin (%s)\n", port.name, judged, worst,
                where.c_str());
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace folar
