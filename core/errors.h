// The one exception type for refused input: a scene file, a table file, a flag or a parameter
// outside what the project accepts. The message names the file (or flag), the field and the
// allowed values; callers add the file name where the thrower does not know it.
#pragma once

#include <stdexcept>
#include <string>

namespace folar {

struct InputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace folar
