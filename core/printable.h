// Text from a file, a header or a flag as it may appear in a message or a listing: it can hold a
// terminal escape sequence (which would clear the screen or retitle the window), bytes that are
// not UTF-8, or megabytes of one value. printable() keeps printable ASCII and valid UTF-8, writes
// every other byte as \xNN, and cuts text longer than a limit.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace folar {

// How much of one value a message quotes before cutting it (the cut says how long it was).
inline constexpr size_t kQuotedBytes = 200;
// How much of a whole message is printed (a message quotes values, paths and lists).
inline constexpr size_t kMessageBytes = 16384;

// text with control characters (C0, DEL and the C1 range U+0080-U+009F), invalid UTF-8 and, unless
// keepNewlines, newlines and tabs written as \xNN; longer than maxBytes (of the original text), the
// first maxBytes followed by "... (N bytes in all)".
std::string printable(std::string_view text, size_t maxBytes = kQuotedBytes, bool keepNewlines = false);

}  // namespace folar
