#include "printable.h"

namespace folar {

namespace {

// The length of the valid UTF-8 sequence at s[0] of a code point a terminal prints (not a C1
// control, not a surrogate, not overlong), or 0.
size_t printableUtf8Length(std::string_view s) {
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char c = byte(0);
  size_t length = 0;
  uint32_t cp = 0;
  if (c >= 0xc2 && c <= 0xdf)
    length = 2, cp = c & 0x1f;
  else if (c >= 0xe0 && c <= 0xef)
    length = 3, cp = c & 0x0f;
  else if (c >= 0xf0 && c <= 0xf4)
    length = 4, cp = c & 0x07;
  else
    return 0;
  if (s.size() < length) return 0;
  for (size_t i = 1; i < length; ++i) {
    if ((byte(i) & 0xc0) != 0x80) return 0;
    cp = cp << 6 | (byte(i) & 0x3f);
  }
  const uint32_t smallest = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
  if (cp < smallest || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff) || cp < 0xa0) return 0;
  return length;
}

}  // namespace

std::string printable(std::string_view text, size_t maxBytes, bool keepNewlines) {
  static const char* hex = "0123456789abcdef";
  const std::string_view shown = text.substr(0, maxBytes);
  std::string out;
  out.reserve(shown.size());
  for (size_t i = 0; i < shown.size();) {
    const unsigned char c = static_cast<unsigned char>(shown[i]);
    if ((c >= 32 && c < 127) || (keepNewlines && (c == '\n' || c == '\t'))) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    if (const size_t n = printableUtf8Length(shown.substr(i)); n > 0) {
      out.append(shown.substr(i, n));
      i += n;
      continue;
    }
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 15];
    ++i;
  }
  if (text.size() > maxBytes) out += "... (" + std::to_string(text.size()) + " bytes in all)";
  return out;
}

}  // namespace folar
