#include "formats/pattern_file.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <set>
#include <stdexcept>

#include "formats/char_class.h"
#include "formats/error.h"
#include "formats/number_text.h"

namespace snns {
namespace {

// ---------------------------------------------------------------------------
// Scanner: the token rules of SNNS's pattern scanner (FORMATS.md §1.2),
// found by longest match, ties going to the earlier rule.

enum class Tok {
  End,
  LBracket,
  RBracket,
  Version,
  Number,
  VersionHeader,
  GeneratedAt,
  NoOfPatterns,
  NoOfInput,
  NoOfOutput,
  NoOfVarInDims,
  NoOfVarOutDims,
  MaxInDims,
  MaxOutDims,
  NoOfClasses,
  ClassRedistribution,
  RemapFunction,
  RemapParameters,
  Name,
  Error,
  // Not tokens: what the scanner skips.
  Blank,
  LineBreak,
};

struct Token {
  Tok kind = Tok::End;
  std::string_view text;
  int line = 1;
};

// Header keywords in rule order. Those with `colon` take optional blanks and
// a colon after the words, as one token.
struct Keyword {
  std::string_view words;
  bool colon;
  Tok kind;
};
constexpr Keyword kKeywords[] = {
    {"SNNS pattern definition file", false, Tok::VersionHeader},
    {"No. of patterns", true, Tok::NoOfPatterns},
    {"No. of input units", true, Tok::NoOfInput},
    {"No. of output units", true, Tok::NoOfOutput},
    {"No. of variable input dimensions", true, Tok::NoOfVarInDims},
    {"No. of variable output dimensions", true, Tok::NoOfVarOutDims},
    {"Maximum input dimensions", true, Tok::MaxInDims},
    {"Maximum output dimensions", true, Tok::MaxOutDims},
    {"No. of classes", true, Tok::NoOfClasses},
    {"Class redistribution", true, Tok::ClassRedistribution},
    {"Remap function", true, Tok::RemapFunction},
    {"Remap parameters", true, Tok::RemapParameters},
};

constexpr char kEndOfText = '\x1a';

bool is_blank(char c) { return c == ' ' || c == '\t'; }
// `free` in the scanner: anything up to the end of the line.
bool is_free(char c) { return c != '\r' && c != '\n' && c != kEndOfText; }
bool is_name_char(char c) {
  return c != ' ' && c != '#' && c != '\t' && c != '\r' && c != '\n' && c != kEndOfText;
}
// The error token's characters include CR and '#' (the CR pitfall).
bool is_error_char(char c) {
  return c != ' ' && c != '\t' && c != '\n' && c != '[' && c != ']' && c != kEndOfText;
}

class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  // The next token; numbers come back as names when `numbers_as_names`
  // (SNNS reads class names that way).
  Token next(bool numbers_as_names) {
    for (;;) {
      if (pos_ >= text_.size()) return end_token();
      Tok kind = Tok::Error;
      size_t length = match(kind);
      Token token{kind, text_.substr(pos_, length), line_};
      pos_ += length;
      switch (kind) {
        case Tok::Blank:
          continue;
        case Tok::LineBreak:
          ++line_;
          continue;
        case Tok::End:
          pos_ = text_.size();  // everything after Ctrl-Z is ignored
          return end_token();
        case Tok::Number:
          if (numbers_as_names) token.kind = Tok::Name;
          return token;
        default:
          return token;
      }
    }
  }

 private:
  Token end_token() const {
    // SNNS counts the line after the last line break; name the last line.
    return Token{Tok::End, {}, ends_with_break_ && line_ > 1 ? line_ - 1 : line_};
  }

