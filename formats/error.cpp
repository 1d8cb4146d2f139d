#include "formats/error.h"

#include <algorithm>

namespace snns {
namespace {

constexpr size_t kShownWidth = 76;  // characters of a long line shown around the spot

std::string printable(const std::string& text) {
  std::string out;
  for (char c : text) {
    unsigned char u = static_cast<unsigned char>(c);
    if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (u < 0x20 || u == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else out += c;
    if (out.size() > 60) { out += "..."; break; }
  }
  return out;
}

std::string compose(const std::string& place, const std::string& message, const std::string& near) {
  std::string text = place + ": " + message;
  if (!near.empty()) text += " (near \"" + printable(near) + "\")";
  return text;
}

// One character cell per byte, so that the caret stays under its byte.
char shown(char c) {
  unsigned char u = static_cast<unsigned char>(c);
  if (c == '\t') return ' ';
  return (u < 0x20 || u >= 0x7f) ? '?' : c;
}

}  // namespace

FileError::FileError(std::string file, int line, std::string message, std::string near, int column,
                     std::string source_line)
    : std::runtime_error(compose(file + ":" + std::to_string(line), message, near)),
      file_(std::move(file)), line_(line), column_(column), message_(std::move(message)), near_(std::move(near)),
      source_line_(std::move(source_line)) {}

std::string diagnostic(const FileError& error) {
  if (error.column() <= 0) return std::string(error.what()) + "\n";
  std::string text = compose(error.file() + ":" + std::to_string(error.line()) + ":" + std::to_string(error.column()),
                             error.message(), error.near()) + "\n";
  std::string line = error.source_line();
  if (!line.empty() && line.back() == '\r') line.pop_back();
  size_t caret = static_cast<size_t>(error.column()) - 1;
  std::string prefix, suffix;
  if (line.size() > kShownWidth) {
    size_t begin = caret > kShownWidth / 2 ? caret - kShownWidth / 2 : 0;
    begin = std::min(begin, line.size() - kShownWidth);
    if (begin > 0) prefix = "...";
    if (begin + kShownWidth < line.size()) suffix = "...";
    line = line.substr(begin, kShownWidth);
    caret = caret - begin + prefix.size();
  }
  for (char& c : line) c = shown(c);
  text += prefix + line + suffix + "\n";
  text += std::string(caret, ' ') + "^\n";
  return text;
}

}  // namespace snns
