#include "scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "input_limits.h"
#include "printable.h"

namespace folar {

namespace {

using nlohmann::json;

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

constexpr double kCoordLimit = limits::kCoordinate;

// Walks a JSON document, checking types, ranges and keys, with the JSON path in every message.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw SceneError(file_ + ": " + (where.empty() ? "/" : where) + ": " + what);
  }

  const json& object(const json& j, const std::string& where, const std::set<std::string>& allowed) const {
    if (!j.is_object()) fail(where, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!allowed.count(it.key())) {
        std::string list;
        for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
        fail(where + "/" + printable(it.key()), "unknown key; allowed keys here: " + list);
      }
    return j;
  }

  double number(const json& j, const std::string& where, double lo, double hi) const {
    if (!j.is_number())
      fail(where, "expected a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(where, "value " + formatNumber(v) + " outside the allowed range [" + formatNumber(lo) + ", " +
                      formatNumber(hi) + "]");
    return v;
  }

  double number(const json& j, const std::string& where, limits::Range<double> range) const {
    return number(j, where, range.lo, range.hi);
  }

  int integer(const json& j, const std::string& where, limits::Range<int> range) const {
    return integer(j, where, range.lo, range.hi);
  }

  int integer(const json& j, const std::string& where, int lo, int hi) const {
    if (!j.is_number_integer())
      fail(where, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    // Above the largest signed 64-bit value the number is unsigned: compare it as such.
    if (j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(hi))
      fail(where, "value " + j.dump() + " outside the allowed range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
    const auto v = j.get<long long>();
    if (v < lo || v > hi)
      fail(where, "value " + std::to_string(v) + " outside the allowed range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
    return static_cast<int>(v);
  }

  Vec3d vec3(const json& j, const std::string& where, double lo, double hi, bool nonZero) const {
    if (!j.is_array() || j.size() != 3) fail(where, "expected an array of 3 numbers");
    const Vec3d v{number(j[0], where + "/0", lo, hi), number(j[1], where + "/1", lo, hi),
                  number(j[2], where + "/2", lo, hi)};
    if (nonZero && !(v.x != 0 || v.y != 0 || v.z != 0)) fail(where, "must not be the zero vector");
    return v;
  }

  // A direction: a non-zero vector whose length is a positive finite double (so that it can be
  // normalised: components such as 1e-200 square to 0).
  Vec3d direction(const json& j, const std::string& where) const {
    const Vec3d v = vec3(j, where, -kCoordLimit, kCoordLimit, true);
    if (!(length(v) > 0))
      fail(where,
           "too short to give a direction (its length underflows to 0); allowed: components whose squares do "
           "not all underflow, e.g. magnitudes above 1e-150");
    return v;
  }

  std::string choice(const json& j, const std::string& where, const std::vector<std::string>& allowed) const {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    if (!j.is_string()) fail(where, "expected one of " + list);
    const std::string v = j.get<std::string>();
    for (const auto& a : allowed)
      if (v == a) return v;
    fail(where, "\"" + printable(v) + "\" is not one of " + list);
  }

  const json& required(const json& j, const std::string& key, const std::string& where) const {
    if (!j.contains(key)) fail(where + "/" + key, "required key is missing");
    return j.at(key);
  }

 private:
  std::string file_;
};

Vec3f toFloat(const Vec3d& v) { return {float(v.x), float(v.y), float(v.z)}; }

EyeFov parseFov(const Reader& r, const json& j, const std::string& where) {
  r.object(j, where, {"left", "right", "up", "down"});
  EyeFov f;
  f.left = r.number(r.required(j, "left", where), where + "/left", limits::kFovAngleDeg);
  f.right = r.number(r.required(j, "right", where), where + "/right", limits::kFovAngleDeg);
  f.up = r.number(r.required(j, "up", where), where + "/up", limits::kFovAngleDeg);
  f.down = r.number(r.required(j, "down", where), where + "/down", limits::kFovAngleDeg);
  if (!(f.left + f.right >= 1))
    r.fail(where, "left + right = " + formatNumber(f.left + f.right) +
                      " degrees does not form a frustum; allowed: left + right >= 1 (each angle in " +
                      limits::kFovAngleDeg.text() + ")");
  if (!(f.up + f.down >= 1))
    r.fail(where, "up + down = " + formatNumber(f.up + f.down) +
                      " degrees does not form a frustum; allowed: up + down >= 1 (each angle in " +
                      limits::kFovAngleDeg.text() + ")");
  return f;
}

StereoParams parseStereo(const Reader& r, const json& j, const Scene& s) {
  r.object(j, "/stereo", {"ipd", "fov_deg", "width", "height", "billboard_facing"});
  StereoParams st;
  if (j.contains("ipd")) st.ipd = r.number(j["ipd"], "/stereo/ipd", limits::kIpd);
  if (j.contains("fov_deg")) {
    const json& f = j["fov_deg"];
    if (f.is_string()) {
      if (r.choice(f, "/stereo/fov_deg", {"headset"}) == "headset") st.fovLeft = kHeadsetFovLeftEye;
      st.fovRight = mirrored(*st.fovLeft);
    } else if (f.is_object() && (f.contains("left_eye") || f.contains("right_eye"))) {
      r.object(f, "/stereo/fov_deg", {"left_eye", "right_eye"});
      st.fovLeft = parseFov(r, r.required(f, "left_eye", "/stereo/fov_deg"), "/stereo/fov_deg/left_eye");
      st.fovRight = parseFov(r, r.required(f, "right_eye", "/stereo/fov_deg"), "/stereo/fov_deg/right_eye");
    } else {
      if (!f.is_object())
        r.fail("/stereo/fov_deg",
               "expected \"headset\", {left, right, up, down} (the left eye's; the right eye mirrors it) "
               "or {left_eye: {...}, right_eye: {...}}");
      st.fovLeft = parseFov(r, f, "/stereo/fov_deg");
      st.fovRight = mirrored(*st.fovLeft);
    }
  }
  st.height = j.contains("height") ? r.integer(j["height"], "/stereo/height", limits::kImageSize) : s.height;
  if (j.contains("width")) {
    st.width = r.integer(j["width"], "/stereo/width", limits::kImageSize);
  } else if (st.fovLeft) {
    // Square pixels: the width follows the left eye's frustum aspect.
    const double w = std::max(1.0, std::round(st.height * fovTangents(*st.fovLeft).aspect()));
    if (w > limits::kImageSize.hi)
      r.fail("/stereo/height", "the square-pixel width " + formatNumber(w) +
                                   " of this field of view exceeds " + std::to_string(limits::kImageSize.hi) +
                                   "; give /stereo/width (allowed " + limits::kImageSize.text() +
                                   ") or a smaller height");
    st.width = static_cast<int>(w);
  } else {
    st.width = s.width;
  }
  if (j.contains("billboard_facing"))
    st.facing = r.choice(j["billboard_facing"], "/stereo/billboard_facing", {"center", "eye"}) == "eye"
                    ? BillboardFacing::Eye
                    : BillboardFacing::Center;
  return st;
}

}  // namespace

FovTangents fovTangents(const EyeFov& fov) {
  constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
  return {std::tan(fov.left * kRadiansPerDegree), std::tan(fov.right * kRadiansPerDegree),
          std::tan(fov.up * kRadiansPerDegree), std::tan(fov.down * kRadiansPerDegree)};
}

Scene parseScene(const std::string& text, const std::string& path) {
  json root;
  // Strict: a key given twice in one object is refused (JSON parsers differ on which one wins).
  struct Frame {
    bool array;
    int index = -1;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> frames;
  auto pointer = [&] {
    std::string p;
    for (const Frame& f : frames)
      p += f.array ? (f.index >= 0 ? "/" + std::to_string(f.index) : "")
                   : (f.key.empty() ? "" : "/" + printable(f.key));
    return p;
  };
  auto visit = [&](int, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    if (!frames.empty() && frames.back().array &&
        (event == E::value || event == E::object_start || event == E::array_start))
      ++frames.back().index;
    if (event == E::object_start) frames.push_back(Frame{false, -1, {}, {}});
    if (event == E::array_start) frames.push_back(Frame{true, -1, {}, {}});
    if (event == E::object_end || event == E::array_end) frames.pop_back();
    if (event == E::key) {
      Frame& f = frames.back();
      const std::string key = parsed.get<std::string>();
      if (!f.keys.insert(key).second) {
        f.key.clear();
        throw SceneError(path + ": " + (pointer().empty() ? "/" : pointer()) + ": key \"" + printable(key) +
                         "\" appears twice; allowed: each key at most once per object");
      }
      f.key = key;
    }
    return true;
  };
  try {
    root = json::parse(text, visit);
  } catch (const json::out_of_range& e) {
    // JSON has no infinities or NaN: a non-finite number can only be one that overflows a double.
    throw SceneError(path + ": a number is not finite (" + std::string(e.what()) +
                     "); every number must be a finite double");
  } catch (const json::exception& e) {
    throw SceneError(path + ": not valid JSON: " + e.what());
  }
  const Reader r(path);
  Scene s;
  s.path = path;
  r.object(root, "",
           {"camera", "fog", "laser", "particles", "coloring", "folar", "background", "tables", "stereo"});

  // camera
  const json& cam =
      r.object(r.required(root, "camera", ""), "/camera",
               {"position", "direction", "target", "up", "fov_y_deg", "width", "height", "near"});
  const Vec3d position =
      r.vec3(r.required(cam, "position", "/camera"), "/camera/position", -kCoordLimit, kCoordLimit, false);
  Vec3d direction;
  if (cam.contains("direction") == cam.contains("target"))
    r.fail("/camera", "give exactly one of \"direction\" and \"target\"");
  if (cam.contains("direction")) {
    direction = r.direction(cam["direction"], "/camera/direction");
  } else {
    direction = r.vec3(cam["target"], "/camera/target", -kCoordLimit, kCoordLimit, false) - position;
    if (!(length(direction) > 0)) r.fail("/camera/target", "equals (or is too close to) the camera position");
  }
  const Vec3d up = r.direction(r.required(cam, "up", "/camera"), "/camera/up");
  try {
    s.camera = makeCameraBasis(position, direction, up);
  } catch (const InputError& e) {
    // The position is in range and both vectors have a length: what is left is the hint's angle.
    r.fail("/camera/up", e.what());
  }
  if (cam.contains("fov_y_deg"))
    s.fovYDeg = r.number(cam["fov_y_deg"], "/camera/fov_y_deg", limits::kFovYDeg);
  if (cam.contains("width")) s.width = r.integer(cam["width"], "/camera/width", limits::kImageSize);
  if (cam.contains("height")) s.height = r.integer(cam["height"], "/camera/height", limits::kImageSize);
  if (cam.contains("near")) s.nearPlane = r.number(cam["near"], "/camera/near", limits::kNearPlane);

  // fog
  const json& fog = r.object(r.required(root, "fog", ""), "/fog",
                             {"sigma", "alpha", "s0", "v0", "intensity", "color", "opacity"});
  s.sigma = r.number(r.required(fog, "sigma", "/fog"), "/fog/sigma", limits::kSigma);
  if (fog.contains("alpha")) s.fog.alpha = float(r.number(fog["alpha"], "/fog/alpha", limits::kNoiseAlpha));
  if (fog.contains("s0")) s.fog.s0 = float(r.number(fog["s0"], "/fog/s0", limits::kNoiseScale));
  if (fog.contains("v0"))
    s.fog.v0 = toFloat(r.vec3(fog["v0"], "/fog/v0", limits::kNoiseOffset.lo, limits::kNoiseOffset.hi, false));
  if (fog.contains("intensity"))
    s.fog.intensity = float(r.number(fog["intensity"], "/fog/intensity", limits::kIntensity));
  if (fog.contains("color")) s.realistic.fogColor = toFloat(r.vec3(fog["color"], "/fog/color", 0, 1, false));
  if (fog.contains("opacity")) s.realistic.fogOpacity = float(r.number(fog["opacity"], "/fog/opacity", 0, 1));

  // laser
  const json& laser = r.object(r.required(root, "laser", ""), "/laser", {"origin", "direction", "color"});
  const Vec3d origin =
      r.vec3(r.required(laser, "origin", "/laser"), "/laser/origin", -kCoordLimit, kCoordLimit, false);
  const Vec3d dir = r.direction(r.required(laser, "direction", "/laser"), "/laser/direction");
  try {
    s.laser = makeLaserFrame(origin, dir);
  } catch (const InputError& e) {
    r.fail("/laser/direction", e.what());
  }
  if (laser.contains("color"))
    s.realistic.laserColor = toFloat(r.vec3(laser["color"], "/laser/color", 0, 1, false));

  // particles
  const json& particles = r.required(root, "particles", "");
  if (!particles.is_array() || particles.empty() || particles.size() > size_t(limits::kParticleCount.hi))
    r.fail("/particles", "expected an array of " + std::to_string(limits::kParticleCount.lo) + " to " +
                             std::to_string(limits::kParticleCount.hi) + " particles");
  for (size_t i = 0; i < particles.size(); ++i) {
    const std::string where = "/particles/" + std::to_string(i);
    const json& p = r.object(particles[i], where, {"center", "size"});
    Particle q;
    q.center =
        toFloat(r.vec3(r.required(p, "center", where), where + "/center", -kCoordLimit, kCoordLimit, false));
    if (p.contains("size")) q.size = float(r.number(p["size"], where + "/size", limits::kParticleSize));
    s.particles.push_back(q);
  }

  if (root.contains("coloring"))
    s.coloring = r.choice(root["coloring"], "/coloring", {"raw", "realistic"}) == "raw"
                     ? ColoringMode::Raw
                     : ColoringMode::Realistic;
  if (root.contains("folar")) {
    const json& f = r.object(root["folar"], "/folar", {"variant", "midpoint", "attenuation"});
    if (f.contains("variant"))
      s.folar.variant = r.choice(f["variant"], "/folar/variant", {"thesis", "plus"}) == "plus"
                            ? FolarVariant::Plus
                            : FolarVariant::Thesis;
    if (f.contains("midpoint"))
      s.folar.midpoint = r.choice(f["midpoint"], "/folar/midpoint", {"fragment", "exact"}) == "exact"
                             ? MidpointMode::Exact
                             : MidpointMode::Fragment;
    if (f.contains("attenuation"))
      s.folar.attenuation = r.choice(f["attenuation"], "/folar/attenuation", {"scaled", "thesis"}) == "thesis"
                                ? AttenuationMode::Thesis
                                : AttenuationMode::Scaled;
    // The plus variant has its own midpoint and attenuation (docs/method.md section 8): a setting
    // of the thesis variant's beside it would be silently ignored.
    if (s.folar.variant == FolarVariant::Plus)
      for (const char* key : {"midpoint", "attenuation"})
        if (f.contains(key))
          r.fail(std::string("/folar/") + key,
                 "applies to variant \"thesis\" only; variant \"plus\" always uses the exact "
                 "midpoint and its own attenuation (docs/method.md section 8)");
  }
  if (root.contains("background")) {
    const json& b = r.object(root["background"], "/background", {"point", "normal", "color"});
    Background bg;
    bg.point =
        r.vec3(r.required(b, "point", "/background"), "/background/point", -kCoordLimit, kCoordLimit, false);
    bg.normal =
        r.vec3(r.required(b, "normal", "/background"), "/background/normal", -kCoordLimit, kCoordLimit, true);
    if (b.contains("color")) bg.color = toFloat(r.vec3(b["color"], "/background/color", 0, 1e3, false));
    s.background = bg;
  }
  // No "tables" section, or "tables": "auto": sized to the scene by the renderer.
  s.tables.automatic = !root.contains("tables") || root["tables"] == "auto";
  if (root.contains("tables") && !s.tables.automatic) {
    if (!root["tables"].is_object())
      r.fail("/tables", "expected \"auto\" or an object with raymap_res, lsm_res, ilsm_res");
    const json& t = r.object(root["tables"], "/tables", {"raymap_res", "lsm_res", "ilsm_res"});
    if (t.contains("raymap_res"))
      s.tables.raymap = r.integer(t["raymap_res"], "/tables/raymap_res", limits::kRaymapResolution);
    if (t.contains("lsm_res"))
      s.tables.lsm = r.integer(t["lsm_res"], "/tables/lsm_res", limits::kLsmResolution);
    if (t.contains("ilsm_res"))
      s.tables.ilsm = r.integer(t["ilsm_res"], "/tables/ilsm_res", limits::kIlsmResolution);
  }
  if (root.contains("stereo")) s.stereo = parseStereo(r, root["stereo"], s);
  return s;
}

std::string readSceneText(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw SceneError(path + ": is a directory, not a scene file");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw SceneError(path +
                     ": is not a regular file (a scene file is read whole, not from a pipe or device)");
  if (ec && status.type() != std::filesystem::file_type::not_found)
    throw SceneError(path + ": cannot read the scene file: " + ec.message());
  if (!std::filesystem::exists(status)) throw SceneError(path + ": no such scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  // At most one byte past the limit is read, so a file growing while it is read is refused too.
  std::string text;
  char chunk[65536];
  while (text.size() <= limits::kSceneFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<size_t>(in.gcount()));
  if (text.size() > limits::kSceneFileBytes)
    throw SceneError(path + ": the scene file is larger than " +
                     std::to_string(limits::kSceneFileBytes >> 20) + " MiB (allowed: up to " +
                     std::to_string(limits::kSceneFileBytes) + " bytes)");
  return text;
}

Scene loadScene(const std::string& path) { return parseScene(readSceneText(path), path); }

}  // namespace folar
