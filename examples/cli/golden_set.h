// A golden set on disk (docs/porting.md, "The golden set"): its manifest, and the check that every
// file a reader uses is the file the manifest describes.
//
// folar golden writes a set so that a reader never sees a manifest that does not describe its
// files: every file is written to a temporary first, the old manifest is removed, the files are
// renamed into place, and the new manifest comes last. folar compare --manifest verifies each
// golden file it reads (image, per-pixel range, shipped table) against the manifest's SHA-256
// before it uses it, and tables the set does not ship by the data checksum the manifest records.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace folar::cli {

// The whole file's bytes (InputError naming it if it cannot be read).
std::string readFileBytes(const std::string& path);
// SHA-256 of a file's bytes, 64 lowercase hex digits.
std::string sha256Of(const std::string& path);

// The version of the manifest's own layout ("schema"): 1 had no schema field, per-image table
// names and idiff thresholds as its port tier; 2 adds the schema, the bits version and changelog,
// per-pixel ranges for the port tier and the tables' data checksums.
inline constexpr int kManifestSchema = 2;

// The changes of a golden set's bits, oldest first: each version's date, the files it changed or
// added and why. Shipped with every set (CHANGES.md, and "changes" in the manifest), so a porter
// whose port fails after an update can tell a golden that moved from a port that broke.
struct GoldenChange {
  int version;
  const char* date;
  // The built-in scenes whose files it changed or added (names without the size), or {"*"}: a change
  // of the method's bits, which moves every scene's images of those kinds, the user's own too.
  std::vector<std::string> scenes;
  std::vector<std::string> kinds;  // of their files: "scene", "raw", "realistic", "raymarch", "ranges"
  const char* what;
};
const std::vector<GoldenChange>& goldenChanges();
// The version of the bits a set made now holds (the last change's).
int goldenBitsVersion();
// The last version that changed a file of this kind of this scene (0: none did).
int changedSince(const std::string& scene, const std::string& kind);
// CHANGES.md: the changes as a porter reads them.
std::string changesText();

// A set's manifest.json, read and checked: its folder, its JSON, and its file entries by path.
struct GoldenManifest {
  std::filesystem::path base;  // the folder holding manifest.json
  nlohmann::json json;
  std::map<std::string, nlohmann::json> files;  // "path" -> its entry
  // The entry of an image named like `name` (its file name), or nullptr.
  const nlohmann::json* imageNamed(const std::string& name) const;
};
// Throws InputError naming the file: unreadable, not JSON, no "files" list, a path that is not a
// plain relative path inside the set (absolute, or with ".."), a file listed twice.
GoldenManifest readManifest(const std::string& path);

// Checks golden files against the manifest before they are used, each file once.
class SetVerifier {
 public:
  explicit SetVerifier(const GoldenManifest& manifest) : manifest_(manifest) {}
  // The absolute path of a listed file, once its bytes match the manifest's SHA-256; throws
  // InputError saying which file, both digests and what to do.
  std::string verified(const std::string& relativePath);
  // A table the manifest names but the set does not ship, found in dir: its data must match the
  // data checksum the manifest records. Throws InputError when it does not or cannot be read;
  // returns false (nothing checked) when dir has no such file.
  bool verifyTableIn(const std::string& dir, const std::string& tableName);

 private:
  const GoldenManifest& manifest_;
  std::map<std::string, std::string> done_;
};

}  // namespace folar::cli