  char at(size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

  template <class Predicate>
  size_t run(size_t from, Predicate pred) const {
    size_t i = from;
    while (i < text_.size() && pred(text_[i])) ++i;
    return i - from;
  }

  size_t digits(size_t from) const { return run(from, is_digit); }

  // Length of an exponent [Ee][-+]?D+ at `from`, or 0.
  size_t exponent(size_t from) const {
    char c = at(from);
    if (c != 'e' && c != 'E') return 0;
    size_t i = from + 1;
    if (at(i) == '+' || at(i) == '-') ++i;
    size_t d = digits(i);
    return d == 0 ? 0 : i + d - from;
  }

  // Longest of [-+]?D+, [-+]?D+E, [-+]?D+.D*E?, [-+]?D*.D+E?.
  size_t number() const {
    size_t i = pos_;
    if (at(i) == '+' || at(i) == '-') ++i;
    size_t int_digits = digits(i);
    size_t j = i + int_digits;
    size_t best = 0;
    if (int_digits > 0) best = std::max(best, j + exponent(j) - pos_);
    if (at(j) == '.') {
      size_t frac_digits = digits(j + 1);
      if (int_digits > 0 || frac_digits > 0) {
        size_t k = j + 1 + frac_digits;
        best = std::max(best, k + exponent(k) - pos_);
      }
    }
    return best;
  }

  // [Vv]D+.D+ optionally followed by '-' and the rest of the line.
  size_t version() const {
    char c = at(pos_);
    if (c != 'V' && c != 'v') return 0;
    size_t major = digits(pos_ + 1);
    if (major == 0 || at(pos_ + 1 + major) != '.') return 0;
    size_t minor = digits(pos_ + 2 + major);
    if (minor == 0) return 0;
    size_t i = pos_ + 2 + major + minor;
    if (at(i) == '-') i += 1 + run(i + 1, is_free);
    return i - pos_;
  }

  static bool keyword_start(char c) {
    if (c == 'g') return true;  // "generated at"
    for (const Keyword& k : kKeywords)
      if (!k.words.empty() && k.words[0] == c) return true;
    return false;
  }

  size_t keyword(const Keyword& k) const {
    if (text_.compare(pos_, k.words.size(), k.words) != 0) return 0;
    size_t i = pos_ + k.words.size();
    if (!k.colon) return i - pos_;
    i += run(i, is_blank);
    return at(i) == ':' ? i + 1 - pos_ : 0;
  }

  size_t generated_at() const {
    static constexpr std::string_view kWords = "generated at";
    if (text_.compare(pos_, kWords.size(), kWords) != 0) return 0;
    return kWords.size() + run(pos_ + kWords.size(), is_free);
  }

  // Finds the rule that wins at pos_ and returns its length.
  size_t match(Tok& kind) {
    size_t best = 0;
    auto consider = [&](Tok k, size_t length) {
      if (length > best) {
        best = length;
        kind = k;
      }
    };
    char c = text_[pos_];
    if (c == '#') consider(Tok::Blank, 1 + run(pos_ + 1, is_free));  // comment
    consider(Tok::Blank, run(pos_, is_blank));
    if (c == '\r') consider(Tok::LineBreak, at(pos_ + 1) == '\n' && pos_ + 1 < text_.size() ? 2 : 1);
    if (c == '\n') consider(Tok::LineBreak, 1);
    if (c == kEndOfText) consider(Tok::End, 1);
    if (c == '[') consider(Tok::LBracket, 1);
    if (c == ']') consider(Tok::RBracket, 1);
    consider(Tok::Version, version());
    consider(Tok::Number, number());
    // A keyword can only match where its first letter stands: most tokens
    // are numbers, which start with none.
    if (keyword_start(c)) {
      consider(Tok::VersionHeader, keyword(kKeywords[0]));
      consider(Tok::GeneratedAt, generated_at());
      for (size_t i = 1; i < std::size(kKeywords); ++i) consider(kKeywords[i].kind, keyword(kKeywords[i]));
    }
    consider(Tok::Name, run(pos_, is_name_char));
    consider(Tok::Error, run(pos_, is_error_char));
    ends_with_break_ = kind == Tok::LineBreak;
    return best;
  }

  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
  bool ends_with_break_ = false;  // whether the last thing skipped was a line break
};

// ---------------------------------------------------------------------------
// Parser: the grammar of SNNS's pattern parser, with its checks and messages
// (FORMATS.md §1.3, §1.4), in the order SNNS makes them.

constexpr int kMaxVariableDims = 2;
constexpr size_t kMaxRemapParameters = 5;

struct RemapFunctionInfo {
  std::string_view name;
  size_t parameters;
};
constexpr RemapFunctionInfo kRemapFunctions[] = {
    {"None", 0}, {"Binary", 0}, {"Inverse", 0}, {"Norm", 0},
    {"Clip", 2}, {"LinearScale", 2}, {"Threshold", 4},
};

// C's (int) of a float as x86 does it: out of range (or inf) gives INT_MIN.
int float_to_int(float v) {
  if (!(v > -2147483649.0f && v < 2147483648.0f)) return INT_MIN;
  return static_cast<int>(v);
}

// abs() of C on x86: abs(INT_MIN) stays INT_MIN.
int c_abs(int v) { return v == INT_MIN ? INT_MIN : std::abs(v); }

bool has_suffix(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : text_(text), scanner_(text), file_(file) {}

  PatternSet parse() {
    header();
    body();
    check_remap_function();
    return std::move(set_);
  }

 private:
  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    if (at.kind == Tok::End)
      throw FileError(file_, at.line,
                      message.find("end of file") == std::string::npos ? message + " at end of file"
                                                                       : message);
    // The token's column on its line; CR, LF and CR LF each end a line, as
    // the scanner counts them.
    const size_t offset = static_cast<size_t>(at.text.data() - text_.data());
    const size_t begin = text_.find_last_of("\r\n", offset == 0 ? std::string_view::npos : offset - 1);
    const size_t line_start = offset == 0 || begin == std::string_view::npos ? 0 : begin + 1;
    const size_t line_end = std::min(text_.find_first_of("\r\n", offset), text_.size());
    throw FileError(file_, at.line, message, std::string(at.text), static_cast<int>(offset - line_start) + 1,
                    std::string(text_.substr(line_start, line_end - line_start)));
  }
  [[noreturn]] void syntax_error(const Token& at) const { fail(at, "syntax error"); }

