#include "golden_set.h"

#include <openssl/evp.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "errors.h"
#include "image_io.h"
#include "lut.h"

namespace folar::cli {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read");
  return text.str();
}

std::string sha256Of(const std::string& path) {
  const std::string bytes = readFileBytes(path);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error(path + ": SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) out += hex[digest[i] >> 4], out += hex[digest[i] & 15];
  return out;
}

const std::vector<GoldenChange>& goldenChanges() {
  static const std::vector<std::string> thesisFour = {"group1-sigma1", "group2-sigma1", "group3-sigma1",
                                                      "group1-sigma1-stereo-headset"};
  static const std::vector<std::string> plusThree = {"group1-sigma1-plus", "group2-sigma1-plus",
                                                     "group3-sigma1-plus"};
  static const std::vector<std::string> features = {"group1-inside-sigma1",
                                                    "group1-inside-sigma1-plus",
                                                    "group2-background-sigma1",
                                                    "group1-overlap-sigma1",
                                                    "group1-sigma2.5-radius1.5",
                                                    "group3-sigma10",
                                                    "group3-thesis-attenuation-sigma1",
                                                    "group1-grazing-laser-sigma1"};
  static const std::vector<GoldenChange> changes = [&] {
    std::vector<std::string> all = thesisFour;
    all.insert(all.end(), plusThree.begin(), plusThree.end());
    all.insert(all.end(), features.begin(), features.end());
    return std::vector<GoldenChange>{
        {1,
         "2026-12-13",
         thesisFour,
         {"raw"},
         "The first golden images: FOLAR's thesis variant in raw coloring, Groups 1-3 and Group 1 through "
         "the "
         "headset preset's frusta (both eyes side by side), 64 x 64, tables 64/64/64."},
        {2,
         "2026-12-16",
         {"*"},
         {"raw"},
         "Q (docs/method.md section 4 step 10) is the ILSM's increase formed so that it cannot go negative, "
         "instead of two lookups subtracted. G and B moved where a pixel's lit range lies on one side of the "
         "laser's nearest point (730-2995 of the 4096 pixels of Groups 1-3; L by up to 10% relative in Group "
         "3, "
         "0.22% in Group 2); R and A kept their bits."},
        {3,
         "2026-12-16",
         thesisFour,
         {"scene", "realistic", "raymarch"},
         "The scene files (every number in round-trip form), the realistic coloring and the ray-march "
         "reference "
         "(step 0.01) of each scene added; the raw images kept their bits."},
        {4,
         "2026-12-16",
         plusThree,
         {"scene", "raw", "realistic", "raymarch"},
         "FOLAR's plus variant (docs/method.md section 8) added: Groups 1-3 with \"folar\": {\"variant\": "
         "\"plus\"}; every earlier file kept its bytes."},
        {5,
         "2026-12-20",
         features,
         {"scene", "raw", "realistic", "raymarch"},
         "Scenes of what a port must get right and the first scenes did not show: the eye inside a particle "
         "(both variants), a background plane, overlapping particles of different sizes, sigma 2.5 with "
         "particle radius 1.5, dense fog (sigma 10) along the laser, the thesis's attenuation, a laser "
         "grazing the "
         "particle; every earlier file kept its bytes."},
        {5,
         "2026-12-20",
         all,
         {"ranges"},
         "The port tier's per-pixel ranges (NAME.ranges.exr, docs/porting.md): each channel's least and "
         "greatest "
         "value over the reference rendered with every pixel's fragments at nine points within 1/32 pixel of "
         "its centre, unbounded where those positions' rays pass on both sides of the laser; the manifest's "
         "schema 2 (schema, bits, changes, table checksums)."}};
  }();
  return changes;
}

int goldenBitsVersion() { return goldenChanges().back().version; }

int changedSince(const std::string& scene, const std::string& kind) {
  int since = 0;
  for (const GoldenChange& c : goldenChanges()) {
    const bool scenes = std::find(c.scenes.begin(), c.scenes.end(), scene) != c.scenes.end() ||
                        (c.scenes.size() == 1 && c.scenes[0] == "*");
    if (scenes && std::find(c.kinds.begin(), c.kinds.end(), kind) != c.kinds.end()) since = c.version;
  }
  return since;
}

std::string changesText() {
  std::string s = "# Changes of the golden bits\n\n";
  s +=
      "This set holds version " + std::to_string(goldenBitsVersion()) +
      " of the golden bits (`bits` in manifest.json). Each version below says which files it changed or "
      "added, when and why; each file's `since` in manifest.json is the version that last changed it. A port "
      "that passed an earlier set and fails this one on a file whose `since` is later met an image that "
      "moved; on a file whose `since` is not later, the port itself changed.\n";
  int version = 0;
  for (auto it = goldenChanges().rbegin(); it != goldenChanges().rend(); ++it) {
    if (it->version != version) {
      version = it->version;
      s += "\n## Version " + std::to_string(version) + " (" + it->date + ")\n\n";
    }
    std::string scenes, kinds;
    for (const std::string& n : it->scenes)
      scenes += (scenes.empty() ? "" : ", ") + (n == "*" ? "every scene" : n);
    for (const std::string& k : it->kinds) kinds += (kinds.empty() ? "" : ", ") + k;
    s += "- " + scenes + " (" + kinds + "): " + it->what + "\n";
  }
  return s;
}

const json* GoldenManifest::imageNamed(const std::string& name) const {
  for (const auto& [path, entry] : files)
    if (entry.value("kind", "") == "image" && fs::path(path).filename() == name) return &entry;
  return nullptr;
}

GoldenManifest readManifest(const std::string& path) {
  GoldenManifest m;
  m.base = fs::path(path).parent_path();
  try {
    m.json = json::parse(readFileBytes(path));
  } catch (const json::exception& e) {
    throw InputError(path + ": not a manifest (" + e.what() + ")");
  }
  if (!m.json.is_object() || !m.json.contains("files") || !m.json["files"].is_array())
    throw InputError(path + ": it has no \"files\" list");
  for (const json& f : m.json["files"]) {
    const std::string p = f.is_object() ? f.value("path", "") : "";
    const fs::path rel(p);
    bool plain = !p.empty() && rel.is_relative();
    for (const fs::path& part : rel) plain = plain && part != ".." && part != ".";
    if (!plain)
      throw InputError(path + ": /files: '" + p + "' is not a path inside the set (relative, without ..)");
    if (!m.files.emplace(p, f).second) throw InputError(path + ": /files: '" + p + "' is listed twice");
  }
  return m;
}

std::string SetVerifier::verified(const std::string& relativePath) {
  const auto done = done_.find(relativePath);
  if (done != done_.end()) return done->second;
  const auto entry = manifest_.files.find(relativePath);
  const std::string where = (manifest_.base / "manifest.json").string();
  if (entry == manifest_.files.end()) throw InputError(where + ": it does not list " + relativePath);
  const std::string expected = entry->second.value("sha256", "");
  if (expected.empty()) throw InputError(where + ": " + relativePath + " has no sha256");
  const std::string file = (manifest_.base / relativePath).string();
  const std::string actual = sha256Of(file);
  if (actual != expected)
    throw InputError(file + ": its SHA-256 is " + actual + ", the manifest says " + expected +
                     ": this is not the file the set was made with (damaged, replaced, or a rewrite of "
                     "the set was interrupted); make the set again with folar golden");
  return done_[relativePath] = file;
}

bool SetVerifier::verifyTableIn(const std::string& dir, const std::string& tableName) {
  const std::string key = "table:" + (fs::path(dir) / tableName).string();
  if (done_.count(key)) return true;
  const json& checksums =
      manifest_.json.contains("tableChecksums") ? manifest_.json["tableChecksums"] : json();
  const std::string where = (manifest_.base / "manifest.json").string();
  if (!checksums.is_object() || !checksums.contains(tableName) || !checksums[tableName].is_string())
    throw InputError(where + ": it records no data checksum for the table " + tableName);
  const std::string file = (fs::path(dir) / tableName).string();
  if (!fs::exists(file)) return false;
  std::string actual;
  try {
    actual = dataChecksum(readExr(file));
  } catch (const std::exception& e) {
    throw InputError(file + ": cannot be read as a table (" + e.what() + ")");
  }
  const std::string expected = checksums[tableName];
  if (actual != expected)
    throw InputError(file + ": its data checksum is " + actual + ", the manifest says " + expected +
                     ": these are not the tables the set was made with; build them with the manifest's "
                     "command (\"tables\")");
  done_[key] = file;
  return true;
}

}  // namespace folar::cli
