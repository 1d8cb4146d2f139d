#include "lib/batch/lexer.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <utility>

namespace batch {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool ident_start(char c) { return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool ident_char(char c) { return ident_start(c) || is_digit(c); }

// Whole words only: flex prefers the longer identifier ("format" is not
// "for" followed by "mat").
Tok keyword(std::string_view word) {
  static const std::pair<std::string_view, Tok> table[] = {
      {"for", Tok::For},       {"to", Tok::To},         {"do", Tok::Do},           {"endfor", Tok::EndFor},
      {"if", Tok::If},         {"then", Tok::Then},     {"else", Tok::Else},       {"endif", Tok::EndIf},
      {"while", Tok::While},   {"endwhile", Tok::EndWhile}, {"repeat", Tok::Repeat}, {"until", Tok::Until},
      {"break", Tok::Break},   {"continue", Tok::Continue}, {"not", Tok::Not},     {"sqrt", Tok::Sqrt},
      {"ln", Tok::Ln},         {"log", Tok::Log},       {"div", Tok::Div},         {"mod", Tok::Mod},
      {"and", Tok::And},       {"or", Tok::Or},         {"TRUE", Tok::True},       {"FALSE", Tok::False},
  };
  for (const auto& [name, kind] : table)
    if (name == word) return kind;
  return Tok::Ident;
}

// Operators, two-character spellings first (the longest match wins).
struct Spelling {
  std::string_view text;
  Tok kind;
};
constexpr Spelling kOperators[] = {
    {":=", Tok::Assign}, {"==", Tok::Eq},        {">=", Tok::GreaterEq}, {"=>", Tok::GreaterEq},
    {"<=", Tok::LessEq}, {"=<", Tok::LessEq},    {"<>", Tok::NotEq},     {"!=", Tok::NotEq},
    {"**", Tok::Pow},    {"&&", Tok::And},       {"||", Tok::Or},        {"=", Tok::Assign},
    {"!", Tok::Not},     {"^", Tok::Pow},        {"%", Tok::Mod},        {"<", Tok::Less},
    {">", Tok::Greater}, {"+", Tok::Plus},       {"-", Tok::Minus},      {"*", Tok::Times},
    {"/", Tok::Slash},   {"(", Tok::LParen},     {")", Tok::RParen},     {",", Tok::Comma},
    {";", Tok::Delimiter},
};

class Scanner {
 public:
  Scanner(std::string_view text, std::vector<Diagnostic>& errors) : text_(text), errors_(errors) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    for (;;) {
      skip_blanks();
      Token t;
      t.line = line_;
      t.column = static_cast<int>(p_ - line_start_) + 1;
      if (p_ >= text_.size()) {
        t.kind = Tok::End;
        tokens.push_back(std::move(t));
        return tokens;
      }
      scan(t);
      tokens.push_back(std::move(t));
    }
  }

 private:
  char at(size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

  void skip_blanks() {
    for (;;) {
      const char c = at(p_);
      if (p_ < text_.size() && (c == ' ' || c == '\t')) ++p_;
      else if (c == '\r' && at(p_ + 1) == '\n') ++p_;  // a DOS line end is a line end (batchman refuses the '\r')
      else if (c == '#') {
        while (p_ < text_.size() && text_[p_] != '\n') ++p_;
      } else return;
    }
  }

  void error(const Token& t, std::string message, std::string near = {}) {
    errors_.push_back({t.line, t.column, std::move(message), std::move(near)});
  }

  void scan(Token& t) {
    const char c = text_[p_];
    if (c == '\n') {
      t.kind = Tok::Delimiter;
      t.text = "\n";
      ++p_;
      ++line_;
      line_start_ = p_;
    } else if (is_digit(c) || (c == '.' && is_digit(at(p_ + 1)))) {
      scan_number(t);
    } else if (ident_start(c)) {
      const size_t begin = p_;
      while (ident_char(at(p_))) ++p_;
      t.text = std::string(text_.substr(begin, p_ - begin));
      t.kind = keyword(t.text);
    } else if (c == '"') {
      scan_string(t);
    } else {
      for (const Spelling& s : kOperators)
        if (text_.substr(p_, s.text.size()) == s.text) {
          t.kind = s.kind;
          t.text = std::string(s.text);
          p_ += s.text.size();
          return;
        }
      t.kind = Tok::Invalid;
      t.text = std::string(1, c);
      ++p_;
      error(t, "don't know what to do with the " + printable(c));
    }
  }

  static std::string printable(char c) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) return std::string(1, c);
    static const char* hex = "0123456789abcdef";
    return std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
  }