  Token next() { return scanner_.next(false); }

  Token expect(Tok kind) {
    Token t = next();
    if (t.kind != kind) syntax_error(t);
    return t;
  }

  static float value(const Token& t) { return pattern_number(t.text); }

  // SNNS keeps a name as a C string, cut at a NUL byte, and may then write a
  // file it cannot read back ("V1.0<NUL>" becomes the version-like "V1.0").
  // We refuse such names instead.
  std::string name_text(const Token& t) const {
    if (t.text.find('\0') != std::string_view::npos) fail(t, "name contains a NUL byte");
    return std::string(t.text);
  }

  // The entries of a "[ d1 d2 ]" list whose "[" has been read; each at least
  // 1, at most two of them.
  std::vector<int> dimension_list() {
    std::vector<int> dims;
    for (;;) {
      last_ = next();
      if (last_.kind == Tok::RBracket) return dims;
      if (last_.kind != Tok::Number) syntax_error(last_);
      if (dims.size() >= static_cast<size_t>(kMaxVariableDims))
        fail(last_, "to many entries in dimension list");
      int d = float_to_int(value(last_));
      if (d <= 0) fail(last_, "illegal size of dimension");
      dims.push_back(d);
    }
  }

  // The numbers of a "[ p1 … ]" list whose "[" has been read; at least one.
  std::vector<float> parameter_list() {
    std::vector<float> params;
    for (;;) {
      last_ = next();
      if (last_.kind == Tok::RBracket && !params.empty()) return params;
      if (last_.kind != Tok::Number) syntax_error(last_);
      params.push_back(value(last_));
    }
  }

  // "No. of variable … dimensions : k  Maximum … dimensions : [ … ]", the
  // keyword of the first part already read.
  std::vector<int> variable_dims(Tok max_keyword, const char* illegal_count_message,
                                 bool allowed) {
    Token count = expect(Tok::Number);
    expect(max_keyword);
    expect(Tok::LBracket);
    std::vector<int> dims = dimension_list();
    int k = float_to_int(value(count));
    if (k < 0 || k > kMaxVariableDims || !allowed) fail(last_, illegal_count_message);
    if (dims.size() != static_cast<size_t>(k))
      fail(last_, "illegal number of entries in dimension list");
    return dims;
  }

