#pragma once
// The tokens of SNNS's batch language, as batchman's scanner (scan1.l) cuts
// a program: keywords and the operators' several spellings, integers,
// reals, strings, identifiers, and the statement delimiters (a newline or
// ';'). Like flex, the scanner takes the longest match at each spot
// ("=<" is one token, "1e3" a real, "5." the integer 5 and a stray '.').
#include <string>
#include <string_view>
#include <vector>

namespace batch {

enum class Tok {
  End,        // end of the program text
  Delimiter,  // '\n' or ';'
  Int,        // 42
  Real,       // 1.5, .5, 1e3, 0.7E-12
  String,     // "text" (no tab, no newline, not empty)
  True,
  False,
  Ident,      // [_a-zA-Z][_a-zA-Z0-9]*
  // keywords
  For, To, Do, EndFor, If, Then, Else, EndIf, While, EndWhile, Repeat, Until, Break, Continue,
  // operators
  Not,      // not !
  Sqrt, Ln, Log,
  Pow,      // ^ **
  Div,      // div
  Mod,      // mod %
  And,      // and &&
  Or,       // or ||
  Assign,   // := =
  Eq,       // ==
  NotEq,    // <> !=
  Less, LessEq,        // <   <= =<
  Greater, GreaterEq,  // >   >= =>
  Plus, Minus, Times, Slash,
  LParen, RParen, Comma,
  Invalid,  // a character or string the scanner refused (already reported)
};

struct Token {
  Tok kind = Tok::End;
  std::string text;  // as written; a string's text without its quotes
  int line = 1;      // 1-based
  int column = 1;    // 1-based, in bytes
  long int_value = 0;
  double real_value = 0;
};

// A lexical or syntax error: where, and batchman's message where it has one.
struct Diagnostic {
  int line = 0;
  int column = 0;
  std::string message;
  std::string near;  // the offending text, when it helps
};

// Every token of `text`, ending with one Tok::End. Refused characters and
// strings become Tok::Invalid tokens, each with a diagnostic in `errors`.
std::vector<Token> tokenize(std::string_view text, std::vector<Diagnostic>& errors);

// How a token kind is named in messages ("'endfor'", "a number", ...).
std::string describe(Tok kind);

}  // namespace batch
