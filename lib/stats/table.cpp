#include "lib/stats/table.h"

#include <algorithm>

namespace stats {
namespace {

std::string located(const std::string& file, int line, const std::string& message, const std::string& near) {
  std::string text = file + ":" + std::to_string(line) + ": " + message;
  if (!near.empty()) {
    std::string shown;
    for (char c : near) shown += c == '\t' ? std::string("\\t") : std::string(1, c);
    text += " (near \"" + shown + "\")";
  }
  return text;
}

}  // namespace

TableError::TableError(std::string file, int line, std::string message, std::string near)
    : std::runtime_error(located(file, line, message, near)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)),
      near_(std::move(near)) {}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

Table::Table(const std::string& text, const std::string& file) : file_(file) {
  std::vector<std::string> lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.empty()) throw TableError(file, 1, "empty file: no header");
  header_text_ = lines[0];
  header_ = split(lines[0], '\t');
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> fields = split(lines[i], '\t');
    if (fields.size() != header_.size())
      throw TableError(file, static_cast<int>(i) + 1,
                       std::to_string(fields.size()) + " fields where the header has " + std::to_string(header_.size()),
                       lines[i]);
    rows_.push_back(std::move(fields));
  }
}

bool Table::has_column(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::size_t Table::column(const std::string& name) const {
  const auto first = std::find(header_.begin(), header_.end(), name);
  if (first == header_.end()) throw TableError(file_, 1, "no column \"" + name + "\" in the header", header_text_);
  if (std::find(first + 1, header_.end(), name) != header_.end())
    throw TableError(file_, 1, "column \"" + name + "\" appears twice", header_text_);
  return static_cast<std::size_t>(first - header_.begin());
}

}  // namespace stats
