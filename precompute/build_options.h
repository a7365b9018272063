// Options shared by the table builders.
#pragma once

#include "progress.h"

namespace folar {

struct BuildOptions {
  int threads = 1;
  Progress* progress = nullptr;  // advanced by the builder's own work units, if given
};

}  // namespace folar
