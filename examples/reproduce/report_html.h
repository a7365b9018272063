// The report as one self-contained HTML file: the markdown of report.md (the constructs the study
// writes: headings, paragraphs, bullet lists, tables, images, `code` and **bold**) converted, with
// every image embedded as a base64 data URI, no external fonts, scripts or links.
#pragma once

#include <string>

namespace folar::study {

// Converts the report's markdown; image paths are read relative to baseDir (throws
// std::runtime_error naming an image that cannot be read).
std::string markdownToHtml(const std::string& markdown, const std::string& baseDir, const std::string& title);

// RFC 4648 base64 of bytes.
std::string base64(const std::string& bytes);

}  // namespace folar::study
