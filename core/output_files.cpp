#include "output_files.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "errors.h"

namespace folar {

namespace fs = std::filesystem;

namespace {

std::string systemError(int error) { return std::strerror(error); }

// The test hooks' settings, read once.
struct StepHooks {
  long killAt = 0, stopAt = 0;
  std::string log;
  StepHooks() {
    auto number = [](const char* name) {
      const char* v = std::getenv(name);
      return v && *v ? std::strtol(v, nullptr, 10) : 0L;
    };
    killAt = number("FOLAR_TEST_KILL_AT");
    stopAt = number("FOLAR_TEST_STOP_AT");
    if (const char* v = std::getenv("FOLAR_TEST_STEPS"); v && *v) log = v;
  }
};

// Symbolic links followed to the file they name (which may not exist yet), relative targets
// taken from the link's folder. Throws InputError for a loop (more than 40 links, as the kernel).
fs::path followLinks(const std::string& who, const fs::path& path) {
  fs::path p = path;
  for (int hops = 0;; ++hops) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(p, ec);
    if (status.type() == fs::file_type::not_found) return p;
    if (ec) throw InputError(who + ": " + ec.message());
    if (!fs::is_symlink(status)) return p;
    if (hops == 40) throw InputError(who + ": a symbolic link loop (more than 40 links to follow)");
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) throw InputError(who + ": cannot read the symbolic link " + p.string() + ": " + ec.message());
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
}

// The same file: by identity where both exist (hard links, symbolic links, ./x and x), else by
// the normalised absolute name.
bool sameFile(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(fs::absolute(a, ec), ec) == fs::weakly_canonical(fs::absolute(b, ec), ec);
}

fs::path folderOf(const fs::path& target) {
  return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

// The longest file name the folder takes (255 on Linux's file systems; less on some).
size_t nameMax(const fs::path& folder) {
  const long n = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  return n > 0 ? std::min<size_t>(size_t(n), 255) : 255;
}

// Refuses a file name longer than its folder allows (or than 255 bytes, before the folder exists).
void checkNameLength(const std::string& who, const fs::path& path) {
  const std::string name = path.filename().string();
  const size_t limit = nameMax(folderOf(path));
  if (name.size() > limit)
    throw InputError(who + ": the file name is " + std::to_string(name.size()) + " bytes, more than the " +
                     std::to_string(limit) + " a name may have");
}

// The part of a temporary's name before the PID: ".NAME.tmp.", or when that and a PID (up to 10
// digits) would exceed the name limit, ".PREFIX~HASH.tmp.".
std::string temporaryPrefix(const std::string& name, size_t limit) {
  constexpr size_t kTail = 5 + 10;  // ".tmp." and the PID
  if (1 + name.size() + kTail <= limit) return "." + name + ".tmp.";
  uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  char hash[18];
  std::snprintf(hash, sizeof hash, "~%016llx", static_cast<unsigned long long>(h));
  const size_t keep = limit - 1 - kTail - 17;
  return "." + name.substr(0, keep) + hash + ".tmp.";
}

// Temporaries with this prefix left by processes that no longer run (killed between write and
// rename): PID not alive.
void removeStaleTemporaries(const fs::path& folder, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    const pid_t p = static_cast<pid_t>(std::stol(pid));
    if (p != ::getpid() && ::kill(p, 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

// Flushes a folder's entries (the renames into it) to the disk. Best effort: a file system that
// cannot open or flush a folder has already made the rename visible.
void syncFolder(const fs::path& folder) {
  fileStep("sync-folder", folder.string());
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void renameInto(const std::string& temporary, const std::string& target, const std::string& path) {
  fileStep("rename", target);
  if (::rename(temporary.c_str(), target.c_str()) != 0)
    throw std::runtime_error(path + ": cannot move the finished file into place: " + systemError(errno));
}

// Exclusive locks on folders, for the time of a set's renames (flock on the folder itself: no
// file is added), taken in the order of the folders' identities (device, inode), the same in every
// process whatever the names used, so that two sets cannot deadlock. A folder that cannot be
// opened or locked is not locked.
class FolderLocks {
 public:
  explicit FolderLocks(const std::vector<fs::path>& folders) {
    std::vector<std::pair<std::pair<dev_t, ino_t>, int>> opened;
    for (const fs::path& f : folders) {
      const int fd = ::open(f.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      struct stat st {};
      if (fd < 0) continue;
      if (::fstat(fd, &st) != 0) {
        ::close(fd);
        continue;
      }
      opened.push_back({{st.st_dev, st.st_ino}, fd});
    }
    std::sort(opened.begin(), opened.end());
    for (size_t i = 0; i < opened.size(); ++i) {
      if (i > 0 && opened[i].first == opened[i - 1].first) {  // the same folder again
        ::close(opened[i].second);
        continue;
      }
      while (::flock(opened[i].second, LOCK_EX) != 0 && errno == EINTR) {
      }
      fds_.push_back(opened[i].second);
    }
  }
  FolderLocks(const FolderLocks&) = delete;
  FolderLocks& operator=(const FolderLocks&) = delete;
  ~FolderLocks() {
    for (int fd : fds_) ::close(fd);
  }

 private:
  std::vector<int> fds_;
};

}  // namespace

void fileStep(const char* step, const std::string& path) {
  static const StepHooks hooks;
  static std::atomic<long> count{0};
  if (hooks.killAt <= 0 && hooks.stopAt <= 0 && hooks.log.empty()) return;
  const long k = ++count;
  if (!hooks.log.empty()) {
    const std::string line = std::to_string(k) + " " + step + " " + path + "\n";
    const int fd = ::open(hooks.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
    if (fd >= 0) {
      [[maybe_unused]] const ssize_t n = ::write(fd, line.data(), line.size());
      ::close(fd);
    }
  }
  if (k == hooks.stopAt) ::raise(SIGSTOP);
  if (k == hooks.killAt) ::kill(::getpid(), SIGKILL);
}

void syncFile(const std::string& file, const std::string& path) {
  fileStep("sync", file);
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path + ": cannot reopen the written file: " + systemError(errno));
  const int result = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (result != 0 && error != EINVAL && error != EROFS)  // EINVAL: a file system without fsync
    throw std::runtime_error(path + ": cannot flush the written file to the disk: " + systemError(error));
}

std::string temporaryPath(const std::string& path) {
  const fs::path target(path);
  const fs::path folder = folderOf(target);
  const std::string prefix = temporaryPrefix(target.filename().string(), nameMax(folder));
  removeStaleTemporaries(folder, prefix);
  return (target.parent_path() / (prefix + std::to_string(::getpid()))).string();
}

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const fs::path target = followLinks(path, path);
  const std::string temp = temporaryPath(target.string());
  try {
    fileStep("write", temp);
    write(temp);
    syncFile(temp, path);
    renameInto(temp, target.string(), path);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
  syncFolder(folderOf(target));
}

OutputFiles::OutputFiles(std::vector<std::string> inputs) : inputs_(std::move(inputs)) {}

OutputFiles::~OutputFiles() {
  if (committed_) return;
  for (const Entry& e : entries_) {
    std::error_code ignored;
    fs::remove(e.temporary, ignored);
  }
}

void OutputFiles::claim(const std::string& flag, const std::string& path) {
  const std::string who = flag + " " + (path.empty() ? std::string("\"\"") : path);
  if (path.empty()) throw InputError(flag + ": the output path is empty");
  checkNameLength(who, path);
  const fs::path target = followLinks(who, path);
  checkNameLength(who, target);
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw InputError(who + ": is a directory; give a file name");
  for (const std::string& in : inputs_)
    if (sameFile(in, target.string()))
      throw InputError(who + ": is the input " + in + "; refusing to overwrite an input");
  for (const Entry& out : entries_)
    if (sameFile(out.target, target.string()))
      throw InputError(who + ": is also another output (" + out.path + ")");
  const fs::path parent = fs::absolute(target).parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(who + ": cannot create the folder " + parent.string() +
                     (ec ? ": " + ec.message() : std::string(": a file of that name is in the way")));
  // The temporary, created now: whatever would stop the write (permissions, a read-only file
  // system, a path too long) stops the command before any work.
  Entry e{path, target.string(), temporaryPath(target.string())};
  fileStep("create", e.temporary);
  const int fd = ::open(e.temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int error = errno;
    throw InputError(who + ": cannot create a file in " + parent.string() + ": " + systemError(error));
  }
  ::close(fd);
  entries_.push_back(std::move(e));
  paths_.push_back(path);
}

OutputFiles::Entry& OutputFiles::entry(const std::string& path) {
  for (Entry& e : entries_)
    if (e.path == path) return e;
  throw std::logic_error(path + ": written without being claimed");
}

const OutputFiles::Entry& OutputFiles::entry(const std::string& path) const {
  for (const Entry& e : entries_)
    if (e.path == path) return e;
  throw std::logic_error(path + ": written without being claimed");
}

const std::string& OutputFiles::temporaryOf(const std::string& path) const { return entry(path).temporary; }

void OutputFiles::writeExr(const std::string& path, const ImageF& image, const Attributes& attributes) {
  Entry& e = entry(path);
  fileStep("write", e.temporary);
  writeExrFile(e.temporary, image, attributes, path);
  syncFile(e.temporary, path);
  e.written = true;
}

void OutputFiles::writePng(const std::string& path, int width, int height, int channels,
                           const std::vector<unsigned char>& pixels, const PngText& text) {
  Entry& e = entry(path);
  fileStep("write", e.temporary);
  writePngFile(e.temporary, width, height, channels, pixels, path, text);
  syncFile(e.temporary, path);
  e.written = true;
}

void OutputFiles::writeText(const std::string& path, const std::string& text) {
  Entry& e = entry(path);
  fileStep("write", e.temporary);
  const int fd = ::open(e.temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path + ": cannot write: " + systemError(errno));
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      throw std::runtime_error(path + ": cannot write: " + systemError(error));
    }
    done += size_t(n);
  }
  if (::close(fd) != 0) throw std::runtime_error(path + ": cannot write: " + systemError(errno));
  syncFile(e.temporary, path);
  e.written = true;
}

void OutputFiles::commit() {
  for (const Entry& e : entries_)
    if (!e.written) throw std::logic_error(e.path + ": claimed but not written");
  std::vector<fs::path> folders;
  for (const Entry& e : entries_) folders.push_back(fs::absolute(folderOf(e.target)).lexically_normal());
  {
    const FolderLocks locks(folders);
    for (const Entry& e : entries_) renameInto(e.temporary, e.target, e.path);
    committed_ = true;
    std::sort(folders.begin(), folders.end());
    folders.erase(std::unique(folders.begin(), folders.end()), folders.end());
    for (const fs::path& f : folders) syncFolder(f);
  }
}

std::string EntryLock::lockPathOf(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / ("." + target.filename().string() + ".lock")).string();
}

void EntryLock::removeIfUnheld(const std::string& path) {
  const std::string lock = lockPathOf(path);
  const int fd = ::open(lock.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return;
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) ::unlink(lock.c_str());
  ::close(fd);
}

EntryLock::EntryLock(const std::string& path, const std::function<void()>& onWait) {
  lockPath_ = lockPathOf(path);
  bool waited = false;
  for (;;) {
    fd_ = ::open(lockPath_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw std::runtime_error(lockPath_ + ": cannot create the lock file: " + systemError(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno != EWOULDBLOCK) {  // a file system without flock: go on unlocked
        ::close(fd_);
        fd_ = -1;
        return;
      }
      if (!waited && onWait) onWait();
      waited = true;
      while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
      }
    }
    // The lock is ours if the file locked is still the one of that name (a holder removes it
    // before releasing; a process that opened it before then holds a lock on a removed file).
    struct stat locked {
    }, named{};
    if (::fstat(fd_, &locked) == 0 && ::stat(lockPath_.c_str(), &named) == 0 &&
        locked.st_dev == named.st_dev && locked.st_ino == named.st_ino)
      return;
    ::close(fd_);
  }
}

EntryLock::~EntryLock() {
  if (fd_ < 0) return;
  ::unlink(lockPath_.c_str());
  ::close(fd_);
}

}  // namespace folar