  void header() {
    Token t = expect(Tok::VersionHeader);
    t = expect(Tok::Version);
    check_version(t);
    expect(Tok::GeneratedAt);

    expect(Tok::NoOfPatterns);
    t = expect(Tok::Number);
    declared_patterns_ = float_to_int(value(t));
    if (declared_patterns_ <= 0) fail(t, "illegal number of pattern");

    expect(Tok::NoOfInput);
    t = expect(Tok::Number);
    set_.input_units = float_to_int(value(t));
    if (set_.input_units < 0) fail(t, "illegal number of input units");

    last_ = next();
    if (last_.kind == Tok::NoOfOutput) {
      t = expect(Tok::Number);
      set_.output_units = float_to_int(value(t));
      if (set_.output_units < 0) fail(t, "illegal number of output units");
      last_ = next();
    }
    if (last_.kind == Tok::NoOfVarInDims) {
      set_.max_input_dims = variable_dims(Tok::MaxInDims, "illegal variable input dimensions", true);
      last_ = next();
    }
    if (last_.kind == Tok::NoOfVarOutDims) {
      set_.max_output_dims = variable_dims(Tok::MaxOutDims, "illegal variable output dimensions",
                                           set_.output_units != 0);
      last_ = next();
    }
    if (last_.kind == Tok::NoOfClasses) {
      declared_classes_ = float_to_int(value(expect(Tok::Number)));
      last_ = next();
      if (last_.kind == Tok::ClassRedistribution) {
        expect(Tok::LBracket);
        for (float r : parameter_list()) set_.class_redistribution.push_back(c_abs(float_to_int(r)));
        if (set_.class_redistribution.size() != static_cast<size_t>(declared_classes_) ||
            declared_classes_ < 0)
          fail(last_,
               "contradictory definition of class redistribution and number of classes in "
               "pattern file header");
        last_ = next();
      }
    }
    if (last_.kind == Tok::RemapFunction) {
      remap_token_ = expect(Tok::Name);
      set_.remap_function = name_text(remap_token_);
      last_ = next();
      if (last_.kind == Tok::RemapParameters) {
        expect(Tok::LBracket);
        set_.remap_parameters = parameter_list();
        if (set_.remap_parameters.size() > kMaxRemapParameters)
          fail(last_, "to many parameters for remap function");
        last_ = next();
      }
    }
  }

  void check_version(const Token& t) const {
    // "V" major "." minor, each a run of digits; absurdly long ones saturate.
    auto number_at = [&](size_t from) {
      long long n = 0;
      for (size_t i = from; i < t.text.size() && is_digit(t.text[i]); ++i)
        n = std::min<long long>(n * 10 + (t.text[i] - '0'), INT_MAX);
      return n;
    };
    long long major = number_at(1);
    long long minor = number_at(t.text.find('.') + 1);
    if (major > 4 || (major == 4 && minor > 2)) fail(t, "version of pattern file not supported");
  }

  // One part (input or output) of a pattern: optional "[ sizes ]", then the
  // values. `last_` holds the lookahead token when the part starts.
  void part(Pattern& pattern, bool input) {
    std::vector<int> dims;
    bool have_token = true;
    if (last_.kind == Tok::LBracket) {
      dims = dimension_list();
      have_token = false;
    }
    const std::vector<int>& max_dims = input ? set_.max_input_dims : set_.max_output_dims;
    if (dims.size() != max_dims.size()) fail(last_, "illegal number of entries in dimension list");
    int64_t size = input ? set_.input_units : set_.output_units;
    for (size_t i = 0; i < dims.size(); ++i) {
      if (dims[i] > max_dims[i]) fail(last_, "variable dimension overflow");
      size *= dims[i];
      // SNNS sizes a part with a C int.
      if (size > INT_MAX) fail(last_, "can't allocate memory (pattern part too large)");
    }
    (input ? pattern.input_dims : pattern.output_dims) = dims;
    std::vector<float>& values = input ? pattern.input : pattern.output;

    if (!have_token) last_ = next();
    if (last_.kind != Tok::Number) syntax_error(last_);
    for (;;) {
      if (size == 0) fail(last_, "to many values in pattern");
      values.push_back(value(last_));
      if (--size == 0) return;
      last_ = next();
      if (last_.kind != Tok::Number)
        fail(last_, "to little values in pattern (" + std::to_string(size) + " more expected)");
    }
  }

