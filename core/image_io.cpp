#include "image_io.h"

#include "errors.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <png.h>
#include <unistd.h>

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

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  // Hidden temporary beside the target (same file system, so the rename is atomic).
  const fs::path temp = target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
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

void writeExr(const std::string& path, const ImageF& image, const Attributes& attributes) {
  if (image.width <= 0 || image.height <= 0 || image.channels.empty())
    throw std::runtime_error(path + ": refusing to write an empty image");
  writeAtomically(path, [&](const std::string& temp) {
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
  });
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

void writePng(const std::string& path, int width, int height, int channels,
              const std::vector<unsigned char>& pixels) {
  if (channels != 1 && channels != 3 && channels != 4)
    throw std::runtime_error(path + ": PNG needs 1, 3 or 4 channels, got " + std::to_string(channels));
  if (pixels.size() != static_cast<size_t>(width) * height * channels)
    throw std::runtime_error(path + ": pixel buffer does not match " + std::to_string(width) + "x" +
                             std::to_string(height) + "x" + std::to_string(channels));
  writeAtomically(path, [&](const std::string& temp) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(width);
    png.height = static_cast<png_uint_32>(height);
    png.format = channels == 1 ? PNG_FORMAT_GRAY : (channels == 3 ? PNG_FORMAT_RGB : PNG_FORMAT_RGBA);
    const int ok = png_image_write_to_file(&png, temp.c_str(), 0, pixels.data(), width * channels, nullptr);
    const std::string message = png.message;
    png_image_free(&png);
    if (!ok) throw std::runtime_error(path + ": cannot write PNG: " + message);
  });
}

}  // namespace folar
