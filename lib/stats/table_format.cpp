#include "lib/stats/table_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace stats {
namespace {

// One piece of a format: literal text, or a conversion ("%08.3f").
struct Piece {
  std::string text;
  char conversion = 0;  // 0: literal
};

std::vector<Piece> parse(const std::string& format) {
  std::vector<Piece> pieces(1);
  for (std::size_t i = 0; i < format.size(); ++i) {
    const char c = format[i];
    if (c == '\\' && i + 1 < format.size()) {
      const char e = format[++i];
      pieces.back().text += e == 't' ? '\t' : e == 'n' ? '\n' : e;
      continue;
    }
    if (c != '%') {
      pieces.back().text += c;
      continue;
    }
    if (i + 1 < format.size() && format[i + 1] == '%') {
      pieces.back().text += '%';
      ++i;
      continue;
    }
    std::size_t end = i + 1;
    while (end < format.size() && std::strchr("-+ #0123456789.", format[end])) ++end;
    if (end == format.size() || !std::strchr("sdifeEgG", format[end]))
      throw std::invalid_argument("the format \"" + format + "\" has a conversion other than %s, %d, %i, %f, %e, %g");
    pieces.push_back({format.substr(i, end - i), format[end]});
    pieces.push_back({});
    i = end;
  }
  return pieces;
}

}  // namespace

std::string format_rows(const Table& table, const std::string& format) {
  const std::vector<Piece> pieces = parse(format);
  std::size_t conversions = 0;
  for (const Piece& p : pieces) conversions += p.conversion != 0;
  if (conversions != table.header().size())
    throw std::invalid_argument("the format \"" + format + "\" takes " + std::to_string(conversions) +
                                " cells, the rows have " + std::to_string(table.header().size()));
  std::string out;
  char text[512];
  for (std::size_t r = 0; r < table.rows(); ++r) {
    std::size_t column = 0;
    for (const Piece& p : pieces) {
      if (!p.conversion) {
        out += p.text;
        continue;
      }
      const std::string& cell = table.cell(r, column++);
      if (p.conversion == 's') {
        std::snprintf(text, sizeof text, (p.text + "s").c_str(), cell.c_str());
        out += text;
        continue;
      }
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end || !std::isfinite(value))
        throw TableError(table.file(), table.line(r), table.header()[column - 1] + " is not a number", cell);
      if (p.conversion == 'd' || p.conversion == 'i')
        std::snprintf(text, sizeof text, (p.text + "lld").c_str(), static_cast<long long>(std::llround(value)));
      else
        std::snprintf(text, sizeof text, (p.text + p.conversion).c_str(), value);
      out += text;
    }
    out += '\n';
  }
  return out;
}

}  // namespace stats
