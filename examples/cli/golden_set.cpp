#include "golden_set.h"

#include <openssl/evp.h>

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
  const json& checksums = manifest_.json.contains("tableChecksums") ? manifest_.json["tableChecksums"] : json();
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
