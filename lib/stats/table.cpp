#include "lib/stats/table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lib/stats/summary.h"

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
    lines_.push_back(static_cast<int>(i) + 1);
  }
}

Table::Table(std::string file, std::vector<std::string> header, std::vector<std::vector<std::string>> rows,
             std::vector<int> lines)
    : file_(std::move(file)), header_(std::move(header)), rows_(std::move(rows)), lines_(std::move(lines)) {
  lines_.resize(rows_.size(), 0);
  for (std::size_t i = 0; i < header_.size(); ++i) header_text_ += (i ? "\t" : "") + header_[i];
}

namespace {

double number(const Table& table, std::size_t r, std::size_t c) {
  const std::string& cell = table.cell(r, c);
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end || !std::isfinite(value))
    throw TableError(table.file(), table.line(r), table.header()[c] + " is not a number", cell);
  return value;
}

}  // namespace

void check_numbers(const Table& table) {
  for (std::size_t r = 0; r < table.rows(); ++r)
    for (std::size_t c = 0; c < table.header().size(); ++c) number(table, r, c);
}

void check_increasing(const Table& table, const std::string& column) {
  const std::size_t c = table.column(column);
  for (std::size_t r = 1; r < table.rows(); ++r)
    if (!(number(table, r, c) > number(table, r - 1, c)))
      throw TableError(table.file(), table.line(r), column + " does not increase", table.cell(r, c));
}

namespace {

// A table of some of `table`'s rows, each keeping its line.
Table rows_of(const Table& table, const std::vector<std::size_t>& kept) {
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
  for (std::size_t r : kept) {
    rows.push_back(table.row(r));
    lines.push_back(table.line(r));
  }
  return Table(table.file(), table.header(), rows, lines);
}

std::string digits(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

Table where(const Table& table, const std::string& column, const std::string& value) {
  const std::size_t c = table.column(column);
  std::vector<std::size_t> kept;
  for (std::size_t r = 0; r < table.rows(); ++r)
    if (table.cell(r, c) == value) kept.push_back(r);
  return rows_of(table, kept);
}

Table smallest(const Table& table, const std::string& column) {
  const std::size_t c = table.column(column);
  std::vector<std::size_t> best;
  double least = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.cell(r, c).empty()) continue;
    const double x = number(table, r, c);
    if (best.empty() || x < least) best = {r}, least = x;
  }
  return rows_of(table, best);
}

Table columns(const Table& table, const std::vector<std::string>& names) {
  std::vector<std::size_t> index;
  for (const std::string& name : names) index.push_back(table.column(name));
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    rows.emplace_back();
    for (std::size_t c : index) rows.back().push_back(table.cell(r, c));
    lines.push_back(table.line(r));
  }
  return Table(table.file(), names, rows, lines);
}

Table summary(const Table& table, const std::vector<std::string>& names, double confidence) {
  if (table.rows() == 0) throw std::invalid_argument(table.file() + ": no rows to sum up");
  std::vector<std::string> header{"n", "df"}, row{std::to_string(table.rows()), std::to_string(table.rows() - 1)};
  for (const std::string& name : names) {
    const std::size_t c = table.column(name);
    std::vector<double> values;
    for (std::size_t r = 0; r < table.rows(); ++r) values.push_back(number(table, r, c));
    const Summary s = summarise(values, confidence);
    for (const char* part : {"_mean", "_sd", "_ci_lo", "_ci_hi"}) header.push_back(name + part);
    for (double v : {s.mean, s.sd, s.lo, s.hi}) row.push_back(digits(v));
  }
  return Table(table.file(), header, {row});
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
