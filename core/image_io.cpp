#include "image_io.h"

#include "errors.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <png.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <cstdio>
#include <stdexcept>
#include <filesystem>
#include <stdexcept>

namespace folar {

ImageF::ImageF(int w, int h, std::vector<std::string> names)
    : width(w), height(h), channelNames(std::move(names)) {
  channels.assign(channelNames.size(), std::vector<float>(static_cast<size_t>(w) * h, 0.0f));
}

int ImageF::channelIndex(const std::string& name) const {
  for (size_t c = 0; c < channelNames.size(); ++c)
    if (channelNames[c] == name) return static_cast<int>(c);
  return -1;
}

const std::vector<float>& ImageF::channel(const std::string& name) const {
  const int c = channelIndex(name);
  if (c < 0) throw InputError("channel '" + name + "' is missing");
  return channels[c];
}

ImageF sideBySide(const ImageF& left, const ImageF& right) {
  if (left.height != right.height || left.channelNames != right.channelNames)
    throw InputError("sideBySide: the images differ in height or channels");
  ImageF out(left.width + right.width, left.height, left.channelNames);
  for (size_t c = 0; c < out.channels.size(); ++c)
    for (int y = 0; y < out.height; ++y) {
      for (int x = 0; x < left.width; ++x) out.at(int(c), x, y) = left.at(int(c), x, y);
      for (int x = 0; x < right.width; ++x) out.at(int(c), left.width + x, y) = right.at(int(c), x, y);
    }
  return out;
}

namespace {

// Temporaries of `target` left by processes that no longer run (killed between write and
// rename): .NAME.tmp.PID beside it, PID not alive.
void removeStaleTemporaries(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  const std::string prefix = "." + target.filename().string() + ".tmp.";
  std::error_code ec;
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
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

}  // namespace

std::string temporaryPath(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  removeStaleTemporaries(target);
  // Hidden temporary beside the target (same file system, so the rename is atomic).
  return (target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()))).string();
}

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temp = temporaryPath(path);
  try {
    write(temp.string());
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) throw std::runtime_error(path + ": cannot move the finished file into place: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

void writeExrFile(const std::string& temp, const ImageF& image, const Attributes& attributes, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || image.channels.empty())
    throw std::runtime_error(path + ": refusing to write an empty image");
  {
    try {
      Imf::Header header(image.width, image.height);
      header.compression() = Imf::ZIP_COMPRESSION;
      for (const auto& [name, value] : attributes) header.insert(name, Imf::StringAttribute(value));
      Imf::FrameBuffer frame;
      for (size_t c = 0; c < image.channels.size(); ++c) {
        header.channels().insert(image.channelNames[c], Imf::Channel(Imf::FLOAT));
        frame.insert(image.channelNames[c],
                     Imf::Slice(Imf::FLOAT, (char*)image.channels[c].data(), sizeof(float),
                                sizeof(float) * static_cast<size_t>(image.width)));
      }
      Imf::OutputFile file(temp.c_str(), header);
      file.setFrameBuffer(frame);
      file.writePixels(image.height);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": cannot write OpenEXR: " + e.what());
    }
  }
}

void writeExr(const std::string& path, const ImageF& image, const Attributes& attributes) {
  writeAtomically(path, [&](const std::string& temp) { writeExrFile(temp, image, attributes, path); });
}

ImageF readExr(const std::string& path, Attributes* stringAttributes) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": file does not exist");
  try {
    Imf::InputFile file(path.c_str());
    if (stringAttributes) {
      stringAttributes->clear();
      for (auto it = file.header().begin(); it != file.header().end(); ++it)
        if (const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
          stringAttributes->emplace_back(it.name(), a->value());
    }
    const Imath::Box2i dw = file.header().dataWindow();
    const int width = dw.max.x - dw.min.x + 1, height = dw.max.y - dw.min.y + 1;
    std::vector<std::string> names;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
      names.emplace_back(it.name());
    ImageF image(width, height, names);
    Imf::FrameBuffer frame;
    for (size_t c = 0; c < names.size(); ++c) {
      char* base = (char*)(image.channels[c].data() - dw.min.x - static_cast<ptrdiff_t>(dw.min.y) * width);
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<size_t>(width)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(dw.min.y, dw.max.y);
    return image;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot read OpenEXR: " + e.what());
  }
}

void writePngFile(const std::string& temp, int width, int height, int channels, const std::vector<unsigned char>& pixels,
                  const std::string& path) {
  if (channels != 1 && channels != 3 && channels != 4)
    throw std::runtime_error(path + ": PNG needs 1, 3 or 4 channels, got " + std::to_string(channels));
  if (pixels.size() != static_cast<size_t>(width) * height * channels)
    throw std::runtime_error(path + ": pixel buffer does not match " + std::to_string(width) + "x" +
                             std::to_string(height) + "x" + std::to_string(channels));
  {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(width);
    png.height = static_cast<png_uint_32>(height);
    png.format = channels == 1 ? PNG_FORMAT_GRAY : (channels == 3 ? PNG_FORMAT_RGB : PNG_FORMAT_RGBA);
    const int ok = png_image_write_to_file(&png, temp.c_str(), 0, pixels.data(), width * channels, nullptr);
    const std::string message = png.message;
    png_image_free(&png);
    if (!ok) throw std::runtime_error(path + ": cannot write PNG: " + message);
  }
}

void writePng(const std::string& path, int width, int height, int channels, const std::vector<unsigned char>& pixels) {
  writeAtomically(path, [&](const std::string& temp) { writePngFile(temp, width, height, channels, pixels, path); });
}

}  // namespace folar
