// The files a command writes, claimed before any work starts and put in place together; and the
// machinery every write shares (temporaries, fsync, renames, locks, the crash-test hooks).
//
// Every output path is checked against every input the command reads and every other output
// (the same file by identity, through links, not only by name), its folder is created, and its
// temporary is created there (so a folder that cannot be written, a name or path too long for the
// file system, or a symbolic link loop is refused before any work). A symbolic link given as an
// output is followed: its target is replaced, and the link stays. Each file is written to its
// hidden temporary, flushed to the disk (fsync) and, once every one is complete, renamed into
// place; the folders are flushed after the renames. A failure (a full disk, an unwritable PNG, an
// exception anywhere) leaves none of the targets touched and no temporary behind. The renames of
// one set are not one atomic step: a process killed between two of them leaves some targets new
// and some old, which is why a render's files carry one render id (docs/reliability.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "image_io.h"

namespace folar {

class OutputFiles {
 public:
  // inputs: the files (and folders) the command reads; a missing one is compared by name (a table
  // about to be built is an input too).
  explicit OutputFiles(std::vector<std::string> inputs);
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  // Claims path for the flag that named it and creates its temporary. Throws InputError
  // ("--out X: ...") for an empty path, a directory, a path that is an input or another claimed
  // output, a name longer than the folder allows, a symbolic link loop, or a folder that cannot
  // be created or written.
  void claim(const std::string& flag, const std::string& path);

  // Write a claimed path's contents (to its temporary, flushed to the disk).
  void writeExr(const std::string& path, const ImageF& image, const Attributes& attributes = {});
  void writePng(const std::string& path, int width, int height, int channels,
                const std::vector<unsigned char>& pixels, const PngText& text = {});
  void writeText(const std::string& path, const std::string& text);

  // Moves every written file into place, holding each target folder's lock so that two processes
  // writing the same outputs do not interleave their renames. Throws if a claimed file was not
  // written.
  void commit();
  const std::vector<std::string>& paths() const { return paths_; }
  // Where a claimed path's contents are until commit() (to read back what was written).
  const std::string& temporaryOf(const std::string& path) const;

 private:
  struct Entry {
    std::string path, target, temporary;  // as given; the file replaced (links followed); its temporary
    bool written = false;
  };
  Entry& entry(const std::string& path);
  const Entry& entry(const std::string& path) const;
  std::vector<std::string> inputs_, paths_;
  std::vector<Entry> entries_;
  bool committed_ = false;
};

// Runs write(tempPath), flushes the file to the disk, renames it onto path (a symbolic link's
// target, when path is one) and flushes the folder; removes tempPath if anything throws.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

// The hidden temporary a write of path goes to first, in the same folder (so the rename is
// atomic): .NAME.tmp.PID, or for a NAME too long for that to fit the folder's name limit (255
// bytes on Linux's file systems) .PREFIX~HASH.tmp.PID, PREFIX the start of NAME and HASH its
// 64-bit FNV-1a. Removes the temporaries of NAME left by processes that no longer run.
std::string temporaryPath(const std::string& path);

// Flushes a finished file's data to the disk (fsync); errors name path with the system's reason.
void syncFile(const std::string& file, const std::string& path);

// An exclusive lock on a file's entry, for work that only one process should do (building a
// table): flock on the hidden .NAME.lock beside it. onWait is called once when another process
// holds the lock, before waiting for it. A holder that dies releases it (the kernel drops its
// locks); the lock file is removed when the lock is released.
class EntryLock {
 public:
  EntryLock(const std::string& path, const std::function<void()>& onWait);
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;
  ~EntryLock();
  // Removes path's lock file if no process holds it (one left by a holder that was killed).
  static void removeIfUnheld(const std::string& path);

 private:
  static std::string lockPathOf(const std::string& path);
  std::string lockPath_;
  int fd_ = -1;
};

// A step of putting a file in place (creating, writing and flushing a temporary, a rename, a
// folder flush). For crash-consistency tests, each step first reads the environment:
// FOLAR_TEST_KILL_AT=k kills the process (SIGKILL, as kill -9) at its k-th step, before taking
// it; FOLAR_TEST_STOP_AT=k stops it there (SIGSTOP) until it is continued; FOLAR_TEST_STEPS=FILE
// appends "k step path" for every step. Unset, a step does nothing.
void fileStep(const char* step, const std::string& path);

}  // namespace folar
