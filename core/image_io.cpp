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

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "errors.h"
#include "output_files.h"
#include "printable.h"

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
      if (s.size() >= limit)
        fail(std::string(what) + " '" + printable(s) + "' longer than " + std::to_string(limit) + " bytes");
      s += c;
    }
    fail(std::string("truncated in the header (") + what + ")");
    return s;
  };
  for (int part = 0;; ++part) {
    int attributes = 0;
    for (;;) {
      const std::string rawName = readString(maxName, "an attribute name");
      if (rawName.empty()) break;
      const std::string name = printable(rawName), type = readString(maxName, "an attribute type");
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
        fail("attribute '" + name + "' of type " + printable(type) + " declares " + std::to_string(size) +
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

namespace {

// Opens an OpenEXR file after the bounds checks (a regular file, its header's declared sizes, its
// pixels' memory) and fills info from its header.
std::unique_ptr<Imf::InputFile> openExr(const std::string& path, ExrHeader& info) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw std::runtime_error(path + ": file does not exist");
  if (!fs::is_regular_file(status)) throw std::runtime_error(path + ": is not a regular file");
  info.fileBytes = fs::file_size(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot read its size: " + ec.message());
  checkExrBytes(path, info.fileBytes);
  Imf::Header::setMaxImageSize(kMaxExrWidth, kMaxExrHeight);
  Imf::Header::setMaxTileSize(4096, 4096);
  auto file = std::make_unique<Imf::InputFile>(path.c_str());
  for (auto it = file->header().begin(); it != file->header().end(); ++it) {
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
      info.attributes.emplace_back(it.name(), std::array<float, 3>{v->value().x, v->value().y, v->value().z});
    else if (const auto* m = dynamic_cast<const Imf::M44fAttribute*>(&a)) {
      Matrix44f values;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) values[4 * r + c] = m->value()[r][c];
      info.attributes.emplace_back(it.name(), values);
    }
  }
  const Imath::Box2i dw = file->header().dataWindow();
  info.width = dw.max.x - dw.min.x + 1, info.height = dw.max.y - dw.min.y + 1;
  for (auto it = file->header().channels().begin(); it != file->header().channels().end(); ++it)
    info.channelNames.emplace_back(it.name());
  const uintmax_t pixelBytes =
      uintmax_t(info.width) * uintmax_t(info.height) * info.channelNames.size() * sizeof(float);
  const uintmax_t allowed = std::max(kExrFloorBytes, kExrMaxExpansion * info.fileBytes);
  if (pixelBytes > allowed)
    throw std::runtime_error("its " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                             " pixels of " + std::to_string(info.channelNames.size()) +
                             " channels would take " + std::to_string(pixelBytes >> 20) + " MiB, more than " +
                             std::to_string(kExrMaxExpansion) + " times the file's " +
                             std::to_string(info.fileBytes) + " bytes (and more than " +
                             std::to_string(kExrFloorBytes >> 20) + " MiB): refused as a decompression bomb");
  return file;
}

// Runs read, giving every message the file's name (OpenEXR's own do not have it).
template <class Read>
auto namingFile(const std::string& path, Read read) {
  try {
    return read();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    if (what.rfind(path + ":", 0) == 0) throw;
    throw std::runtime_error(path + ": cannot read OpenEXR: " + what);
  }
}

}  // namespace

ExrHeader readExrHeader(const std::string& path) {
  return namingFile(path, [&] {
    ExrHeader info;
    openExr(path, info);
    return info;
  });
}

ImageF readExr(const std::string& path, Attributes* attributes,
               const std::function<void(const ExrHeader&)>& checkHeader) {
  return namingFile(path, [&] {
    ExrHeader info;
    const std::unique_ptr<Imf::InputFile> file = openExr(path, info);
    if (checkHeader) checkHeader(info);
    const Imath::Box2i dw = file->header().dataWindow();
    ImageF image(info.width, info.height, info.channelNames);
    Imf::FrameBuffer frame;
    for (size_t c = 0; c < info.channelNames.size(); ++c) {
      char* base =
          (char*)(image.channels[c].data() - dw.min.x - static_cast<ptrdiff_t>(dw.min.y) * info.width);
      frame.insert(info.channelNames[c], Imf::Slice(Imf::FLOAT, base, sizeof(float),
                                                    sizeof(float) * static_cast<size_t>(info.width)));
    }
    file->setFrameBuffer(frame);
    file->readPixels(dw.min.y, dw.max.y);
    if (attributes) *attributes = std::move(info.attributes);
    return image;
  });
}

namespace {

// libpng's callbacks: data to the FILE, errors into the context (libpng then returns to setjmp).
struct PngContext {
  FILE* file = nullptr;
  int error = 0;           // errno of a failed write, flush or read
  char message[256] = {};  // libpng's message
};

void pngError(png_structp png, png_const_charp message) {
  auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(context->message, sizeof context->message, "%s", message);
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

void pngWrite(png_structp png, png_bytep data, size_t length) {
  auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, context->file) != length) {
    context->error = errno;
    png_error(png, "write failed");
  }
}

void pngFlush(png_structp png) {
  auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
  if (std::fflush(context->file) != 0) {
    context->error = errno;
    png_error(png, "write failed");
  }
}

void pngRead(png_structp png, png_bytep data, size_t length) {
  auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
  if (std::fread(data, 1, length, context->file) != length) {
    context->error = std::ferror(context->file) ? errno : 0;
    png_error(png, "the file ends early");
  }
}

// The PNG written with libpng's full interface (the simplified one writes no text and drops the
// system's reason for a failed write). No C++ object lives across the setjmp.
bool writePngStream(PngContext& context, int width, int height, int colorType, const unsigned char* pixels,
                    size_t rowBytes, png_text* text, int textCount) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &context, pngWrite, pngFlush);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, colorType, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (textCount > 0) png_set_text(png, info, text, textCount);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, pixels + size_t(y) * rowBytes);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void writePngFile(const std::string& temp, int width, int height, int channels,
                  const std::vector<unsigned char>& pixels, const std::string& path, const PngText& text) {
  if (channels != 1 && channels != 3 && channels != 4)
    throw std::runtime_error(path + ": PNG needs 1, 3 or 4 channels, got " + std::to_string(channels));
  if (width <= 0 || height <= 0 || pixels.size() != static_cast<size_t>(width) * height * channels)
    throw std::runtime_error(path + ": pixel buffer does not match " + std::to_string(width) + "x" +
                             std::to_string(height) + "x" + std::to_string(channels));
  std::vector<png_text> chunks(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i].first.empty() || text[i].first.size() > 79)
      throw std::logic_error(path + ": a PNG text keyword has 1 to 79 characters");
    chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[i].key = const_cast<char*>(text[i].first.c_str());
    chunks[i].text = const_cast<char*>(text[i].second.c_str());
    chunks[i].text_length = text[i].second.size();
  }
  PngContext context;
  context.file = std::fopen(temp.c_str(), "wb");
  if (!context.file) throw std::runtime_error(path + ": cannot write PNG: " + std::strerror(errno));
  const int colorType =
      channels == 1 ? PNG_COLOR_TYPE_GRAY : (channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA);
  const bool ok = writePngStream(context, width, height, colorType, pixels.data(), size_t(width) * channels,
                                 chunks.data(), static_cast<int>(chunks.size()));
  if (ok && std::fflush(context.file) != 0) context.error = errno;
  const bool closed = std::fclose(context.file) == 0;
  if (ok && !closed && context.error == 0) context.error = errno;
  if (!ok || context.error != 0)
    throw std::runtime_error(
        path + ": cannot write PNG: " + (context.error ? std::strerror(context.error) : context.message));
}

