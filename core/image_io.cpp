#include "image_io.h"

#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfMatrixAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>
#include <png.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "errors.h"

namespace folar {

ImageF::ImageF(int w, int h, std::vector<std::string> names)
    : width(w), height(h), channelNames(std::move(names)) {
  channels.assign(channelNames.size(), std::vector<float>(static_cast<size_t>(w) * h, 0.0f));
}

std::string attributeText(const AttributeValue& value) {
  auto number = [](double v, const char* format) {
    char buf[40];
    std::snprintf(buf, sizeof buf, format, v);
    return std::string(buf);
  };
  auto list = [&](const float* v, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += (i ? "," : "") + number(v[i], "%.9g");
    return s;
  };
  return std::visit(
      [&](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>)
          return v;
        else if constexpr (std::is_same_v<T, int>)
          return std::to_string(v);
        else if constexpr (std::is_same_v<T, float>)
          return number(v, "%.9g");
        else if constexpr (std::is_same_v<T, double>)
          return number(v, "%.17g");
        else
          return list(v.data(), int(v.size()));
      },
      value);
}

const AttributeValue* findAttribute(const Attributes& attributes, const std::string& name) {
  for (const auto& [k, v] : attributes)
    if (k == name) return &v;
  return nullptr;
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
  return (target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid())))
      .string();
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

void writeExrFile(const std::string& temp, const ImageF& image, const Attributes& attributes,
                  const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || image.channels.empty())
    throw std::runtime_error(path + ": refusing to write an empty image");
  {
    try {
      Imf::Header header(image.width, image.height);
      header.compression() = Imf::ZIP_COMPRESSION;
      for (const auto& [name, value] : attributes)
        std::visit(
            [&, &name = name](const auto& v) {
              using T = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<T, std::string>)
                header.insert(name, Imf::StringAttribute(v));
              else if constexpr (std::is_same_v<T, int>)
                header.insert(name, Imf::IntAttribute(v));
              else if constexpr (std::is_same_v<T, float>)
                header.insert(name, Imf::FloatAttribute(v));
              else if constexpr (std::is_same_v<T, double>)
                header.insert(name, Imf::DoubleAttribute(v));
              else if constexpr (std::is_same_v<T, std::array<float, 3>>)
                header.insert(name, Imf::V3fAttribute(Imath::V3f(v[0], v[1], v[2])));
              else
                header.insert(
                    name, Imf::M44fAttribute(Imath::M44f(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8],
                                                         v[9], v[10], v[11], v[12], v[13], v[14], v[15])));
            },
            value);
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

