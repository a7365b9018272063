// The files a command writes, claimed before any work starts and put in place together.
//
// Every output path is checked against every input the command reads and every other output
// (the same file by identity, through links, not only by name), its folder is created and must be
// writable, and only then does the work start. Each file is written to a hidden temporary beside
// its target; commit() renames them all into place once every one is complete, so a failure
// (a full disk, an unwritable PNG, an exception anywhere) leaves none of them half written and
// none of the targets touched. Temporaries not committed are removed when the set is destroyed.
#pragma once

#include <string>
#include <vector>

#include "image_io.h"

namespace folar {

class OutputFiles {
 public:
  // inputs: the files the command reads (a missing one is ignored: reading it fails by itself).
  explicit OutputFiles(std::vector<std::string> inputs);
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  // Claims path for the flag that named it. Throws InputError ("--out X: ...") for an empty path,
  // a directory, a path that is an input or another claimed output, or a folder that cannot be
  // created or written.
  void claim(const std::string& flag, const std::string& path);

  // Write a claimed path's contents (to its temporary).
  void writeExr(const std::string& path, const ImageF& image, const Attributes& attributes = {});
  void writePng(const std::string& path, int width, int height, int channels,
                const std::vector<unsigned char>& pixels);
  void writeText(const std::string& path, const std::string& text);

  // Moves every written file into place. Throws if a claimed file was not written.
  void commit();
  const std::vector<std::string>& paths() const { return paths_; }
  // Where a claimed path's contents are until commit() (to read back what was written).
  const std::string& temporaryOf(const std::string& path) const;

 private:
  std::vector<std::string> inputs_, paths_, temporaries_;
  std::vector<bool> written_;
  bool committed_ = false;
};

}  // namespace folar