  // DIGIT [0-9]+ and REAL [0-9]*"."?[0-9]+([eE][+-]?[0-9]+)?, the longer
  // match winning and DIGIT on a tie.
  void scan_number(Token& t) {
    const size_t begin = p_;
    size_t q = p_;
    while (is_digit(at(q))) ++q;
    const size_t int_end = q;
    size_t real_end = q;
    if (at(q) == '.' && is_digit(at(q + 1))) {
      q += 1;
      while (is_digit(at(q))) ++q;
      real_end = q;
    }
    if (real_end > begin && (at(real_end) == 'e' || at(real_end) == 'E')) {
      size_t e = real_end + 1;
      if (at(e) == '+' || at(e) == '-') ++e;
      if (is_digit(at(e))) {
        while (is_digit(at(e))) ++e;
        real_end = e;
      }
    }
    if (real_end > int_end) {
      t.kind = Tok::Real;
      p_ = real_end;
      t.text = std::string(text_.substr(begin, p_ - begin));
      t.real_value = std::strtod(t.text.c_str(), nullptr);
      return;
    }
    p_ = int_end;
    t.text = std::string(text_.substr(begin, p_ - begin));
    errno = 0;
    const long long v = std::strtoll(t.text.c_str(), nullptr, 10);
    if (errno == ERANGE || v > INT_MAX) {
      // batchman's atoi() would silently wrap; its integers are C ints.
      t.kind = Tok::Invalid;
      error(t, "integer constant out of range (integers are 32-bit; write a real, e.g. " + t.text + ".0)", t.text);
      return;
    }
    t.kind = Tok::Int;
    t.int_value = static_cast<long>(v);
  }

  void scan_string(Token& t) {
    ++p_;  // the opening quote
    const size_t begin = p_;
    while (p_ < text_.size() && text_[p_] != '"' && text_[p_] != '\n' && text_[p_] != '\t') ++p_;
    t.text = std::string(text_.substr(begin, p_ - begin));
    if (at(p_) == '"') {
      ++p_;
      if (t.text.empty()) {
        t.kind = Tok::Invalid;
        error(t, "empty string");
        return;
      }
      t.kind = Tok::String;
      return;
    }
    t.kind = Tok::Invalid;
    if (at(p_) == '\t') {
      Token spot = t;
      spot.column = t.column + 1 + static_cast<int>(p_ - begin);
      error(spot, "invalid character in string: a tab");
      while (p_ < text_.size() && text_[p_] != '"' && text_[p_] != '\n') ++p_;
      if (at(p_) == '"') ++p_;
      return;
    }
    error(t, "unterminated string (a string ends on its line)");
  }

  std::string_view text_;
  std::vector<Diagnostic>& errors_;
  size_t p_ = 0;
  size_t line_start_ = 0;
  int line_ = 1;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text, std::vector<Diagnostic>& errors) {
  return Scanner(text, errors).run();
}

std::string describe(Tok kind) {
  switch (kind) {
    case Tok::End: return "the end of the program";
    case Tok::Delimiter: return "the end of the statement";
    case Tok::Int: return "an integer";
    case Tok::Real: return "a real";
    case Tok::String: return "a string";
    case Tok::True: return "'TRUE'";
    case Tok::False: return "'FALSE'";
    case Tok::Ident: return "a name";
    case Tok::For: return "'for'";
    case Tok::To: return "'to'";
    case Tok::Do: return "'do'";
    case Tok::EndFor: return "'endfor'";
    case Tok::If: return "'if'";
    case Tok::Then: return "'then'";
    case Tok::Else: return "'else'";
    case Tok::EndIf: return "'endif'";
    case Tok::While: return "'while'";
    case Tok::EndWhile: return "'endwhile'";
    case Tok::Repeat: return "'repeat'";
    case Tok::Until: return "'until'";
    case Tok::Break: return "'break'";
    case Tok::Continue: return "'continue'";
    case Tok::Not: return "'not'";
    case Tok::Sqrt: return "'sqrt'";
    case Tok::Ln: return "'ln'";
    case Tok::Log: return "'log'";
    case Tok::Pow: return "'^'";
    case Tok::Div: return "'div'";
    case Tok::Mod: return "'mod'";
    case Tok::And: return "'and'";
    case Tok::Or: return "'or'";
    case Tok::Assign: return "':='";
    case Tok::Eq: return "'=='";
    case Tok::NotEq: return "'<>'";
    case Tok::Less: return "'<'";
    case Tok::LessEq: return "'<='";
    case Tok::Greater: return "'>'";
    case Tok::GreaterEq: return "'>='";
    case Tok::Plus: return "'+'";
    case Tok::Minus: return "'-'";
    case Tok::Times: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::Comma: return "','";
    case Tok::Invalid: return "an invalid token";
  }
  return "a token";
}

}  // namespace batch
