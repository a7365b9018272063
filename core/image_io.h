// Image output: OpenEXR (FLOAT, lossless) and 8-bit PNG, always written atomically.
//
// A file is written to a temporary name in the same folder and renamed over the target only
// once it is complete, so a failure never leaves a half-written file (the target is untouched).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace folar {

// String header attributes, in order.
using Attributes = std::vector<std::pair<std::string, std::string>>;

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

// Reads every channel of an OpenEXR file as float, and its string attributes if asked.
// Throws std::runtime_error naming the file (missing, not OpenEXR, truncated, ...).
ImageF readExr(const std::string& path, Attributes* stringAttributes = nullptr);

// Writes an 8-bit PNG with 1 (gray), 3 (RGB) or 4 (RGBA) channels, row 0 at the top.
void writePng(const std::string& path, int width, int height, int channels,
              const std::vector<unsigned char>& pixels);

// Runs write(tempPath) and renames tempPath to path; removes tempPath if write throws.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

// The hidden temporary a write of path goes to first: .NAME.tmp.PID in the same folder (so the
// rename is atomic). Removes the temporaries of NAME left by processes that no longer run.
std::string temporaryPath(const std::string& path);

// The writers without the rename: into file directly (messages name path).
void writeExrFile(const std::string& file, const ImageF& image, const Attributes& attributes, const std::string& path);
void writePngFile(const std::string& file, int width, int height, int channels, const std::vector<unsigned char>& pixels,
                  const std::string& path);

}  // namespace folar