void writePng(const std::string& path, int width, int height, int channels,
              const std::vector<unsigned char>& pixels, const PngText& text) {
  writeAtomically(path, [&](const std::string& temp) {
    writePngFile(temp, width, height, channels, pixels, path, text);
  });
}

namespace {

// The text chunks before and after the image data, read without decoding the pixels (the
// ancillary chunks' memory limited by libpng's own cap, here 1 MiB per chunk).
bool readPngTextStream(PngContext& context, png_text** text, int* count, std::vector<std::string>& out) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &context, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &context, pngRead);
  png_set_chunk_malloc_max(png, 1 << 20);
  png_read_info(png, info);
  *count = 0;
  png_get_text(png, info, text, count);
  for (int i = 0; i < *count; ++i) {
    out.emplace_back((*text)[i].key);
    out.emplace_back((*text)[i].text ? (*text)[i].text : "");
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

PngText readPngText(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": is not a regular file");
  PngContext context;
  context.file = std::fopen(path.c_str(), "rb");
  if (!context.file) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  unsigned char signature[8] = {};
  const bool isPng = std::fread(signature, 1, 8, context.file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
  std::rewind(context.file);
  png_text* text = nullptr;
  int count = 0;
  std::vector<std::string> items;
  const bool ok = isPng && readPngTextStream(context, &text, &count, items);
  std::fclose(context.file);
  if (!isPng) throw std::runtime_error(path + ": is not a PNG file (wrong signature)");
  if (!ok)
    throw std::runtime_error(
        path + ": cannot read PNG: " + (context.error ? std::strerror(context.error) : context.message));
  PngText out;
  for (size_t i = 0; i + 1 < items.size(); i += 2) out.emplace_back(items[i], items[i + 1]);
  return out;
}

std::string renderIdOf(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".png") {
    for (const auto& [key, value] : readPngText(path))
      if (key == kRenderIdKey) return value;
    return {};
  }
  const ExrHeader header = readExrHeader(path);
  const AttributeValue* id = findAttribute(header.attributes, kRenderIdKey);
  return id ? attributeText(*id) : std::string();
}

void requireOneRender(const std::vector<std::string>& paths) {
  std::string first;
  for (size_t i = 0; i < paths.size(); ++i) {
    const std::string id = renderIdOf(paths[i]);
    if (id.empty())
      throw InputError(paths[i] + ": carries no render id (" + kRenderIdKey +
                       "), so it cannot be shown to be the same render as " +
                       (i == 0 && paths.size() > 1 ? paths[1] : paths[0]));
    if (i == 0) first = id;
    if (id != first)
      throw InputError(paths[i] + " and " + paths[0] + " are not one render: render ids " + printable(id) +
                       " and " + printable(first) +
                       " (files of one render carry the same id; these were written by different renders, or "
                       "one replaced while the other was not)");
  }
}

}  // namespace folar
