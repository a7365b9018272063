#include "report_html.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace folar::study {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string imageTag(const std::string& alt, const std::string& src, const std::string& baseDir) {
  const std::filesystem::path path = std::filesystem::path(baseDir) / src;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("report.html: cannot read the image " + path.string());
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string ext = path.extension().string();
  const std::string mime = ext == ".png"   ? "image/png"
                           : ext == ".svg" ? "image/svg+xml"
                                           : "application/octet-stream";
  return "<img alt=\"" + escape(alt) + "\" src=\"data:" + mime + ";base64," + base64(bytes.str()) + "\">";
}

// `code`, **bold** and ![alt](src) within a line; everything else escaped.
std::string inlineHtml(const std::string& s, const std::string& baseDir) {
  std::string out;
  bool bold = false;
  for (size_t i = 0; i < s.size();) {
    if (s[i] == '`') {
      const size_t j = s.find('`', i + 1);
      if (j != std::string::npos) {
        out += "<code>" + escape(s.substr(i + 1, j - i - 1)) + "</code>";
        i = j + 1;
        continue;
      }
    }
    if (s.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      i += 2;
      continue;
    }
    if (s.compare(i, 2, "![") == 0) {
      const size_t close = s.find("](", i), end = close == std::string::npos ? close : s.find(')', close);
      if (end != std::string::npos) {
        out += imageTag(s.substr(i + 2, close - i - 2), s.substr(close + 2, end - close - 2), baseDir);
        i = end + 1;
        continue;
      }
    }
    out += escape(std::string(1, s[i]));
    ++i;
  }
  if (bold) out += "</strong>";
  return out;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cur;
  bool inCode = false;
  for (size_t i = 1; i < row.size(); ++i) {  // row[0] is the leading '|'
    const char c = row[i];
    if (c == '`') inCode = !inCode;
    if (c == '|' && !inCode) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty() && cur.find_first_not_of(' ') != std::string::npos) out.push_back(cur);
  for (std::string& s : out) {
    const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  }
  return out;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v =
        (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += table[v >> 18], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63], out += table[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += table[v >> 18], out += table[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += table[v >> 18], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63], out += '=';
  }
  return out;
}

std::string markdownToHtml(const std::string& markdown, const std::string& baseDir,
                           const std::string& title) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(title)
       << "</title>\n<style>\nbody{font-family:sans-serif;max-width:1400px;margin:1em auto;padding:0 "
          "1em;line-height:1.4}\n"
          "table{border-collapse:collapse;margin:0.5em 0;font-size:0.9em}\nth,td{border:1px solid "
          "#bbb;padding:2px 6px;"
          "vertical-align:top}\nth{background:#eee}\ntd.r{text-align:right}\nimg{max-width:100%;image-"
          "rendering:pixelated}\n"
          "td img{width:128px}\ncode{background:#f4f4f4;padding:0 2px}\n</style>\n</head>\n<body>\n";
  std::istringstream in(markdown);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string paragraph;
  bool inList = false;
  auto flushParagraph = [&] {
    if (!paragraph.empty()) html << "<p>" << inlineHtml(paragraph, baseDir) << "</p>\n";
    paragraph.clear();
  };
  auto closeList = [&] {
    if (inList) html << "</ul>\n";
    inList = false;
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.empty()) {
      flushParagraph();
      closeList();
      continue;
    }
    if (line[0] == '#') {
      flushParagraph();
      closeList();
      size_t level = line.find_first_not_of('#');
      const std::string text = line.substr(std::min(line.size(), level + 1));
      html << "<h" << level << ">" << inlineHtml(text, baseDir) << "</h" << level << ">\n";
      continue;
    }
    if (line[0] == '|') {
      flushParagraph();
      closeList();
      const std::vector<std::string> head = cells(line);
      std::vector<bool> right(head.size(), false);
      size_t j = i + 1;
      if (j < lines.size() && lines[j].rfind("| -", 0) == 0) {
        const std::vector<std::string> sep = cells(lines[j]);
        for (size_t k = 0; k < sep.size() && k < right.size(); ++k)
          right[k] = !sep[k].empty() && sep[k].back() == ':';
        ++j;
      }
      html << "<table>\n<tr>";
      for (const std::string& h : head) html << "<th>" << inlineHtml(h, baseDir) << "</th>";
      html << "</tr>\n";
      for (; j < lines.size() && !lines[j].empty() && lines[j][0] == '|'; ++j) {
        html << "<tr>";
        const std::vector<std::string> row = cells(lines[j]);
        for (size_t k = 0; k < row.size(); ++k)
          html << (k < right.size() && right[k] ? "<td class=\"r\">" : "<td>") << inlineHtml(row[k], baseDir)
               << "</td>";
        html << "</tr>\n";
      }
      html << "</table>\n";
      i = j - 1;
      continue;
    }
    if (line.rfind("- ", 0) == 0) {
      flushParagraph();
      if (!inList) html << "<ul>\n";
      inList = true;
      html << "<li>" << inlineHtml(line.substr(2), baseDir) << "</li>\n";
      continue;
    }
    if (inList && line.rfind("  ", 0) == 0) {  // a list item's continuation
      html << inlineHtml(line, baseDir) << "\n";
      continue;
    }
    paragraph += (paragraph.empty() ? "" : " ") + line;
  }
  flushParagraph();
  closeList();
  html << "</body>\n</html>\n";
  return html.str();
}

}  // namespace folar::study
