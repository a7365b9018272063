#include "data_files.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace folar::cli {

namespace fs = std::filesystem;

std::vector<std::string> dataDirectories() {
  std::vector<std::string> dirs;
  auto add = [&](const fs::path& p) {
    std::error_code ec;
    if (!p.empty() && fs::is_directory(p, ec)) dirs.push_back(fs::weakly_canonical(p, ec).string());
  };
  if (const char* env = std::getenv("FOLAR_DATA_DIR"); env && *env) add(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) add(exe.parent_path() / ".." / "share" / "folar");
  add(FOLAR_SOURCE_DATA_DIR);  // the source tree's examples/ (set by examples/CMakeLists.txt)
  return dirs;
}

std::string findDataFile(const std::string& relative) {
  for (const std::string& dir : dataDirectories()) {
    std::error_code ec;
    const fs::path p = fs::path(dir) / relative;
    if (fs::exists(p, ec)) return p.string();
  }
  return {};
}

}  // namespace folar::cli
