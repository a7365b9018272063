// Where folar finds its own data (the thesis's scene files, the report's chart script) from any
// working directory: $FOLAR_DATA_DIR, then <the executable's folder>/../share/folar (an installed
// folar: cmake --install), then the source tree the binary was built from (a build tree).
#pragma once

#include <string>
#include <vector>

namespace folar::cli {

// The folders searched, in order (those that exist).
std::vector<std::string> dataDirectories();
// The first data folder holding relative (e.g. "scenes" or "plot_study.py"), or "" if none.
std::string findDataFile(const std::string& relative);

}  // namespace folar::cli
