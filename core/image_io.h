// Image output: OpenEXR (FLOAT, lossless) and 8-bit PNG, always written atomically
// (output_files.h: a file is written to a temporary name in the same folder and renamed over the
// target only once it is complete, so a failure never leaves a half-written file).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace folar {

// Header attributes, in order: text, int, float, double, a 3-vector of floats (v3f) or a 4 x 4
// float matrix, row-major as OpenEXR stores it (m44f).
using Matrix44f = std::array<float, 16>;
using AttributeValue = std::variant<std::string, int, float, double, std::array<float, 3>, Matrix44f>;
using Attributes = std::vector<std::pair<std::string, AttributeValue>>;

// The value as text: strings as they are, numbers so that they read back to the same value
// (%.9g for floats, %.17g for doubles), vectors and matrices as comma-separated numbers.
std::string attributeText(const AttributeValue& value);
// The attribute called name, or nullptr.
const AttributeValue* findAttribute(const Attributes& attributes, const std::string& name);

// Planar float image: channel c, row y (0 at the top), column x at data[c][y * width + x].
struct ImageF {
  int width = 0, height = 0;
  std::vector<std::string> channelNames;
  std::vector<std::vector<float>> channels;

  ImageF() = default;
  ImageF(int w, int h, std::vector<std::string> names);
  // Index of the channel called name, or -1.
  int channelIndex(const std::string& name) const;
  // The channel called name; throws std::invalid_argument ("channel 'NAME' is missing") without one.
  const std::vector<float>& channel(const std::string& name) const;
  float& at(int c, int x, int y) { return channels[c][static_cast<size_t>(y) * width + x]; }
  float at(int c, int x, int y) const { return channels[c][static_cast<size_t>(y) * width + x]; }
};

// Two images of the same height and channels next to each other: left in columns [0, W_left),
// right after it (a stereo pair). Throws std::invalid_argument when they do not match.
ImageF sideBySide(const ImageF& left, const ImageF& right);

// Writes a single-part scanline OpenEXR file, FLOAT channels, ZIP compression (lossless).
// Extra string attributes go into the header. Throws std::runtime_error naming the file.
void writeExr(const std::string& path, const ImageF& image, const Attributes& attributes = {});

// What an OpenEXR file's header declares, read before any pixel memory is allocated.
struct ExrHeader {
  int width = 0, height = 0;
  std::vector<std::string> channelNames;
  Attributes attributes;  // the header's attributes of the types AttributeValue holds, in order
  uintmax_t fileBytes = 0;
};

// Reads every channel of an OpenEXR file as float, and its attributes if asked. Bounded
// for hostile files: only a regular file is opened; every header attribute's declared size must
// fit in the file (checked on the raw bytes before OpenEXR parses them, with a preview image's
// declared size matching its data); deep files are refused; data windows are limited to
// kMaxExrWidth x kMaxExrHeight (and tiles to 4096^2) by OpenEXR's own sanity check; and the pixels
// may take at most max(kExrFloorBytes, kExrMaxExpansion x the file's size) bytes, a ratio only
// nearly constant images reach. checkHeader, if given, sees the header before the pixels are
// allocated (table loaders refuse unexpected sizes there). Throws std::runtime_error naming the
// file (missing, not OpenEXR, truncated, over a limit, ...).
inline constexpr int kMaxExrWidth = 16384, kMaxExrHeight = 1 << 18;
inline constexpr uintmax_t kExrFloorBytes = uintmax_t(48) << 20, kExrMaxExpansion = 48;
ImageF readExr(const std::string& path, Attributes* attributes = nullptr,
               const std::function<void(const ExrHeader&)>& checkHeader = {});

// Text chunks of a PNG file (tEXt: keyword, Latin-1 text), in order.
using PngText = std::vector<std::pair<std::string, std::string>>;

// Writes an 8-bit PNG with 1 (gray), 3 (RGB) or 4 (RGBA) channels, row 0 at the top, and the text
// chunks given (before the image data, so a reader finds them without decoding the pixels).
void writePng(const std::string& path, int width, int height, int channels,
              const std::vector<unsigned char>& pixels, const PngText& text = {});

// The writers without the rename: into file directly (messages name path, and a failed write
// the system's reason, such as "No space left on device").
void writeExrFile(const std::string& file, const ImageF& image, const Attributes& attributes,
                  const std::string& path);
void writePngFile(const std::string& file, int width, int height, int channels,
                  const std::vector<unsigned char>& pixels, const std::string& path,
                  const PngText& text = {});

// An OpenEXR file's header (bounded as readExr reads it), without its pixels.
ExrHeader readExrHeader(const std::string& path);
// A PNG file's text chunks (tEXt, zTXt, iTXt), without decoding its pixels. Throws
// std::runtime_error naming the file when it is not a readable PNG.
PngText readPngText(const std::string& path);

// The render id: the header attribute (OpenEXR) or text chunk (PNG) that every file of one render
// carries with the same value, so that files renamed into place one by one can be checked to be
// one render's (docs/reliability.md).
inline constexpr const char* kRenderIdKey = "folar.renderId";
// The render id of an OpenEXR or PNG file ("" when it has none); throws naming an unreadable file.
std::string renderIdOf(const std::string& path);
// Throws InputError unless every file carries the same render id, naming the two that differ (or
// one that has none).
void requireOneRender(const std::vector<std::string>& paths);

}  // namespace folar
