#include "formats/snns_scanner.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "formats/char_class.h"

namespace snns {
namespace {

int lower(int c) { return (c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c; }
bool is_symbol_char(int c) { return is_graph(c) && c != ',' && c != '|'; }

}  // namespace

TextPosition SnnsScanner::position(size_t offset) const {
  offset = std::min(offset, text_.size());
  size_t newline = offset == 0 ? std::string_view::npos : text_.rfind('\n', offset - 1);
  size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
  TextPosition p;
  p.line = 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<long>(offset), '\n'));
  p.column = 1 + static_cast<int>(offset - line_start);
  return p;
}

std::string_view SnnsScanner::line_text(size_t offset) const {
  offset = std::min(offset, text_.size());
  size_t newline = offset == 0 ? std::string_view::npos : text_.rfind('\n', offset - 1);
  size_t begin = newline == std::string_view::npos ? 0 : newline + 1;
  size_t end = std::min(text_.find('\n', offset), text_.size());
  return text_.substr(begin, end - begin);
}

std::string SnnsScanner::read_line() {
  std::string line;
  while (line.size() < kMaxLine) {
    int c = get();
    if (c == kEof) break;
    line += static_cast<char>(c);
    if (c == '\n') break;
  }
  return line;
}

int SnnsScanner::next_non_space() {
  int c;
  do c = get();
  while (is_space(c));
  return c;
}

Found SnnsScanner::literals(std::string_view format) {
  for (char f : format) {
    if (is_space(static_cast<unsigned char>(f))) {
      unget(next_non_space());
      continue;
    }
    int c = get();
    if (c == kEof) return Found::End;
    if (c != static_cast<unsigned char>(f)) {
      unget(c);
      return Found::No;
    }
  }
  return Found::Yes;
}

bool SnnsScanner::character(char expected) {
  int c = get();
  if (c == static_cast<unsigned char>(expected)) return true;
  unget(c);
  return false;
}

std::optional<int> SnnsScanner::integer(int width) {
  int c = next_non_space();
  if (c == kEof) return std::nullopt;
  int used = 0;
  bool negative = false;
  if (c == '+' || c == '-') {
    negative = c == '-';
    ++used;
    if (used >= width) return std::nullopt;
    c = get();
  }
  if (!is_digit(c)) {
    unget(c);
    return std::nullopt;
  }
  // glibc converts with strtol (saturating at the 64-bit range) and stores
  // the low 32 bits.
  constexpr unsigned long long kMinMagnitude = static_cast<unsigned long long>(LLONG_MAX) + 1;
  unsigned long long magnitude = 0;
  bool saturated = false;
  while (is_digit(c) && used < width) {
    ++used;
    const unsigned digit = static_cast<unsigned>(c - '0');
    // Checked before the step, so that 64 bits never wrap.
    if (saturated || magnitude > (kMinMagnitude - digit) / 10) saturated = true;
    else magnitude = magnitude * 10 + digit;
    c = get();
  }
  unget(c);
  long long v;
  if (negative) v = (saturated || magnitude >= kMinMagnitude) ? LLONG_MIN : -static_cast<long long>(magnitude);
  else v = (saturated || magnitude > static_cast<unsigned long long>(LLONG_MAX)) ? LLONG_MAX : static_cast<long long>(magnitude);
  return static_cast<int>(static_cast<std::uint32_t>(static_cast<unsigned long long>(v)));
}

std::optional<float> SnnsScanner::real() {
  int c = next_non_space();
  if (c == kEof) return std::nullopt;
  std::string text;
  auto take = [&] {
    text += static_cast<char>(c);
    c = get();
  };
  // Takes `word` case-insensitively; false (the mismatch unread) if it is
  // not there.
  auto take_word = [&](const char* word) {
    for (const char* w = word; *w; ++w) {
      if (lower(c) != *w) {
        unget(c);
        return false;
      }
      take();
    }
    return true;
  };
  if (c == '+' || c == '-') take();
  if (lower(c) == 'i' || lower(c) == 'n') {
    bool inf = lower(c) == 'i';
    if (!take_word(inf ? "inf" : "nan")) return std::nullopt;
    if (inf && lower(c) == 'i' && !take_word("inity")) return std::nullopt;
  } else {
    bool hex = false;
    if (c == '0') {
      take();
      if (lower(c) == 'x') {
        hex = true;
        take();
      }
    }
    auto digit = [&](int ch) { return hex ? is_xdigit(ch) : is_digit(ch); };
    while (digit(c)) take();
    if (c == '.') {
      take();
      while (digit(c)) take();
    }
    if (lower(c) == (hex ? 'p' : 'e')) {
      take();
      if (c == '+' || c == '-') take();
      while (is_digit(c)) take();
    }
  }
  unget(c);
  // A prefix that is no complete number ("1e", "-") fails, as in glibc.
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  float v = std::strtof(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

std::optional<std::string> SnnsScanner::word(size_t width) {
  int c = next_non_space();
  if (c == kEof) return std::nullopt;
  std::string value;
  while (c != kEof && !is_space(c) && value.size() < width) {
    value += static_cast<char>(c);
    c = get();
  }
  unget(c);
  return value;
}

bool SnnsScanner::skip_comments() {
  int c;
  for (;;) {
    c = next_non_space();
    if (c != '#') break;
    do c = get();
    while (c != kEof && c != '\n');
  }
  if (c == kEof) return false;
  unget(c);
  return true;
}

bool SnnsScanner::skip_space() {
  int c = next_non_space();
  unget(c);
  return c != kEof;
}

Found SnnsScanner::newline() {
  int c;
  do {
    c = get();
    if (c == '\n') return Found::Yes;
  } while (is_space(c));
  if (c == kEof) return Found::End;
  unget(c);
  return Found::No;
}

Found SnnsScanner::pipe() {
  int c = next_non_space();
  if (c == '|') return Found::Yes;
  if (c == kEof) return Found::End;
  unget(c);
  return Found::No;
}

Found SnnsScanner::comma() {
  int c = next_non_space();
  if (c == kEof) return Found::End;
  if (c != ',') {
    unget(c);
    return Found::No;
  }
  unget(next_non_space());
  return Found::Yes;
}

Found SnnsScanner::letter() {
  int c = next_non_space();
  if (c == kEof) return Found::End;
  unget(c);
  return is_alpha(c) ? Found::Yes : Found::No;
}

Symbol SnnsScanner::symbol() {
  Symbol symbol;
  int c = next_non_space();
  if (c == kEof) {
    symbol.status = Symbol::End;
    return symbol;
  }
  while (is_symbol_char(c)) {
    if (symbol.text.size() >= kMaxLine) {
      while (is_symbol_char(c)) c = get();
      unget(c);
      symbol.status = Symbol::TooLong;
      return symbol;
    }
    symbol.text += static_cast<char>(c);
    c = get();
  }
  unget(c);
  if (symbol.text.empty()) symbol.status = Symbol::Empty;
  return symbol;
}

DashLine SnnsScanner::dash_line(int columns) {
  int c = get();
  if (c != '-') {
    unget(c);
    return DashLine::No;
  }
  for (int i = 0; i < columns; ++i) {
    if (get() != '-') return DashLine::No;
    do c = get();
    while (c == '-');
    if (c != '|') return DashLine::Malformed;
  }
  if (get() != '-') return DashLine::Malformed;
  do c = get();
  while (c == '-');
  if (c == kEof) return DashLine::End;
  unget(c);
  switch (newline()) {
    case Found::Yes: return DashLine::Yes;
    case Found::End: return DashLine::End;
    case Found::No: break;
  }
  return DashLine::No;
}

}  // namespace snns