  void body() {
    int current = 0;
    bool next_is_input = true;
    std::set<std::string> classes;
    for (bool first = true;; first = false) {
      if (!first) {
        last_ = next();
        if (last_.kind == Tok::End) break;
      }
      if (current >= declared_patterns_) fail(last_, "to many patterns");
      const bool input = next_is_input;
      if (input) set_.patterns.emplace_back();
      Pattern& pattern = set_.patterns.back();
      part(pattern, input);
      if (declared_classes_ != 0 && !(input && set_.output_units > 0)) {
        last_ = scanner_.next(true);
        if (last_.kind != Tok::Name) syntax_error(last_);
        pattern.class_name = name_text(last_);
        classes.insert(pattern.class_name);
      }
      if (set_.output_units > 0) next_is_input = !next_is_input;
      if (next_is_input) ++current;
    }
    if (current < declared_patterns_ || !next_is_input) fail(last_, "unexpected end of file");
    if (classes.size() != static_cast<size_t>(std::max(declared_classes_, 0)) ||
        declared_classes_ < 0)
      fail(last_, "real number of classes does not match pattern file header (" +
                      std::to_string(declared_classes_) + " declared, " +
                      std::to_string(classes.size()) + " found)");
  }

  void check_remap_function() const {
    if (set_.remap_function.empty() && remap_token_.text.empty()) return;
    for (const RemapFunctionInfo& f : kRemapFunctions) {
      if (f.name != set_.remap_function) continue;
      if (f.parameters != set_.remap_parameters.size())
        fail(remap_token_, "Invalid parameters (" + std::string(f.name) + " takes " +
                               std::to_string(f.parameters) + ")");
      return;
    }
    fail(remap_token_, "Invalid pattern remap function");
  }

  std::string_view text_;
  Scanner scanner_;
  const std::string& file_;
  PatternSet set_;
  Token last_;         // the token SNNS's parser looked at last
  Token remap_token_;  // the remap function's name
  int declared_patterns_ = 0;
  int declared_classes_ = 0;
};

// ---------------------------------------------------------------------------
// Writer (FORMATS.md §1.6).

void append_int(std::string& out, int v) { out += std::to_string(v); }

void append_dims(std::string& out, const std::vector<int>& dims) {
  out += "[ ";
  for (int d : dims) {
    append_int(out, d);
    out += ' ';
  }
  out += "]\n";
}

// "%g " per value, a line break after every 10th and after the last.
void append_values(std::string& out, const std::vector<float>& values) {
  for (size_t i = 0; i < values.size(); ++i) {
    out += g_text(values[i]);
    out += ' ';
    if (i + 1 == values.size() || i % 10 == 9) out += '\n';
  }
}

// Largest actual size per dimension, over all patterns.
std::vector<int> max_dims(const std::vector<Pattern>& patterns, bool input) {
  std::vector<int> result = input ? patterns.front().input_dims : patterns.front().output_dims;
  for (const Pattern& p : patterns) {
    const std::vector<int>& dims = input ? p.input_dims : p.output_dims;
    for (size_t i = 0; i < std::min(dims.size(), result.size()); ++i)
      result[i] = std::max(result[i], dims[i]);
  }
  return result;
}

}  // namespace

std::vector<std::string> PatternSet::class_names() const {
  std::set<std::string> names;
  for (const Pattern& p : patterns)
    if (!p.class_name.empty()) names.insert(p.class_name);
  return {names.begin(), names.end()};
}

