// The .net loader. It follows SNNS 4.3's loader step by step (shared/snns/
// FORMATS.md §2): a mix of line reads (first line, header, section titles)
// and scanf-like token reads inside tables, with SNNS's one-character
// pushback, so that exactly the files SNNS accepts are accepted.
#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <unordered_set>

#include "formats/error.h"
#include "formats/network_file.h"
#include "formats/snns_functions.h"

namespace snns {
namespace {

constexpr int kEof = -1;
constexpr size_t kMaxLine = 250;  // SNNS's MAX_LIN_LEN: fgets reads 250 characters at most

bool is_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }
bool is_alpha(int c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool is_digit(int c) { return c >= '0' && c <= '9'; }
bool is_graph(int c) { return c > 0x20 && c < 0x7f; }
bool is_xdigit(int c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
int lower(int c) { return (c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c; }

// SNNS's section titles, in the order its matcher tries them.
enum Title {
  kFileTitle, kGeneratedAt, kNetworkName, kNoOfUnits, kNoOfConnections, kNoOfUnitTypes,
  kNoOfSiteTypes, kLearningFunction, kSiteSection, kTypeSection, kUnitSection,
  kConnectionSection, kSubnetSection, kDefaultSection, kSourceFiles, kLayerSection,
  kUpdateFunction, kTranslationSection, kTimeDelaySection, kPruningFunction, kSubordinateFunction,
  kTitleCount
};
constexpr const char* kTitles[kTitleCount] = {
    "SNNS network definition file", "generated at", "network name", "no. of units",
    "no. of connections", "no. of unit types", "no. of site types", "learning function",
    "site definition section", "type definition section", "unit definition section",
    "connection definition section", "subnet definition section", "unit default section",
    "source files", "layer definition section", "update function", "3D translation section",
    "time delay section", "pruning function", "subordinate learning function"};

// Column header lines as SNNS matches them (scanf literals: each space is
// "any whitespace").
constexpr const char* kSiteHeader = " site name | site function";
constexpr const char* kTypeHeader = " name | act func | out func | sites";
constexpr const char* kDefaultHeader = " act | bias | st | subnet | layer | act func | out func";
constexpr const char* kUnitHeader =
    " no. | typeName | unitName | act | bias | st | position | act func | out func | sites";
constexpr const char* kConnectionHeader = " target | site | source:weight";
constexpr const char* kSubnetHeader = " subnet | unitNo.";
constexpr const char* kLayerHeader = " layer | unitNo.";
constexpr const char* kTranslationHeader = " delta x | delta y | z";
constexpr const char* kTimeDelayHeader = " no. | LLN | LUN | Toff | Soff | Ctype";

// SNNS's error codes that the loader can raise, with SNNS's wording.
enum class Code { None, Eof, Syntax, Format, UnitNo, TType, Symbol, ActFunc, OutFunc, SiteFunc,
                  LearnFunc, UpdateFunc, PruneFunc, FType, UndefSite, NoSites, NoSuchSite,
                  DupSite, RedefSite, DupLink, Malloc1, NoUnits };

const char* code_text(Code code) {
  switch (code) {
    case Code::None: return "No error";
    case Code::Eof: return "Unexpected EOF";
    case Code::Syntax: return "Syntax error";
    case Code::Format: return "Incompatible file format";
    case Code::UnitNo: return "Invalid unit number";
    case Code::TType: return "Topologic type invalid";
    case Code::Symbol: return "Symbol pattern invalid (must match [A-Za-z][^|, ]*)";
    case Code::ActFunc: return "Invalid unit activation function";
    case Code::OutFunc: return "Invalid unit output function";
    case Code::SiteFunc: return "Invalid site function";
    case Code::LearnFunc: return "Invalid learning function";
    case Code::UpdateFunc: return "Invalid update function";
    case Code::PruneFunc: return "Invalid pruning function";
    case Code::FType: return "Ftype symbol isn't defined";
    case Code::UndefSite: return "Site name isn't defined";
    case Code::NoSites: return "Current unit doesn't have sites";
    case Code::NoSuchSite: return "Current unit doesn't have a site with this name";
    case Code::DupSite: return "This unit has already a site with this name";
    case Code::RedefSite: return "Redefinition of site name isn't permitted (site name already exists)";
    case Code::DupLink:
      return "Creation of a link isn't permitted because there exists already a link between these units";
    case Code::Malloc1: return "Memory allocation error #01";
    case Code::NoUnits: return "No Units defined";
  }
  return "Unknown error";
}

// A unit while it is being read: links in file order, reversed at the end.
struct PendingSite {
  std::string site;
  std::vector<Link> links;
  std::unordered_set<int> sources;
};
struct PendingUnit {
  Unit unit;
  std::vector<std::string> sites_file_order;  // site names in the unit's site order
  std::vector<Link> direct;
  std::unordered_set<int> direct_sources;
  std::vector<PendingSite> site_links;  // one per site, unit's site order
};
struct PendingType {
  UnitType type;                       // sites in file order while reading
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  NetworkFile run();

 private:
  // ---- character stream with one-character pushback (stdio semantics) ----
  int get() { return pos_ < text_.size() ? static_cast<unsigned char>(text_[pos_++]) : kEof; }
  void unget(int c) {
    if (c != kEof) --pos_;
  }

  // ---- errors ----
  void set(Code code, std::string detail = {}) {
    code_ = code;
    detail_ = std::move(detail);
    error_pos_ = pos_;
  }
  void clear() { code_ = Code::None; }
  bool failed() const { return code_ != Code::None; }
  int line_at(size_t pos) const {
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<long>(std::min(pos, text_.size())), '\n'));
  }
  [[noreturn]] void raise(Code code, const std::string& detail, size_t pos, int line = 0) const;
  [[noreturn]] void raise_current() const;

  // ---- SNNS's little scanners ----
  bool skip_comments();
  bool skip_space();
  bool comma();
  bool get_nl();
  bool get_pipe();
  bool skip_pipe();
  bool get_alpha();
  bool get_symbol(std::string& symbol);
  bool match_head(int n);
  bool match_head2(int n) { return skip_space() && match_head(n); }
  int scan_literals(const char* format);
  bool scan_match(const char* format);
  int scan_int(int& value, int width = INT_MAX);
  int scan_float(float& value);
  int scan_string(std::string& value, size_t width = kMaxLine);
  bool scan_char(char expected);

  // ---- lines ----
  struct Section {
    int title = -1;  // -1 unknown, -2 end of file
    std::string rest;
    size_t start = 0;
  };
  Section get_section();

  // ---- the parts of the file ----
  void read_header();
  void read_sites();
  void read_types();
  void read_defaults();
  void read_units();
  void read_connections();
  void read_subnets(bool layers);
  void read_translations();
  void read_time_delays();

  // ---- kernel operations the loader calls ----
  bool symbol_ok(const std::string& name);
  bool check_function(FunctionKind kind, const std::string& name, Code code);
  const SiteType* find_site_type(const std::string& name) const;
  const PendingType* find_type(const std::string& name) const;
  PendingUnit* unit_ptr(int number);

  std::string_view text_;
  std::string file_;
  size_t pos_ = 0;

  Code code_ = Code::None;
  std::string detail_;
  size_t error_pos_ = 0;

  bool three_d_ = false;
  std::string name_, learn_, update_, prune_, ff_learn_;
  int header_end_line_ = 1;
  int no_of_site_types_ = 0;  // SNNS's NoOfSiteTypes: entries of the last site section

  std::vector<SiteType> sites_;  // file order
  std::vector<PendingType> types_;
  UnitDefaults defaults_;
  std::vector<PendingUnit> units_;
  std::vector<Translation3D> translations_;
};

void Reader::raise(Code code, const std::string& detail, size_t pos, int line) const {
  // Point at the token: back over the whitespace already skipped, unless the
  // reader stands at the start of the token it could not read.
  size_t p = std::min(pos, text_.size());
  bool at_token = p < text_.size() && !is_space(static_cast<unsigned char>(text_[p])) &&
                  (p == 0 || is_space(static_cast<unsigned char>(text_[p - 1])));
  if (!at_token)
    while (p > 0 && is_space(static_cast<unsigned char>(text_[p - 1]))) --p;
  if (line == 0) line = at_token ? line_at(p) : line_at(p > 0 ? p - 1 : 0);
  std::string message = code_text(code);
  if (!detail.empty()) message += ": " + detail;
  std::string near;
  if (p < text_.size() || p > 0) {
    size_t begin = at_token ? p : (p > 0 ? p - 1 : 0);
    while (begin > 0 && text_[begin - 1] != '\n' && !is_space(static_cast<unsigned char>(text_[begin - 1]))) --begin;
    size_t end = begin;
    while (end < text_.size() && text_[end] != '\n' && end - begin < 40) ++end;
    near = std::string(text_.substr(begin, end - begin));
    while (!near.empty() && is_space(static_cast<unsigned char>(near.back()))) near.pop_back();
  }
  throw FileError(file_, line, message, near);
}

void Reader::raise_current() const {
  std::string detail = detail_;
  if (detail.empty()) {
    switch (code_) {
      case Code::Eof: detail = "the file ends inside a table (closing dash line missing?)"; break;
      case Code::Syntax: detail = "this does not fit the table's layout"; break;
      default: break;
    }
  }
  raise(code_, detail, error_pos_);
}

// ---------------------------------------------------------------- scanners

bool Reader::skip_comments() {
  int c;
  for (;;) {
    do c = get();
    while (is_space(c));
    if (c != '#') break;
    do c = get();
    while (c != kEof && c != '\n');
  }
  if (c == kEof) return false;
  unget(c);
  return true;
}

bool Reader::skip_space() {
  int c;
  do c = get();
  while (is_space(c));
  if (c == kEof) {
    set(Code::Eof);
    return false;
  }
  unget(c);
  return true;
}

bool Reader::comma() {
  int c;
  do c = get();
  while (is_space(c));
  if (c == kEof) {
    set(Code::Eof);
    return false;
  }
  if (c != ',') {
    unget(c);
    return false;
  }
  do c = get();
  while (is_space(c));
  unget(c);
  return true;
}

bool Reader::get_nl() {
  int c;
  do {
    c = get();
    if (c == '\n') return true;
  } while (is_space(c));
  if (c == kEof) set(Code::Eof);
  else unget(c);
  return false;
}

bool Reader::get_pipe() {
  int c;
  do c = get();
  while (is_space(c));
  if (c == '|') return true;
  if (c == kEof) set(Code::Eof);
  else unget(c);
  return false;
}

bool Reader::skip_pipe() {
  int c;
  do c = get();
  while (is_space(c));
  if (c == '|') return true;
  if (c == kEof) set(Code::Eof);
  else {
    unget(c);
    set(Code::Syntax, "expected '|'");
  }
  return false;
}

bool Reader::get_alpha() {
  int c;
  do c = get();
  while (is_space(c));
  if (c == kEof) set(Code::Eof);
  else {
    unget(c);
    if (is_alpha(c)) return true;
  }
  return false;
}

bool Reader::get_symbol(std::string& symbol) {
  int c;
  do c = get();
  while (is_space(c));
  if (c == kEof) {
    set(Code::Eof);
    return false;
  }
  symbol.clear();
  while (is_graph(c) && c != ',' && c != '|') {
    if (symbol.size() >= kMaxLine) {
      while (is_graph(c) && c != ',' && c != '|') c = get();
      unget(c);
      set(Code::Syntax, "name longer than 250 characters");
      return false;
    }
    symbol += static_cast<char>(c);
    c = get();
  }
  unget(c);
  if (symbol.empty()) {
    set(Code::Syntax, "expected a name");
    return false;
  }
  return true;
}

bool Reader::match_head(int n) {
  int c = get();
  if (c != '-') {
    unget(c);
    return false;
  }
  for (int i = 0; i < n; ++i) {
    c = get();
    if (c != '-') return false;
    do c = get();
    while (c == '-');
    if (c != '|') {
      set(Code::Syntax, "malformed dash line (wrong number of columns?)");
      return false;
    }
  }
  c = get();
  if (c != '-') {
    set(Code::Syntax, "malformed dash line (wrong number of columns?)");
    return false;
  }
  do c = get();
  while (c == '-');
  if (c == kEof) {
    set(Code::Eof);
    return false;
  }
  unget(c);
  return get_nl();
}

// fscanf with a format of literals only: 0 when it matched or stopped at a
// mismatch (the mismatching character stays unread), -1 at end of input.
int Reader::scan_literals(const char* format) {
  for (const char* f = format; *f; ++f) {
    if (is_space(static_cast<unsigned char>(*f))) {
      int c;
      do c = get();
      while (is_space(c));
      unget(c);
      continue;
    }
    int c = get();
    if (c == kEof) return -1;
    if (c != static_cast<unsigned char>(*f)) {
      unget(c);
      return 0;
    }
  }
  return 0;
}

// The literals of `format` matched completely.
bool Reader::scan_match(const char* format) {
  for (const char* f = format; *f; ++f) {
    if (is_space(static_cast<unsigned char>(*f))) {
      int c;
      do c = get();
      while (is_space(c));
      unget(c);
      continue;
    }
    int c = get();
    if (c != static_cast<unsigned char>(*f)) {
      unget(c);
      return false;
    }
  }
  return true;
}

// scanf "%d" (optionally with a field width): 1, 0 (no number) or -1 (end).
int Reader::scan_int(int& value, int width) {
  int c;
  do c = get();
  while (is_space(c));
  if (c == kEof) return -1;
  int used = 0;
  bool negative = false;
  if (c == '+' || c == '-') {
    negative = c == '-';
    ++used;
    if (used >= width) return 0;
    c = get();
  }
  if (!is_digit(c)) {
    unget(c);
    return 0;
  }
  // glibc converts with strtol (saturating at the 64-bit range) and stores
  // the low 32 bits.
  unsigned long long magnitude = 0;
  bool saturated = false;
  while (is_digit(c) && used < width) {
    ++used;
    if (!saturated) {
      magnitude = magnitude * 10 + static_cast<unsigned>(c - '0');
      if (magnitude > static_cast<unsigned long long>(LLONG_MAX) + 1) saturated = true;
    }
    c = get();
  }
  unget(c);
  long long v;
  if (negative) v = (saturated || magnitude > static_cast<unsigned long long>(LLONG_MAX) + 1) ? LLONG_MIN
                    : (magnitude == static_cast<unsigned long long>(LLONG_MAX) + 1 ? LLONG_MIN : -static_cast<long long>(magnitude));
  else v = (saturated || magnitude > static_cast<unsigned long long>(LLONG_MAX)) ? LLONG_MAX : static_cast<long long>(magnitude);
  value = static_cast<int>(static_cast<std::uint32_t>(static_cast<unsigned long long>(v)));
  return 1;
}

// scanf "%f": reads as much as can still become a number, then converts; a
// prefix that is no complete number ("1e", "-") is a failure, as in glibc.
int Reader::scan_float(float& value) {
  int c;
  do c = get();
  while (is_space(c));
  if (c == kEof) return -1;
  std::string text;
  auto take = [&] {
    text += static_cast<char>(c);
    c = get();
  };
  if (c == '+' || c == '-') take();
  if (lower(c) == 'i' || lower(c) == 'n') {
    const char* word = lower(c) == 'i' ? "inf" : "nan";
    for (const char* w = word; *w; ++w) {
      if (lower(c) != *w) {
        unget(c);
        return 0;
      }
      take();
    }
    if (word[0] == 'i' && lower(c) == 'i') {
      for (const char* w = "inity"; *w; ++w) {
        if (lower(c) != *w) {
          unget(c);
          return 0;
        }
        take();
      }
    }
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
  if (text.empty()) return 0;
  char* end = nullptr;
  float v = std::strtof(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return 0;
  value = v;
  return 1;
}

// scanf "%250s".
int Reader::scan_string(std::string& value, size_t width) {
  int c;
  do c = get();
  while (is_space(c));
  if (c == kEof) return -1;
  value.clear();
  while (c != kEof && !is_space(c) && value.size() < width) {
    value += static_cast<char>(c);
    c = get();
  }
  unget(c);
  return 1;
}

bool Reader::scan_char(char expected) {
  int c = get();
  if (c == static_cast<unsigned char>(expected)) return true;
  unget(c);
  return false;
}

// ------------------------------------------------------------------- lines

Reader::Section Reader::get_section() {
  Section section;
  if (!skip_comments()) {
    section.title = -2;
    return section;
  }
  section.start = pos_;
  std::string line;
  while (line.size() < kMaxLine) {
    int c = get();
    if (c == kEof) break;
    line += static_cast<char>(c);
    if (c == '\n') break;
  }
  // C string semantics: a NUL ends the line for the comparison.
  std::string cline = line.substr(0, line.find('\0'));
  for (int i = 0; i < kTitleCount; ++i) {
    const char* s1 = cline.c_str();
    const char* s2 = kTitles[i];
    while (*s2 != '\0') {
      if (*s1 == ' ') ++s1;
      if (*s2 == ' ') ++s2;
      if (*s1++ != *s2++) break;
      if (*s2 == '\0') {
        section.title = i;
        section.rest = std::string(s1);
        return section;
      }
    }
  }
  section.title = -1;
  section.rest = cline;
  return section;
}

// ------------------------------------------------------------------ header

namespace {

// sscanf(rest, " :%80s") / " :%d": 1 matched, 0 no match, -1 nothing there.
struct LineScan {
  std::string_view s;
  size_t p = 0;
  void skip() {
    while (p < s.size() && is_space(static_cast<unsigned char>(s[p]))) ++p;
  }
  int colon() {
    skip();
    if (p >= s.size()) return -1;
    if (s[p] != ':') return 0;
    ++p;
    return 1;
  }
  int word(std::string& out, size_t width = 80) {
    skip();
    if (p >= s.size()) return -1;
    size_t b = p;
    while (p < s.size() && !is_space(static_cast<unsigned char>(s[p])) && p - b < width) ++p;
    out = std::string(s.substr(b, p - b));
    return 1;
  }
  int number() {
    skip();
    if (p >= s.size()) return -1;
    size_t q = p;
    if (s[q] == '+' || s[q] == '-') ++q;
    if (q >= s.size()) return -1;
    return is_digit(static_cast<unsigned char>(s[q])) ? 1 : 0;
  }
};

int colon_word(const std::string& rest, std::string& out) {
  LineScan scan{rest};
  int r = scan.colon();
  if (r != 1) return r;
  return scan.word(out);
}

int colon_number(const std::string& rest) {
  LineScan scan{rest};
  int r = scan.colon();
  if (r != 1) return r;
  return scan.number();
}

}  // namespace

void Reader::read_header() {
  Section first = get_section();
  if (first.title != kFileTitle) {
    raise(Code::Format, "the first line must be \"SNNS network definition file <version>\"",
          first.title == -2 ? pos_ : first.start, first.title == -2 ? 1 : line_at(first.start));
  }
  std::string version;
  if (LineScan{first.rest}.word(version) != 1)
    raise(Code::Format, "no version after \"SNNS network definition file\"", first.start, line_at(first.start));
  three_d_ = version.find("-3D") != std::string::npos;
  int lines = (version.find("V1.4") != std::string::npos || version.find("V2.1") != std::string::npos) ? 9 : 8;
  header_end_line_ = line_at(first.start);

  for (int i = 0; i < lines; ++i) {
    Section s = get_section();
    // SNNS's header reader gives up quietly on a line it does not know (the
    // line is consumed); the section loop then meets the remaining header
    // lines and refuses them.
    if (s.title < 0) return;
    int line = line_at(s.start);
    header_end_line_ = line;
    int r = 1;
    std::string value;
    switch (s.title) {
      case kGeneratedAt:
      case kSourceFiles: break;
      case kNetworkName:
        r = colon_word(s.rest, value);
        if (r == -1) raise(Code::Syntax, "no name after \"network name :\"", s.start, line);
        name_ = r == 1 ? value : std::string();
        r = 1;
        break;
      case kNoOfUnits:
      case kNoOfConnections:
      case kNoOfUnitTypes:
      case kNoOfSiteTypes: r = colon_number(s.rest); break;
      case kLearningFunction:
      case kUpdateFunction:
      case kPruningFunction:
      case kSubordinateFunction: {
        r = colon_word(s.rest, value);
        if (r == -1) raise(Code::Syntax, std::string("no name after \"") + kTitles[s.title] + " :\"", s.start, line);
        if (r == 0) value.clear();
        r = 1;
        if (s.title == kLearningFunction) {
          learn_ = value;
          if (value == "PruningFeedForward") lines += 2;
        } else if (s.title == kUpdateFunction) update_ = value;
        else if (s.title == kPruningFunction) prune_ = value;
        else ff_learn_ = value;
        break;
      }
      default:
        raise(Code::Format, std::string("\"") + kTitles[s.title] + "\" where a header line was expected (" +
                                std::to_string(lines) + " header lines are required for this version)",
              s.start, line);
    }
    if (r == -1) raise(Code::Eof, std::string("no number after \"") + kTitles[s.title] + "\"", s.start, line);
    if (r != 1) raise(Code::Syntax, std::string("expected \": <number>\" after \"") + kTitles[s.title] + "\"", s.start, line);
  }
}

// --------------------------------------------------------- kernel helpers

bool Reader::symbol_ok(const std::string& name) {
  bool ok = !name.empty() && is_alpha(static_cast<unsigned char>(name[0])) &&
            name.find_first_of("|,") == std::string::npos;
  if (!ok) set(Code::Symbol, "\"" + name + "\"");
  return ok;
}

bool Reader::check_function(FunctionKind kind, const std::string& name, Code code) {
  if (is_snns_function(kind, name)) return true;
  set(code, name + " (SNNS 4.3 has no such function)");
  return false;
}

const SiteType* Reader::find_site_type(const std::string& name) const {
  for (const SiteType& s : sites_)
    if (s.name == name) return &s;
  return nullptr;
}

const PendingType* Reader::find_type(const std::string& name) const {
  for (const PendingType& t : types_)
    if (t.type.name == name) return &t;
  return nullptr;
}

PendingUnit* Reader::unit_ptr(int number) {
  if (number < 1 || static_cast<size_t>(number) > units_.size()) {
    set(Code::UnitNo, std::to_string(number) + " (the net has " + std::to_string(units_.size()) + " units)");
    return nullptr;
  }
  return &units_[static_cast<size_t>(number) - 1];
}

// ---------------------------------------------------------------- sections

void Reader::read_sites() {
  if (!skip_comments()) return;
  if (scan_literals(kSiteHeader) != 0 || !match_head2(1)) {
    if (!failed()) set(Code::Syntax, "bad column header or dash line");
    return;
  }
  no_of_site_types_ = 0;
  std::string name, func;
  for (;;) {
    if (match_head2(1)) return;
    if (!skip_comments()) return;
    if (!get_symbol(name)) return;
    if (!skip_pipe()) return;
    if (!get_symbol(func)) return;
    clear();
    if (!check_function(FunctionKind::Site, func, Code::SiteFunc)) return;
    if (!symbol_ok(name)) return;
    if (find_site_type(name)) {
      set(Code::RedefSite, name);
      return;
    }
    sites_.push_back({name, func});
    ++no_of_site_types_;
  }
}

void Reader::read_types() {
  if (!skip_comments()) return;
  if (scan_literals(kTypeHeader) != 0 || !match_head2(3)) {
    if (!failed()) set(Code::Syntax, "bad column header or dash line");
    return;
  }
  for (;;) {
    if (match_head2(3)) break;
    if (!skip_comments()) break;
    std::string name, act, out;
    if (scan_string(name) != 1 || !skip_pipe() || scan_string(act) != 1 || !skip_pipe() ||
        scan_string(out) != 1) {
      set(Code::Syntax, "expected \"name | act func | out func |\"");
      return;
    }
    if (!skip_pipe()) return;
    std::vector<std::string> site_names;
    if (!get_nl()) {
      for (;;) {
        if (static_cast<int>(site_names.size()) >= no_of_site_types_) {
          set(Code::Syntax, "more sites than the site section defines");
          return;
        }
        std::string site;
        if (!get_symbol(site)) return;
        site_names.push_back(site);
        if (!comma()) break;
      }
    }
    clear();
    if (!symbol_ok(name)) return;
    if (find_type(name)) continue;  // SNNS ignores a second type of the same name
    if (!check_function(FunctionKind::Output, out, Code::OutFunc)) return;
    if (!check_function(FunctionKind::Activation, act, Code::ActFunc)) return;
    for (const std::string& site : site_names)
      if (!find_site_type(site)) {
        set(Code::UndefSite, site);
        return;
      }
    PendingType type;
    type.type.name = name;
    type.type.act_func = act;
    type.type.out_func = out;
    type.type.sites = site_names;
    types_.push_back(std::move(type));
  }
}

void Reader::read_defaults() {
  if (!skip_comments()) return;
  if (scan_literals(kDefaultHeader) != 0 || !match_head2(6)) {
    if (!failed()) set(Code::Syntax, "bad column header or dash line");
    return;
  }
  float act = 0, bias = 0;
  int subnet = 0, layer = 0;
  std::string st, act_func, out_func;
  bool ok = scan_float(act) == 1 && skip_pipe() && scan_float(bias) == 1 && skip_pipe() &&
            scan_string(st) == 1 && skip_pipe() && scan_int(subnet) == 1 && skip_pipe() &&
            scan_int(layer) == 1 && skip_pipe() && scan_string(act_func) == 1 && skip_pipe() &&
            scan_string(out_func) == 1;
  if (!ok) {
    set(Code::Syntax, "expected \"act | bias | st | subnet | layer | act func | out func\"");
    return;
  }
  std::optional<UnitRole> role = role_from_code(st);
  if (!role) {
    set(Code::TType, "\"" + st + "\"");
    return;
  }
  clear();
  if (!check_function(FunctionKind::Activation, act_func, Code::ActFunc)) return;
  if (!check_function(FunctionKind::Output, out_func, Code::OutFunc)) return;
  defaults_.act = act;
  defaults_.bias = bias;
  defaults_.role = *role;
  defaults_.subnet = subnet;
  defaults_.layer = layer;
  defaults_.act_func = act_func;
  defaults_.out_func = out_func;
  if (!match_head2(6) && !failed()) set(Code::Syntax, "closing dash line expected after the default row");
}

void Reader::read_units() {
  if (!skip_comments()) return;
  if (scan_literals(kUnitHeader) != 0 || !match_head2(9)) {
    if (!failed()) set(Code::Syntax, "bad column header or dash line");
    return;
  }
  int expected = 0;
  for (;;) {
    if (match_head2(9)) return;
    if (!skip_comments()) return;
    int number = 0;
    if (scan_int(number) != 1) {
      set(Code::Syntax, "expected a unit number");
      return;
    }
    if (number != ++expected) {
      set(Code::UnitNo, std::to_string(number) + " (expected " + std::to_string(expected) + ")");
      return;
    }
    if (!skip_pipe()) return;

    bool typed = false;
    std::string token;
    if (!get_pipe()) {
      if (failed()) return;
      if (scan_string(token) != 1) {
        set(Code::Syntax, "expected a type name");
        return;
      }
      const PendingType* type = find_type(token);
      if (!type) {
        set(Code::FType, token);
        return;
      }
      PendingUnit u;
      u.unit.type_name = type->type.name;
      u.unit.act = u.unit.initial_act = defaults_.act;
      u.unit.bias = defaults_.bias;
      u.unit.role = defaults_.role;
      u.unit.subnet = static_cast<std::int16_t>(defaults_.subnet);
      u.unit.layer = static_cast<std::uint16_t>(defaults_.layer);
      u.unit.act_func = type->type.act_func;
      u.unit.out_func = type->type.out_func;
      // Type sites are held reversed and prepended again to the unit: the
      // unit ends up with the type row's file order.
      u.sites_file_order = type->type.sites;
      units_.push_back(std::move(u));
      clear();
      if (!skip_pipe()) return;
      typed = true;
    } else {
      if (units_.size() + 1 != static_cast<size_t>(number)) {
        set(Code::Malloc1, "a second unit definition section cannot restart the numbering");
        return;
      }
      PendingUnit u;
      u.unit.act = u.unit.initial_act = defaults_.act;
      u.unit.bias = defaults_.bias;
      u.unit.role = defaults_.role;
      u.unit.subnet = static_cast<std::int16_t>(defaults_.subnet);
      u.unit.layer = static_cast<std::uint16_t>(defaults_.layer);
      u.unit.act_func = defaults_.act_func;
      u.unit.out_func = defaults_.out_func;
      units_.push_back(std::move(u));
    }
    PendingUnit& pu = units_[static_cast<size_t>(expected) - 1];
    Unit& unit = pu.unit;

    if (!get_pipe()) {
      if (failed()) return;
      if (scan_string(token) != 1) {
        set(Code::Syntax, "expected a unit name");
        return;
      }
      if (!symbol_ok(token)) return;
      unit.name = token;
      if (!skip_pipe()) return;
    }
    float value = 0;
    if (!get_pipe()) {
      if (failed()) return;
      if (scan_float(value) != 1) {
        set(Code::Syntax, "expected an activation value");
        return;
      }
      unit.act = unit.initial_act = value;
      if (!skip_pipe()) return;
    }
    if (!get_pipe()) {
      if (failed()) return;
      if (scan_float(value) != 1) {
        set(Code::Syntax, "expected a bias value");
        return;
      }
      unit.bias = value;
      if (!skip_pipe()) return;
    }
    if (!get_pipe()) {
      if (failed()) return;
      if (scan_string(token) != 1) {
        set(Code::Syntax, "expected a unit type code");
        return;
      }
      std::optional<UnitRole> role = role_from_code(token);
      if (!role) {
        set(Code::TType, "\"" + token + "\" (one of i, o, h, d, s, si, so, sh, sd)");
        return;
      }
      unit.role = *role;
      if (!skip_pipe()) return;
    }
    // Position: "%d , %d" (2-D files) or "%d , %d, %d" (-3D files): the
    // second comma must follow y directly.
    int x = 0, y = 0, z = 0;
    bool pos_ok = scan_int(x) == 1 && scan_match(" ,") && scan_int(y) == 1;
    if (pos_ok && three_d_) pos_ok = scan_char(',') && scan_int(z) == 1;
    if (!pos_ok) {
      set(Code::Syntax, three_d_ ? "expected a position \"x, y, z\"" : "expected a position \"x, y\"");
      return;
    }
    unit.x = static_cast<std::int16_t>(x);
    unit.y = static_cast<std::int16_t>(y);
    unit.z = static_cast<std::int16_t>(z);
    if (!skip_pipe()) return;

    if (typed) {
      if (!skip_pipe() || !skip_pipe()) {
        if (code_ == Code::Syntax) detail_ = "a typed unit takes its functions from its type: leave act func and out func empty";
        return;
      }
    } else {
      if (!get_pipe()) {
        if (failed()) return;
        if (scan_string(token) != 1) {
          set(Code::Syntax, "expected an activation function");
          return;
        }
        if (!check_function(FunctionKind::Activation, token, Code::ActFunc)) return;
        unit.act_func = token;
        if (!skip_pipe()) return;
      }
      if (!get_pipe()) {
        if (failed()) return;
        if (scan_string(token) != 1) {
          set(Code::Syntax, "expected an output function");
          return;
        }
        if (!check_function(FunctionKind::Output, token, Code::OutFunc)) return;
        unit.out_func = token;
        if (!skip_pipe()) return;
      }
    }
    if (get_alpha()) {
      for (;;) {
        if (!get_symbol(token)) {
          set(Code::Syntax, "expected a site name");
          return;
        }
        if (!find_site_type(token)) {
          set(Code::UndefSite, token);
          return;
        }
        if (std::find(pu.sites_file_order.begin(), pu.sites_file_order.end(), token) != pu.sites_file_order.end()) {
          set(Code::DupSite, token);
          return;
        }
        // Untyped units prepend their sites: memory order is the reverse.
        pu.sites_file_order.insert(pu.sites_file_order.begin(), token);
        if (!comma()) break;
      }
    }
  }
}

void Reader::read_connections() {
  if (!skip_comments()) return;
  if (scan_literals(kConnectionHeader) != 0 || !match_head2(2)) {
    if (!failed()) set(Code::Syntax, "bad column header or dash line");
    return;
  }
  bool new_unit = true, unit_has_sites = false;
  PendingUnit* unit = nullptr;
  int target = 0;
  for (;;) {
    if (match_head2(2)) return;
    if (!skip_comments()) return;
    if (new_unit) {
      if (scan_int(target) != 1) {
        set(Code::Syntax, "expected a target unit number");
        return;
      }
      clear();
      if (!(unit = unit_ptr(target))) return;
      if (!skip_pipe()) return;
    }
    PendingSite* site = nullptr;
    if (unit_has_sites || !get_pipe()) {
      if (failed()) return;
      std::string name;
      if (scan_string(name) != 1) {
        set(Code::Syntax, "expected a site name");
        return;
      }
      if (unit->site_links.empty()) {
        set(Code::NoSites, "unit " + std::to_string(target) + " has no sites, so its site cell must be empty");
        return;
      }
      if (!find_site_type(name)) {
        set(Code::UndefSite, name);
        return;
      }
      for (PendingSite& s : unit->site_links)
        if (s.site == name) site = &s;
      if (!site) {
        set(Code::NoSuchSite, name + " on unit " + std::to_string(target));
        return;
      }
      unit_has_sites = true;
      if (!skip_pipe()) return;
    } else {
      unit_has_sites = false;
      if (!unit->site_links.empty()) {
        set(Code::Syntax, "unit " + std::to_string(target) + " has sites: each group of links needs a site name");
        return;
      }
    }
    for (;;) {
      int source = 0;
      float weight = 0, a = 0, b = 0;
      scan_literals(" ");
      size_t link_start = pos_;
      bool ok = scan_int(source) == 1 && scan_char(':') && scan_float(weight) == 1;
      if (ok) {
        // " (%f,%f) ": optional TACOMA extras.
        scan_literals(" ");
        if (scan_char('(')) {
          ok = scan_float(a) == 1 && scan_char(',') && scan_float(b) == 1;
          if (ok && scan_char(')')) scan_literals(" ");
        }
      }
      if (!ok) {
        set(Code::Syntax, "expected a link \"source:weight\"");
        return;
      }
      clear();
      if (source < 1 || static_cast<size_t>(source) > units_.size()) {
        set(Code::UnitNo, "source " + std::to_string(source) + " (the net has " + std::to_string(units_.size()) + " units)");
        error_pos_ = link_start;
        return;
      }
      auto& sources = site ? site->sources : unit->direct_sources;
      if (!sources.insert(source).second) {
        set(Code::DupLink, std::to_string(source) + " -> " + std::to_string(target));
        error_pos_ = link_start;
        return;
      }
      (site ? site->links : unit->direct).push_back(Link{source, weight, a, b});
      if (!comma()) break;
    }
    if (unit_has_sites) {
      if (get_alpha()) {
        new_unit = false;
      } else {
        if (failed()) return;
        new_unit = true;
        unit_has_sites = false;
      }
    }
  }
}

void Reader::read_subnets(bool layers) {
  if (!skip_comments()) return;
  if (scan_literals(layers ? kLayerHeader : kSubnetHeader) != 0 || !match_head2(1)) {
    if (!failed()) set(Code::Syntax, "bad column header or dash line");
    return;
  }
  for (;;) {
    if (match_head2(1)) return;
    if (!skip_comments()) return;
    int value = 0;
    if (scan_int(value) != 1) {
      set(Code::Syntax, layers ? "expected a layer number" : "expected a subnet number (negative ones cannot be read)");
      return;
    }
    if (!get_pipe()) {
      set(Code::Syntax, "expected '|'");
      return;
    }
    for (;;) {
      int number = 0;
      if (scan_int(number) != 1) {
        set(Code::Syntax, "expected a unit number");
        return;
      }
      PendingUnit* u = unit_ptr(number);
      if (!u) return;
      if (layers) u->unit.layer = static_cast<std::uint16_t>(value);
      else u->unit.subnet = static_cast<std::int16_t>(value);
      if (!comma()) break;
    }
  }
}

void Reader::read_translations() {
  translations_.clear();
  if (!skip_comments()) return;
  if (scan_literals(kTranslationHeader) != 0 || !match_head2(2)) {
    if (!failed()) set(Code::Syntax, "bad column header or dash line");
    return;
  }
  for (;;) {
    if (match_head(2)) return;
    if (!skip_comments()) return;
    int dx = 0, dy = 0, z = 0;
    if (!(scan_int(dx) == 1 && scan_match(" |") && scan_int(dy) == 1 && scan_match(" |") &&
          scan_int(z) == 1)) {
      set(Code::Syntax, "expected \"dx | dy | z\" (the closing dash line must start its line)");
      return;
    }
    // SNNS skips spaces and then one more character (normally the newline).
    int c;
    do c = get();
    while (c == ' ');
    translations_.push_back({dx, dy, z});
  }
}

void Reader::read_time_delays() {
  if (!skip_comments()) return;
  if (scan_literals(kTimeDelayHeader) != 0) {
    set(Code::Syntax, "bad column header");
    return;
  }
  if (!match_head2(5)) {
    if (!failed()) set(Code::Syntax, "bad dash line");
    return;
  }
  for (;;) {
    if (match_head2(5)) return;
    if (!skip_comments()) return;
    int v[6] = {};
    const int widths[6] = {4, 4, 4, 5, 5, 6};
    bool ok = true;
    for (int i = 0; i < 6 && ok; ++i) {
      if (i > 0) ok = scan_match(" |");
      ok = ok && scan_int(v[i], widths[i]) == 1;
    }
    if (!ok) {
      set(Code::Syntax, "expected \"no. | LLN | LUN | Toff | Soff | Ctype\"");
      return;
    }
    if (v[0] < 1 || static_cast<size_t>(v[0]) > units_.size()) {
      set(Code::Syntax, "unit " + std::to_string(v[0]) + " does not exist");
      return;
    }
    units_[static_cast<size_t>(v[0]) - 1].unit.time_delay = TimeDelay{v[1], v[2], v[3], v[4], v[5]};
  }
}

// -------------------------------------------------------------------- run

NetworkFile Reader::run() {
  read_header();
  struct HeaderFunction {
    const std::string& name;
    FunctionKind kind;
    Code code;
  };
  for (const HeaderFunction& f : {HeaderFunction{learn_, FunctionKind::Learning, Code::LearnFunc},
                                  HeaderFunction{update_, FunctionKind::Update, Code::UpdateFunc},
                                  HeaderFunction{prune_, FunctionKind::Pruning, Code::PruneFunc},
                                  HeaderFunction{ff_learn_, FunctionKind::FeedForwardLearning, Code::LearnFunc}}) {
    // SNNS checks the functions after the whole header, so it reports the
    // header's last line.
    if (!f.name.empty() && !is_snns_function(f.kind, f.name))
      throw FileError(file_, header_end_line_, std::string(code_text(f.code)) + ": " + f.name +
                                                   " (SNNS 4.3 has no such function)");
  }

  int stop_line = 0;
  std::string stop_text;
  for (;;) {
    Section s = get_section();
    if (s.title == -2) break;
    if (s.title == -1) {
      // SNNS ends the load here, successfully, ignoring the rest.
      stop_line = line_at(s.start);
      stop_text = s.rest;
      break;
    }
    switch (s.title) {
      case kSiteSection: read_sites(); break;
      case kTypeSection: read_types(); break;
      case kUnitSection: read_units(); break;
      case kConnectionSection:
        // Sites are known now: give every unit its (empty) per-site lists.
        for (PendingUnit& u : units_)
          if (u.site_links.empty())
            for (const std::string& site : u.sites_file_order) u.site_links.push_back({site, {}, {}});
        read_connections();
        break;
      case kSubnetSection: read_subnets(false); break;
      case kDefaultSection: read_defaults(); break;
      case kLayerSection: read_subnets(true); break;
      case kTranslationSection: read_translations(); break;
      case kTimeDelaySection: read_time_delays(); break;
      default:
        raise(Code::Format, std::string("\"") + kTitles[s.title] + "\" belongs in the header, not between sections",
              s.start, line_at(s.start));
    }
    if (failed()) raise_current();
  }
  if (units_.empty()) {
    std::string why = "the file defines no units";
    if (stop_line > 0) {
      while (!stop_text.empty() && is_space(static_cast<unsigned char>(stop_text.back()))) stop_text.pop_back();
      why += "; SNNS stops reading silently at this line, which is no section title";
      throw FileError(file_, stop_line, std::string(code_text(Code::NoUnits)) + ": " + why, stop_text);
    }
    throw FileError(file_, line_at(text_.size()), std::string(code_text(Code::NoUnits)) + ": " + why);
  }

  NetworkFile net;
  net.name = name_;
  if (!learn_.empty()) net.learning_function = learn_;
  if (!update_.empty()) net.update_function = update_;
  net.pruning_function = prune_.empty() ? "MagPruning" : prune_;
  net.subordinate_learning_function = ff_learn_.empty() ? "Std_Backpropagation" : ff_learn_;
  net.defaults = defaults_;
  net.site_types.assign(sites_.rbegin(), sites_.rend());
  for (auto t = types_.rbegin(); t != types_.rend(); ++t) {
    UnitType type = t->type;
    std::reverse(type.sites.begin(), type.sites.end());
    net.unit_types.push_back(std::move(type));
  }
  for (PendingUnit& pu : units_) {
    Unit unit = std::move(pu.unit);
    if (unit.type_name.empty()) unit.sites = pu.sites_file_order;
    unit.links.assign(pu.direct.rbegin(), pu.direct.rend());
    if (pu.site_links.empty())
      for (const std::string& site : pu.sites_file_order) pu.site_links.push_back({site, {}, {}});
    for (PendingSite& s : pu.site_links) unit.site_links.push_back({s.site, {s.links.rbegin(), s.links.rend()}});
    net.units.push_back(std::move(unit));
  }
  net.translations = translations_;
  return net;
}

}  // namespace

NetworkFile read_network_file(std::string_view text, const std::string& file_name) {
  return Reader(text, file_name).run();
}

}  // namespace snns
