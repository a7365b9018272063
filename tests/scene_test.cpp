// Scene files: the shipped scenes parse, and every malformed case is refused by `folar render`
// with the file, the JSON path and the allowed values, and no output file.
#include "scene.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "test_util.h"

namespace folar {
namespace {

namespace fs = std::filesystem;

const char* kGood = R"({
  "camera": {"position": [0, 1.472, 0.910], "direction": [0, -0.851, -0.526], "up": [0, -0.526, -0.851],
             "fov_y_deg": 60, "width": 32, "height": 32},
  "fog": {"sigma": 1.0, "alpha": 1.0, "s0": 1.0, "v0": [0, 0, 0], "intensity": 1.0,
          "color": [0.8, 0.8, 0.8], "opacity": 1.0},
  "laser": {"origin": [-0.310, -0.252, 0], "direction": [0, 0, 1], "color": [1, 0.1, 0.1]},
  "particles": [{"center": [0, 0, 0], "size": 2.0}],
  "coloring": "raw",
  "tables": {"raymap_res": 16, "lsm_res": 12, "ilsm_res": 12}
})";

TEST(Scene, ShippedScenesParse) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(FOLAR_SCENES_DIR)) {
    if (e.path().extension() != ".json") continue;
    const Scene s = loadScene(e.path().string());
    EXPECT_FALSE(s.particles.empty()) << e.path();
    ++count;
  }
  EXPECT_GE(count, 20);
}

// A folder, or a pipe, given as the scene is refused by name before anything is read.
TEST(Scene, ADirectoryIsRefusedAsNotASceneFile) {
  const fs::path dir = test::freshDir("scene_dir");
  try {
    loadScene(dir.string());
    FAIL() << "a directory was read as a scene";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// Messages never echo a control character from the file (a terminal escape in a key).
TEST(Scene, MessagesEscapeControlCharactersFromTheFile) {
  std::string text = kGood;
  text.replace(text.find("\"coloring\""), 10, "\"\\u001b]0;pwned\\u0007\": 1, \"coloring\"");
  try {
    parseScene(text, "esc.json");
    FAIL() << "an unknown key was accepted";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\x1b'), std::string::npos) << m;
    EXPECT_EQ(m.find('\x07'), std::string::npos) << m;
    EXPECT_NE(m.find("\\x1b]0;pwned\\x07"), std::string::npos) << m;
  }
}

TEST(Scene, ParsesEveryFieldAndTargetReplacesDirection) {
  const Scene s = parseScene(kGood, "good.json");
  EXPECT_EQ(s.width, 32);
  EXPECT_DOUBLE_EQ(s.sigma, 1.0);
  EXPECT_NEAR(s.camera.up.y, 0.5258, 1e-4);
  EXPECT_EQ(s.tables.raymap, 16);
  std::string withTarget = kGood;
  withTarget.replace(withTarget.find("\"direction\": [0, -0.851, -0.526]"), 32,
                     "\"target\": [0, 0, 0]           ");
  const Scene t = parseScene(withTarget, "target.json");
  EXPECT_NEAR(t.camera.forward.y, -1.472 / std::sqrt(1.472 * 1.472 + 0.910 * 0.910), 1e-6);
}

// "tables": "auto", or no "tables" section, leaves the resolutions to the renderer
// (precompute/table_sizing.h); a section with numbers is kept as written, missing keys taking the
// thesis's values; anything else is refused at /tables.
TEST(Scene, TablesAutoOrAbsentAreAutomaticAndExplicitNumbersAreKept) {
  const Scene explicitTables = parseScene(kGood, "explicit.json");
  EXPECT_FALSE(explicitTables.tables.automatic);
  EXPECT_EQ(explicitTables.tables.raymap, 16);
  EXPECT_EQ(explicitTables.tables.lsm, 12);
  EXPECT_EQ(explicitTables.tables.ilsm, 12);
  std::string text = kGood;
  const std::string section = R"("tables": {"raymap_res": 16, "lsm_res": 12, "ilsm_res": 12})";
  const size_t at = text.find(section);
  ASSERT_NE(at, std::string::npos);
  std::string autoText = text, absent = text, partial = text, bad = text;
  autoText.replace(at, section.size(), R"("tables": "auto")");
  EXPECT_TRUE(parseScene(autoText, "auto.json").tables.automatic);
  const size_t comma = text.rfind(',', at);  // the comma before the section goes too
  absent.replace(comma, at + section.size() - comma, "");
  EXPECT_TRUE(parseScene(absent, "absent.json").tables.automatic);
  partial.replace(at, section.size(), R"("tables": {"raymap_res": 64})");
  const Scene p = parseScene(partial, "partial.json");
  EXPECT_FALSE(p.tables.automatic);
  EXPECT_EQ(p.tables.raymap, 64);
  EXPECT_EQ(p.tables.lsm, 256);
  EXPECT_EQ(p.tables.ilsm, 256);
  bad.replace(at, section.size(), R"("tables": "big")");
  try {
    parseScene(bad, "bad.json");
    FAIL() << "\"tables\": \"big\" was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: /tables: expected \"auto\""), std::string::npos)
        << e.what();
  }
  // A scene made in code keeps the thesis's tables.
  EXPECT_FALSE(Scene{}.tables.automatic);
  EXPECT_EQ(Scene{}.tables.raymap, 512);
}