PatternSet read_pattern_file(std::string_view text, const std::string& file_name) {
  if (has_suffix(file_name, ".gz") || has_suffix(file_name, ".Z"))
    throw FileError(file_name, 1,
                    "compressed pattern files are not supported (decompress it first; SNNS "
                    "would read it through gunzip/zcat)");
  return Parser(text, file_name).parse();
}

std::string write_pattern_file(const PatternSet& set, const std::string& generated_at) {
  if (set.patterns.empty()) throw std::invalid_argument("pattern set has no patterns");
  const std::vector<std::string> classes = set.class_names();
  if (!set.class_redistribution.empty() && set.class_redistribution.size() != classes.size())
    throw std::invalid_argument("class redistribution has " +
                                std::to_string(set.class_redistribution.size()) +
                                " entries for " + std::to_string(classes.size()) + " classes");

  std::string out = "SNNS pattern definition file V4.2\n";
  out += "generated at " + generated_at + "\n\n\n";
  out += "No. of patterns : ";
  append_int(out, static_cast<int>(set.patterns.size()));
  out += "\nNo. of input units : ";
  append_int(out, set.input_units);
  out += '\n';
  if (set.output_units != 0) {
    out += "No. of output units : ";
    append_int(out, set.output_units);
    out += '\n';
  }
  const std::vector<int> in_max = max_dims(set.patterns, true);
  const std::vector<int> out_max = max_dims(set.patterns, false);
  if (!in_max.empty()) {
    out += "No. of variable input dimensions : ";
    append_int(out, static_cast<int>(in_max.size()));
    out += "\nMaximum input dimensions : ";
    append_dims(out, in_max);
  }
  if (set.output_units != 0 && !out_max.empty()) {
    out += "No. of variable output dimensions : ";
    append_int(out, static_cast<int>(out_max.size()));
    out += "\nMaximum output dimensions : ";
    append_dims(out, out_max);
  }
  if (!classes.empty()) {
    out += "No. of classes : ";
    append_int(out, static_cast<int>(classes.size()));
    out += '\n';
    if (!set.class_redistribution.empty()) {
      out += "Class redistribution : ";
      append_dims(out, set.class_redistribution);
    }
  }
  if (!set.remap_function.empty()) {
    out += "Remap function : " + set.remap_function + "\n";
    if (!set.remap_parameters.empty()) {
      out += "Remap parameters : [ ";
      for (float p : set.remap_parameters) out += g_text(p) + " ";
      out += "]\n";
    }
  }
  out += '\n';

  for (size_t j = 0; j < set.patterns.size(); ++j) {
    const Pattern& p = set.patterns[j];
    const std::string number = std::to_string(j + 1);
    if (set.input_units > 0) {
      out += "# Input pattern " + number + ":\n";
      if (!in_max.empty()) append_dims(out, p.input_dims);
      append_values(out, p.input);
    }
    if (set.output_units > 0) {
      out += "# Output pattern " + number + ":\n";
      if (!out_max.empty()) append_dims(out, p.output_dims);
      append_values(out, p.output);
    }
    if (!classes.empty()) out += "# Class:\n" + p.class_name + "\n";
  }
  return out;
}

PatternSet concatenate(const std::vector<PatternSet>& sets, const std::vector<std::string>& names) {
  if (sets.empty() || names.size() != sets.size()) throw std::invalid_argument("concatenate: one name per set");
  PatternSet all;
  all.input_units = sets.front().input_units;
  all.output_units = sets.front().output_units;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const PatternSet& s = sets[i];
    if (!s.max_input_dims.empty() || !s.max_output_dims.empty() || !s.class_names().empty())
      throw std::invalid_argument(names[i] + ": only fixed-size patterns without classes can be concatenated");
    if (s.input_units != all.input_units || s.output_units != all.output_units)
      throw std::invalid_argument(names[i] + ": " + std::to_string(s.input_units) + " inputs and " +
                                  std::to_string(s.output_units) + " outputs, but " + names.front() + " has " +
                                  std::to_string(all.input_units) + " and " + std::to_string(all.output_units));
    all.patterns.insert(all.patterns.end(), s.patterns.begin(), s.patterns.end());
  }
  return all;
}

}  // namespace snns
