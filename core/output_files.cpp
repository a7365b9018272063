#include "output_files.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "errors.h"

namespace folar {

namespace fs = std::filesystem;

namespace {

// The same file: by identity where both exist (hard links, symbolic links, ./x and x), else by
// the normalised absolute name.
bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}

}  // namespace

OutputFiles::OutputFiles(std::vector<std::string> inputs) : inputs_(std::move(inputs)) {}

OutputFiles::~OutputFiles() {
  if (committed_) return;
  for (const std::string& t : temporaries_) {
    std::error_code ignored;
    fs::remove(t, ignored);
  }
}

void OutputFiles::claim(const std::string& flag, const std::string& path) {
  const std::string who = flag + " " + (path.empty() ? std::string("\"\"") : path);
  if (path.empty()) throw InputError(flag + ": the output path is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(who + ": is a directory; give a file name");
  for (const std::string& in : inputs_)
    if (sameFile(in, path))
      throw InputError(who + ": is the input " + in + "; refusing to overwrite an input");
  for (const std::string& out : paths_)
    if (sameFile(out, path)) throw InputError(who + ": is also another output (" + out + ")");
  const fs::path parent = fs::absolute(path).parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(who + ": cannot create the folder " + parent.string());
  if (::access(parent.c_str(), W_OK) != 0)
    throw InputError(who + ": the folder " + parent.string() + " is not writable");
  paths_.push_back(path);
  temporaries_.push_back(temporaryPath(path));
  written_.push_back(false);
}

const std::string& OutputFiles::temporaryOf(const std::string& path) const {
  for (size_t i = 0; i < paths_.size(); ++i)
    if (paths_[i] == path) return temporaries_[i];
  throw std::logic_error(path + ": written without being claimed");
}

void OutputFiles::writeExr(const std::string& path, const ImageF& image, const Attributes& attributes) {
  writeExrFile(temporaryOf(path), image, attributes, path);
  written_[&temporaryOf(path) - temporaries_.data()] = true;
}

void OutputFiles::writePng(const std::string& path, int width, int height, int channels,
                           const std::vector<unsigned char>& pixels) {
  writePngFile(temporaryOf(path), width, height, channels, pixels, path);
  written_[&temporaryOf(path) - temporaries_.data()] = true;
}

void OutputFiles::writeText(const std::string& path, const std::string& text) {
  std::ofstream out(temporaryOf(path), std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
  written_[&temporaryOf(path) - temporaries_.data()] = true;
}

void OutputFiles::commit() {
  for (size_t i = 0; i < paths_.size(); ++i)
    if (!written_[i]) throw std::logic_error(paths_[i] + ": claimed but not written");
  for (size_t i = 0; i < paths_.size(); ++i) {
    std::error_code ec;
    fs::rename(temporaries_[i], paths_[i], ec);
    if (ec)
      throw std::runtime_error(paths_[i] + ": cannot move the finished file into place: " + ec.message());
  }
  committed_ = true;
}

}  // namespace folar