namespace {

// The bytes of the attribute types OpenEXR 3.1 reads with a fixed layout (0: the declared size).
int fixedAttributeBytes(const std::string& type) {
  static const std::pair<const char*, int> kFixed[] = {
      {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
      {"compression", 1}, {"double", 8},   {"envmap", 1},
      {"float", 4},       {"int", 4},      {"keycode", 28},
      {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
      {"m44f", 64},       {"m44d", 128},   {"rational", 8},
      {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
      {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
      {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
  for (const auto& [name, bytes] : kFixed)
    if (type == name) return bytes;
  return 0;
}

// The raw header of an OpenEXR file, walked before OpenEXR sees it: magic, version flags, then
// per part the attributes (name, type, int32 size, value) up to an empty name. Throws where a
// declared size does not fit in the file, so no parser allocates from a size the file lacks.
void checkExrBytes(const std::string& path, uintmax_t fileBytes) {
  std::ifstream in(path, std::ios::binary);
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": cannot read OpenEXR: " + what);
  };
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), 8)) fail("shorter than its 8-byte magic and version");
  if (!(head[0] == 0x76 && head[1] == 0x2f && head[2] == 0x31 && head[3] == 0x01)) fail("wrong magic number");
  const uint32_t flags = uint32_t(head[5]) << 8 | uint32_t(head[6]) << 16 | uint32_t(head[7]) << 24;
  if (head[4] != 2) fail("version " + std::to_string(head[4]) + " (expected 2)");
  if (flags & 0x800) fail("deep (non-image) data is not read by folar");
  const bool multipart = flags & 0x1000;
  const size_t maxName = (flags & 0x400) ? 255 : 31;
  uintmax_t at = 8;
  auto readString = [&](size_t limit, const char* what) {
    std::string s;
    for (char c; in.get(c);) {
      ++at;
      if (c == '\0') return s;
      if (s.size() >= limit) fail(std::string(what) + " longer than " + std::to_string(limit) + " bytes");
      s += c;
    }
    fail(std::string("truncated in the header (") + what + ")");
    return s;
  };
  for (int part = 0;; ++part) {
    int attributes = 0;
    for (;;) {
      const std::string name = readString(maxName, "an attribute name");
      if (name.empty()) break;
      const std::string type = readString(maxName, "an attribute type");
      unsigned char sz[4];
      if (!in.read(reinterpret_cast<char*>(sz), 4)) fail("truncated in attribute '" + name + "'");
      at += 4;
      const int32_t size =
          int32_t(uint32_t(sz[0]) | uint32_t(sz[1]) << 8 | uint32_t(sz[2]) << 16 | uint32_t(sz[3]) << 24);
      if (size < 0 || uintmax_t(size) > fileBytes - at)
        fail("attribute '" + name + "' declares " + std::to_string(size) + " bytes, more than the " +
             std::to_string(fileBytes - at) + " left in the file");
      // OpenEXR reads a fixed-size value or a channel list by its own layout, not by the declared
      // size: where the two disagree its reading leaves the walk above, and a later size it trusts
      // is one this walk never saw. So each such value must fill its declared size exactly.
      if (const int fixed = fixedAttributeBytes(type); fixed > 0 && size != fixed)
        fail("attribute '" + name + "' of type " + type + " declares " + std::to_string(size) +
             " bytes (its type has " + std::to_string(fixed) + ")");
      if (type == "floatvector" && size % 4 != 0)
        fail("attribute '" + name + "' (floatvector) declares " + std::to_string(size) +
             " bytes, not a multiple of 4");
      if (type == "chlist") {
        uintmax_t used = 0;
        for (;;) {
          const uintmax_t start = at;
          const std::string channel = readString(255, "a channel name");
          used += at - start;
          if (channel.empty()) break;
          if (!in.seekg(16, std::ios::cur)) fail("truncated in attribute '" + name + "'");
          at += 16;
          used += 16;
          if (used > uintmax_t(size)) break;
        }
        if (used != uintmax_t(size))
          fail("attribute '" + name + "' (chlist) declares " + std::to_string(size) +
               " bytes but its channels take " + (used > uintmax_t(size) ? "more" : std::to_string(used)));
        if (++attributes > 10000) fail("more than 10000 header attributes");
        continue;
      }
      if (type == "preview") {
        unsigned char wh[8];
        if (size < 8 || !in.read(reinterpret_cast<char*>(wh), 8)) fail("preview attribute too short");
        const uint64_t w =
            uint32_t(wh[0]) | uint32_t(wh[1]) << 8 | uint32_t(wh[2]) << 16 | uint32_t(wh[3]) << 24;
        const uint64_t h =
            uint32_t(wh[4]) | uint32_t(wh[5]) << 8 | uint32_t(wh[6]) << 16 | uint32_t(wh[7]) << 24;
        if (8 + 4 * w * h != uint64_t(size))
          fail("preview image of " + std::to_string(w) + "x" + std::to_string(h) + " does not match its " +
               std::to_string(size) + " bytes");
        in.seekg(size - 8, std::ios::cur);
      } else {
        in.seekg(size, std::ios::cur);
      }
      at += uintmax_t(size);
      if (++attributes > 10000) fail("more than 10000 header attributes");
    }
    if (!multipart) return;
    if (part > 1000) fail("more than 1000 parts");
    if (in.peek() == 0) return;  // an empty header ends the list of parts
  }
}

}  // namespace

ImageF readExr(const std::string& path, Attributes* attributes,
               const std::function<void(const ExrHeader&)>& checkHeader) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw std::runtime_error(path + ": file does not exist");
  if (!fs::is_regular_file(status)) throw std::runtime_error(path + ": is not a regular file");
  ExrHeader info;
  info.fileBytes = fs::file_size(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot read its size: " + ec.message());
  checkExrBytes(path, info.fileBytes);
  try {
    Imf::Header::setMaxImageSize(kMaxExrWidth, kMaxExrHeight);
    Imf::Header::setMaxTileSize(4096, 4096);
    Imf::InputFile file(path.c_str());
    for (auto it = file.header().begin(); it != file.header().end(); ++it) {
      const Imf::Attribute& a = it.attribute();
      if (const auto* t = dynamic_cast<const Imf::StringAttribute*>(&a))
        info.attributes.emplace_back(it.name(), t->value());
      else if (const auto* i = dynamic_cast<const Imf::IntAttribute*>(&a))
        info.attributes.emplace_back(it.name(), i->value());
      else if (const auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a))
        info.attributes.emplace_back(it.name(), f->value());
      else if (const auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a))
        info.attributes.emplace_back(it.name(), d->value());
      else if (const auto* v = dynamic_cast<const Imf::V3fAttribute*>(&a))
        info.attributes.emplace_back(it.name(),
                                     std::array<float, 3>{v->value().x, v->value().y, v->value().z});
      else if (const auto* m = dynamic_cast<const Imf::M44fAttribute*>(&a)) {
        Matrix44f values;
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) values[4 * r + c] = m->value()[r][c];
        info.attributes.emplace_back(it.name(), values);
      }
    }
    const Imath::Box2i dw = file.header().dataWindow();
    info.width = dw.max.x - dw.min.x + 1, info.height = dw.max.y - dw.min.y + 1;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
      info.channelNames.emplace_back(it.name());
    const uintmax_t pixelBytes =
        uintmax_t(info.width) * uintmax_t(info.height) * info.channelNames.size() * sizeof(float);
    const uintmax_t allowed = std::max(kExrFloorBytes, kExrMaxExpansion * info.fileBytes);
    if (pixelBytes > allowed)
      throw std::runtime_error(
          "its " + std::to_string(info.width) + "x" + std::to_string(info.height) + " pixels of " +
          std::to_string(info.channelNames.size()) + " channels would take " +
          std::to_string(pixelBytes >> 20) + " MiB, more than " + std::to_string(kExrMaxExpansion) +
          " times the file's " + std::to_string(info.fileBytes) + " bytes (and more than " +
          std::to_string(kExrFloorBytes >> 20) + " MiB): refused as a decompression bomb");
    if (checkHeader) checkHeader(info);
    ImageF image(info.width, info.height, info.channelNames);
    Imf::FrameBuffer frame;
    for (size_t c = 0; c < info.channelNames.size(); ++c) {
      char* base =
          (char*)(image.channels[c].data() - dw.min.x - static_cast<ptrdiff_t>(dw.min.y) * info.width);
      frame.insert(info.channelNames[c], Imf::Slice(Imf::FLOAT, base, sizeof(float),
                                                    sizeof(float) * static_cast<size_t>(info.width)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(dw.min.y, dw.max.y);
    if (attributes) *attributes = std::move(info.attributes);
    return image;
  } catch (const std::exception& e) {
    const std::string what = e.what();
    if (what.rfind(path + ":", 0) == 0) throw;
    throw std::runtime_error(path + ": cannot read OpenEXR: " + what);
  }
}

void writePngFile(const std::string& temp, int width, int height, int channels,
                  const std::vector<unsigned char>& pixels, const std::string& path) {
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

void writePng(const std::string& path, int width, int height, int channels,
              const std::vector<unsigned char>& pixels) {
  writeAtomically(
      path, [&](const std::string& temp) { writePngFile(temp, width, height, channels, pixels, path); });
}

}  // namespace folar