// folar.variant: "thesis" unless a file says "plus"; the thesis variant's settings stay readable
// beside "thesis".
TEST(Scene, FolarVariantIsThesisByDefaultAndPlusOnRequest) {
  EXPECT_EQ(parseScene(kGood, "good.json").folar.variant, FolarVariant::Thesis);
  auto withFolar = [](const std::string& folar) {
    std::string text = kGood;
    text.replace(text.find("\"coloring\": \"raw\""), 17, "\"coloring\": \"raw\", \"folar\": " + folar);
    return parseScene(text, "folar.json").folar;
  };
  EXPECT_EQ(withFolar("{\"variant\": \"plus\"}").variant, FolarVariant::Plus);
  const FolarSettings t = withFolar("{\"variant\": \"thesis\", \"midpoint\": \"exact\"}");
  EXPECT_EQ(t.variant, FolarVariant::Thesis);
  EXPECT_EQ(t.midpoint, MidpointMode::Exact);
}

// kGood with a stereo section.
Scene withStereo(const std::string& stereo) {
  std::string text = kGood;
  text.replace(text.find("\"coloring\": \"raw\""), 17, "\"coloring\": \"raw\", \"stereo\": " + stereo);
  return parseScene(text, "stereo.json");
}

TEST(Scene, StereoSectionDefaultsMirroringPresetAndSquarePixels) {
  EXPECT_FALSE(parseScene(kGood, "mono.json").stereo.has_value());
  const Scene d = withStereo("{}");
  ASSERT_TRUE(d.stereo.has_value());
  EXPECT_EQ(d.stereo->ipd, 0.064);
  EXPECT_FALSE(d.stereo->fovLeft.has_value());
  EXPECT_EQ(d.stereo->width, 32);  // the camera's
  EXPECT_EQ(d.stereo->height, 32);
  EXPECT_EQ(d.stereo->facing, BillboardFacing::Center);
  // One set of angles is the left eye's; the right eye mirrors it. The width follows the
  // frustum's aspect for square pixels: 64 * (tan 45 + tan 40) / (tan 45 + tan 45) = 58.85.
  const Scene m =
      withStereo(R"({"ipd": 0.07, "fov_deg": {"left": 45, "right": 40, "up": 45, "down": 45}, "height": 64,
                                 "billboard_facing": "eye"})");
  EXPECT_EQ(m.stereo->fovLeft->left, 45);
  EXPECT_EQ(m.stereo->fovLeft->right, 40);
  EXPECT_EQ(m.stereo->fovRight->left, 40);
  EXPECT_EQ(m.stereo->fovRight->right, 45);
  EXPECT_EQ(m.stereo->width, 59);
  EXPECT_EQ(m.stereo->height, 64);
  EXPECT_EQ(m.stereo->facing, BillboardFacing::Eye);
  const Scene h = withStereo(R"({"fov_deg": "headset", "width": 100})");
  EXPECT_EQ(h.stereo->fovLeft->left, kHeadsetFovLeftEye.left);
  EXPECT_EQ(h.stereo->fovRight->left, kHeadsetFovLeftEye.right);
  EXPECT_EQ(h.stereo->width, 100);
  const Scene e = withStereo(R"({"fov_deg": {"left_eye": {"left": 50, "right": 40, "up": 40, "down": 40},
                                            "right_eye": {"left": 30, "right": 30, "up": 20, "down": 60}}})");
  EXPECT_EQ(e.stereo->fovRight->down, 60);
  EXPECT_EQ(e.stereo->fovLeft->left, 50);
}

