#pragma once
// The character level of SNNS 4.3's .net loader (shared/snns/FORMATS.md §2):
// a stream with stdio's one-character pushback, SNNS's line read (fgets with
// MAX_LIN_LEN), the scanf conversions the loader uses, and the loader's
// little helpers (comments, '|', ',', dash lines). Every read says what it
// found; none keeps an error state. Nothing here knows the sections.
#include <climits>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace snns {

// Line and column (both 1-based) of a character offset.
struct TextPosition {
  int line = 1;
  int column = 1;
};

// What a helper that looks for one thing found.
enum class Found {
  Yes,
  No,   // something else, left unread
  End,  // end of input
};

// What SNNS's dash-line matcher (matchHead) found.
enum class DashLine {
  Yes,        // the line of dashes and '|', and its newline
  No,         // no dash line here (what was read of it stays read)
  Malformed,  // dashes, but not the expected number of columns
  End,        // end of input on the way
};

// getSymbol: a name of printable characters up to ',' or '|'.
struct Symbol {
  enum Status { Ok, End, TooLong, Empty } status = Ok;
  std::string text;
};

class SnnsScanner {
 public:
  static constexpr int kEof = -1;
  static constexpr size_t kMaxLine = 250;  // SNNS's MAX_LIN_LEN

  explicit SnnsScanner(std::string_view text) : text_(text) {}

  // ---- the stream ----
  int get() { return pos_ < text_.size() ? static_cast<unsigned char>(text_[pos_++]) : kEof; }
  void unget(int c) {
    if (c != kEof) --pos_;
  }
  size_t offset() const { return pos_; }
  TextPosition position(size_t offset) const;
  TextPosition position() const { return position(pos_); }
  // The line holding `offset`, without its newline.
  std::string_view line_text(size_t offset) const;

  // fgets(MAX_LIN_LEN): up to and including '\n', 250 characters at most.
  std::string read_line();

  // ---- scanf conversions; each skips leading whitespace first ----
  // A literal format: each space stands for any run of whitespace (none
  // included), other characters must follow exactly. A mismatch stays
  // unread; End means the input ended at a literal character.
  Found literals(std::string_view format);
  // One character, no whitespace skipped ("%c"-like match of a literal
  // that directly follows the previous conversion).
  bool character(char expected);
  // "%d" with glibc's result for out-of-range numbers; `width` as in "%4d".
  std::optional<int> integer(int width = INT_MAX);
  // "%f": reads as much as can still become a number, then converts.
  std::optional<float> real();
  // "%250s": a run of non-whitespace, cut after `width` characters.
  std::optional<std::string> word(size_t width = kMaxLine);

  // ---- SNNS's loader helpers ----
  // Skips whitespace and '#' comment lines; false at the end of input.
  bool skip_comments();
  // Skips whitespace; false at the end of input.
  bool skip_space();
  // Whitespace then a newline (getNL); a non-space stays unread.
  Found newline();
  // Whitespace then '|' (getPipe).
  Found pipe();
  // Whitespace, ',' and the whitespace after it (comma).
  Found comma();
  // Whitespace, then whether a letter follows (left unread) (get_alpha).
  Found letter();
  Symbol symbol();
  // A dash line with `columns` + 1 columns: "---|---...---" then newline.
  DashLine dash_line(int columns);

 private:
  // The first character that is no whitespace (consumed), or kEof.
  int next_non_space();

  std::string_view text_;
  size_t pos_ = 0;
};

}  // namespace snns
