// A test-only preload library: the process dies (exit status 137, as after SIGKILL) just before
// its k-th rename, k = $FOLAR_TEST_KILL_AT_RENAME. With it a test stops a command at every rename
// in turn and checks what a reader finds afterwards (tests/golden_set_test.cpp). Nothing else
// changes: every other rename goes to the C library's.
#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace {
std::atomic<int> renames{0};
bool killNow() {
  const char* k = std::getenv("FOLAR_TEST_KILL_AT_RENAME");
  return k && ++renames == std::atoi(k);
}
}  // namespace

extern "C" int rename(const char* from, const char* to) {
  using Rename = int (*)(const char*, const char*);
  static const Rename real = reinterpret_cast<Rename>(dlsym(RTLD_NEXT, "rename"));
  if (killNow()) _exit(137);
  return real(from, to);
}

extern "C" int renameat(int fromDir, const char* from, int toDir, const char* to) {
  using Renameat = int (*)(int, const char*, int, const char*);
  static const Renameat real = reinterpret_cast<Renameat>(dlsym(RTLD_NEXT, "renameat"));
  if (killNow()) _exit(137);
  return real(fromDir, from, toDir, to);
}
