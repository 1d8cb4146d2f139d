#include "formats/error.h"

namespace snns {
namespace {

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

std::string compose(const std::string& file, int line, const std::string& message,
                    const std::string& near) {
  std::string text = file + ":" + std::to_string(line) + ": " + message;
  if (!near.empty()) text += " (near \"" + printable(near) + "\")";
  return text;
}

}  // namespace

FileError::FileError(std::string file, int line, std::string message, std::string near)
    : std::runtime_error(compose(file, line, message, near)),
      file_(std::move(file)), line_(line), message_(std::move(message)), near_(std::move(near)) {}

}  // namespace snns