struct BadScene {
  const char* name;
  const char* find;     // text of kGood to replace
  const char* replace;  // with this
  const char* path;     // JSON path the message must name
  const char* allowed;  // and this allowed range or values
};

class SceneRefusal : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneRefusal, RenderExitsNonZeroNamingFilePathAndRangeAndWritesNothing) {
  const BadScene& c = GetParam();
  std::string text = kGood;
  const size_t at = text.find(c.find);
  ASSERT_NE(at, std::string::npos) << c.find;
  text.replace(at, std::string(c.find).size(), c.replace);
  const fs::path dir = test::freshDir(std::string("scene_") + c.name);
  const std::string scenePath = (dir / "bad.json").string();
  std::ofstream(scenePath) << text;
  const test::CommandResult r = test::runCommand(
      std::string(FOLAR_EXE) + " render " + scenePath + " --out " + (dir / "out.exr").string() + " --png " +
      (dir / "out.png").string() + " --tables-dir " + (dir / "tables").string());
  const std::string& out = r.output;
  EXPECT_NE(r.exitCode, 0) << out;
  EXPECT_NE(out.find(scenePath), std::string::npos) << out;
  EXPECT_NE(out.find(c.path), std::string::npos) << out;
  EXPECT_NE(out.find(c.allowed), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out.exr"));
  EXPECT_FALSE(fs::exists(dir / "out.png"));
  EXPECT_FALSE(fs::exists(dir / "tables"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, SceneRefusal,
    ::testing::Values(
        BadScene{"UnknownKey", "\"coloring\": \"raw\"", "\"colour\": \"raw\"", "/colour",
                 "allowed keys here"},
        BadScene{"UnknownNestedKey", "\"opacity\": 1.0", "\"opacity\": 1.0, \"density\": 2", "/fog/density",
                 "allowed keys"},
        BadScene{"WrongType", "\"sigma\": 1.0", "\"sigma\": \"thick\"", "/fog/sigma", "[0.01, 100]"},
        BadScene{"WrongVectorLength", "\"origin\": [-0.310, -0.252, 0]", "\"origin\": [-0.310, -0.252]",
                 "/laser/origin", "array of 3 numbers"},
        // JSON cannot spell inf or NaN; an overflowing literal is the non-finite case (the parser
        // reports the token, not a JSON path).
        BadScene{"NonFiniteNumber", "\"s0\": 1.0", "\"s0\": 1e999", "'1e999'", "must be a finite double"},
        BadScene{"ZeroDirection", "\"direction\": [0, 0, 1]", "\"direction\": [0, 0, 0]", "/laser/direction",
                 "zero vector"},
        BadScene{"UpParallelToView", "\"up\": [0, -0.526, -0.851]", "\"up\": [0, -1.702, -1.052]",
                 "/camera/up", "parallel"},
        BadScene{"SizeOutOfRange", "\"size\": 2.0", "\"size\": -1", "/particles/0/size", "[0.0001, 10000]"},
        BadScene{"ResolutionOutOfRange", "\"width\": 32", "\"width\": 0", "/camera/width", "[1, 8192]"},
        BadScene{"DensityOutOfRange", "\"sigma\": 1.0", "\"sigma\": 500", "/fog/sigma", "[0.01, 100]"},
        BadScene{"NoParticles", "[{\"center\": [0, 0, 0], \"size\": 2.0}]", "[]", "/particles",
                 "1 to 100000"},
        BadScene{"BadColoring", "\"coloring\": \"raw\"", "\"coloring\": \"fancy\"", "/coloring",
                 "\"realistic\""},
        BadScene{"BadFolarSetting", "\"coloring\": \"raw\"", "\"folar\": {\"midpoint\": \"centre\"}",
                 "/folar/midpoint", "\"exact\""},
        BadScene{"BadFolarVariant", "\"coloring\": \"raw\"", "\"folar\": {\"variant\": \"best\"}",
                 "/folar/variant", "\"thesis\", \"plus\""},
        BadScene{"PlusVariantWithAThesisSetting", "\"coloring\": \"raw\"",
                 "\"folar\": {\"variant\": \"plus\", \"attenuation\": \"thesis\"}", "/folar/attenuation",
                 "variant \"thesis\" only"},
        BadScene{"MissingRequiredKey", "\"sigma\": 1.0, ", "", "/fog/sigma", "required"},
        BadScene{"NotJson", "\"coloring\": \"raw\"", "\"coloring\": raw", "bad.json", "not valid JSON"},
        BadScene{"StereoNegativeIpd", "\"coloring\": \"raw\"",
                 "\"coloring\": \"raw\", \"stereo\": {\"ipd\": -0.064}", "/stereo/ipd", "[0, 10]"},
        BadScene{"StereoFovNotAFrustum", "\"coloring\": \"raw\"",
                 "\"coloring\": \"raw\", \"stereo\": {\"fov_deg\": {\"left\": -30, \"right\": 20, \"up\": "
                 "45, \"down\": 45}}",
                 "/stereo/fov_deg", "left + right >= 1"},
        BadScene{"StereoFovUpDownNotAFrustum", "\"coloring\": \"raw\"",
                 "\"coloring\": \"raw\", \"stereo\": {\"fov_deg\": {\"left_eye\": {\"left\": 45, \"right\": "
                 "40, \"up\": 45, "
                 "\"down\": 45}, \"right_eye\": {\"left\": 40, \"right\": 45, \"up\": -20, \"down\": 10}}}",
                 "/stereo/fov_deg/right_eye", "up + down >= 1"},
        BadScene{"StereoFovAngleOutOfRange", "\"coloring\": \"raw\"",
                 "\"coloring\": \"raw\", \"stereo\": {\"fov_deg\": {\"left\": 45, \"right\": 40, \"up\": 95, "
                 "\"down\": 45}}",
                 "/stereo/fov_deg/up", "[-89, 89]"},
        BadScene{
            "StereoFovMissingAngle", "\"coloring\": \"raw\"",
            "\"coloring\": \"raw\", \"stereo\": {\"fov_deg\": {\"left\": 45, \"right\": 40, \"up\": 45}}",
            "/stereo/fov_deg/down", "required"},
        BadScene{"StereoNonFinite", "\"coloring\": \"raw\"",
                 "\"coloring\": \"raw\", \"stereo\": {\"ipd\": 1e999}", "'1e999'", "must be a finite double"},
        BadScene{"StereoBadFacing", "\"coloring\": \"raw\"",
                 "\"coloring\": \"raw\", \"stereo\": {\"billboard_facing\": \"camera\"}",
                 "/stereo/billboard_facing", "\"center\", \"eye\""},
        BadScene{"StereoUnknownKey", "\"coloring\": \"raw\"",
                 "\"coloring\": \"raw\", \"stereo\": {\"ipd_mm\": 64}", "/stereo/ipd_mm", "allowed keys"},
        BadScene{"DuplicateKey", "\"sigma\": 1.0", "\"sigma\": 5.0, \"sigma\": 1.0", "/fog", "at most once"},
        BadScene{"DuplicateKeyInAnArray", "\"size\": 2.0", "\"size\": 2.0, \"size\": 1.0", "/particles/0",
                 "at most once"},
        BadScene{"LaserDirectionUnderflows", "\"direction\": [0, 0, 1]", "\"direction\": [0, 0, 1e-200]",
                 "/laser/direction", "too short"},
        BadScene{"CameraDirectionUnderflows", "\"direction\": [0, -0.851, -0.526]",
                 "\"direction\": [0, 0, 1e-200]", "/camera/direction", "too short"},
        BadScene{"WidthBeyondInt64", "\"width\": 32", "\"width\": 18446744073709551615", "/camera/width",
                 "value 18446744073709551615 outside the allowed range [1, 8192]"},
        BadScene{"KeyWithATerminalEscape", "\"coloring\": \"raw\"",
                 "\"\\u001b[31m\": 1, \"coloring\": \"raw\"", "/\\x1b[31m", "unknown key"},
        BadScene{"StereoBadPreset", "\"coloring\": \"raw\"",
                 "\"coloring\": \"raw\", \"stereo\": {\"fov_deg\": \"wide\"}", "/stereo/fov_deg",
                 "\"headset\""}),
    [](const ::testing::TestParamInfo<BadScene>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace folar
