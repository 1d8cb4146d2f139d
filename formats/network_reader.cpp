// The .net loader's grammar. It follows SNNS 4.3's loader step by step
// (shared/snns/FORMATS.md §2): line reads for the first line, the header and
// the section titles, scanf-like reads (snns_scanner.h) inside the tables,
// so that exactly the files SNNS accepts are accepted, and with SNNS's
// messages. NetAssembly (network_assembly.h) holds what is read.
#include <algorithm>
#include <optional>

#include "formats/char_class.h"
#include "formats/error.h"
#include "formats/network_assembly.h"
#include "formats/network_file.h"
#include "formats/snns_functions.h"
#include "formats/snns_scanner.h"

namespace snns {
namespace {

// SNNS's section titles, in the order its matcher tries them.
enum class Title {
  File, GeneratedAt, NetworkName, NoOfUnits, NoOfConnections, NoOfUnitTypes, NoOfSiteTypes,
  LearningFunction, Sites, Types, Units, Connections, Subnets, Defaults, SourceFiles, Layers,
  UpdateFunction, Translations, TimeDelays, PruningFunction, SubordinateFunction,
};
struct TitleText {
  Title title;
  const char* text;
};
constexpr TitleText kTitles[] = {
    {Title::File, "SNNS network definition file"},
    {Title::GeneratedAt, "generated at"},
    {Title::NetworkName, "network name"},
    {Title::NoOfUnits, "no. of units"},
    {Title::NoOfConnections, "no. of connections"},
    {Title::NoOfUnitTypes, "no. of unit types"},
    {Title::NoOfSiteTypes, "no. of site types"},
    {Title::LearningFunction, "learning function"},
    {Title::Sites, "site definition section"},
    {Title::Types, "type definition section"},
    {Title::Units, "unit definition section"},
    {Title::Connections, "connection definition section"},
    {Title::Subnets, "subnet definition section"},
    {Title::Defaults, "unit default section"},
    {Title::SourceFiles, "source files"},
    {Title::Layers, "layer definition section"},
    {Title::UpdateFunction, "update function"},
    {Title::Translations, "3D translation section"},
    {Title::TimeDelays, "time delay section"},
    {Title::PruningFunction, "pruning function"},
    {Title::SubordinateFunction, "subordinate learning function"},
};
const char* title_text(Title title) {
  for (const TitleText& t : kTitles)
    if (t.title == title) return t.text;
  return "";
}

// A table: its column header (a scanf literal, each space "any whitespace")
// and the number of '|' in its dash lines.
struct Table {
  const char* header;
  int bars;
};
constexpr Table kSiteTable{" site name | site function", 1};
constexpr Table kTypeTable{" name | act func | out func | sites", 3};
constexpr Table kDefaultTable{" act | bias | st | subnet | layer | act func | out func", 6};
constexpr Table kUnitTable{" no. | typeName | unitName | act | bias | st | position | act func | out func | sites", 9};
constexpr Table kConnectionTable{" target | site | source:weight", 2};
constexpr Table kSubnetTable{" subnet | unitNo.", 1};
constexpr Table kLayerTable{" layer | unitNo.", 1};
constexpr Table kTranslationTable{" delta x | delta y | z", 2};
constexpr Table kTimeDelayTable{" no. | LLN | LUN | Toff | Soff | Ctype", 5};

// SNNS's error codes that the loader can raise, with SNNS's wording.
enum class Code { Eof, Syntax, Format, UnitNo, TType, Symbol, ActFunc, OutFunc, SiteFunc, LearnFunc,
                  UpdateFunc, PruneFunc, FType, UndefSite, NoSites, NoSuchSite, DupSite, RedefSite,
                  DupLink, Malloc1, NoUnits };

const char* code_text(Code code) {
  switch (code) {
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

// An error as SNNS's loader records it, and where the reader stood.
struct Failure {
  Code code;
  std::string detail;
  size_t offset;
};

// A line read as a possible section title.
struct Section {
  std::optional<Title> title;  // nullopt: no section title
  std::string rest;            // what follows the title
  size_t start = 0;
};

// sscanf(rest, " :%80s") / " :%d" on a header line.
struct LineScan {
  enum Result { Match, NoMatch, Nothing };  // Nothing: the line ends first
  std::string_view s;
  size_t p = 0;
  void skip() {
    while (p < s.size() && is_space(s[p])) ++p;
  }
  Result colon() {
    skip();
    if (p >= s.size()) return Nothing;
    if (s[p] != ':') return NoMatch;
    ++p;
    return Match;
  }
  Result word(std::string& out, size_t width = 80) {
    skip();
    if (p >= s.size()) return Nothing;
    size_t b = p;
    while (p < s.size() && !is_space(s[p]) && p - b < width) ++p;
    out = std::string(s.substr(b, p - b));
    return Match;
  }
  Result number() {
    skip();
    if (p >= s.size()) return Nothing;
    size_t q = p;
    if (s[q] == '+' || s[q] == '-') ++q;
    if (q >= s.size()) return Nothing;
    return is_digit(s[q]) ? Match : NoMatch;
  }
};

LineScan::Result colon_word(const std::string& rest, std::string& out) {
  LineScan scan{rest};
  LineScan::Result r = scan.colon();
  return r == LineScan::Match ? scan.word(out) : r;
}

LineScan::Result colon_number(const std::string& rest) {
  LineScan scan{rest};
  LineScan::Result r = scan.colon();
  return r == LineScan::Match ? scan.number() : r;
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : in_(text), text_(text), file_(file) {}

  NetworkFile run();

 private:
  // ---- errors ----
  [[noreturn]] void raise(Code code, const std::string& detail, size_t offset, int line = 0) const;
  [[noreturn]] void fail(Code code, std::string detail = {}) const { raise(Failure{code, std::move(detail), in_.offset()}); }
  [[noreturn]] void raise(const Failure& f) const;
  // SNNS's loader keeps going after a malformed dash line where a row may
  // follow: the error stays recorded until a later step replaces it, clears
  // it (a row read far enough) or reports it (a check of the error code, or
  // the end of the section).
  void clear_pending() { pending_.reset(); }
  void raise_pending() const {
    if (pending_) raise(*pending_);
  }

  // ---- steps shared by the sections ----
  std::optional<Section> next_section();
  // The column header and first dash line; false if the file ends before.
  bool open_table(const Table& table, const char* bad_header = "bad column header or dash line",
                  const char* bad_dash = "bad column header or dash line");
  // At the top of a table's row loop: false at the closing dash line or the
  // end of the input.
  bool row_follows(const Table& table, bool skip_space = true);
  DashLine dash_line_after_space(int bars) { return in_.skip_space() ? in_.dash_line(bars) : DashLine::End; }
  void skip_pipe();
  // At an optional cell: true if it is empty ('|' straight away).
  bool empty_cell();
  std::string symbol();
  std::string word(const char* what);
  // The spot of a value of `length` characters that ends at `end`.
  SourceSpot spot_before(size_t end, size_t length) const;
  // The spot of `value`'s first appearance in the line holding `offset`.
  SourceSpot spot_of(const std::string& value, size_t offset) const;
  void symbol_ok(const std::string& name) const;
  void check_function(FunctionKind kind, const std::string& name, Code code) const;
  PendingUnit& unit(int number);

  // ---- the parts of the file ----
  void read_header();
  void read_sites();
  void read_types();
  void read_defaults();
  void read_units();
  void read_unit_row(int expected);
  void read_connections();
  void read_subnets(bool layers);
  void read_translations();
  void read_time_delays();

  SnnsScanner in_;
  std::string_view text_;
  std::string file_;
  std::optional<Failure> pending_;

  bool three_d_ = false;
  int header_end_line_ = 1;
  int no_of_site_types_ = 0;  // SNNS's NoOfSiteTypes: entries of the last site section
  NetAssembly net_;
};

void Reader::raise(Code code, const std::string& detail, size_t offset, int line) const {
  // Point at the token: back over the whitespace already skipped, unless the
  // reader stands at the start of the token it could not read.
  size_t p = std::min(offset, text_.size());
  bool at_token = p < text_.size() && !is_space(text_[p]) && (p == 0 || is_space(text_[p - 1]));
  if (!at_token)
    while (p > 0 && is_space(text_[p - 1])) --p;
  if (line == 0) line = in_.position(at_token || p == 0 ? p : p - 1).line;
  std::string message = code_text(code);
  if (!detail.empty()) message += ": " + detail;
  size_t begin = at_token ? p : (p > 0 ? p - 1 : 0);
  while (begin > 0 && text_[begin - 1] != '\n' && !is_space(text_[begin - 1])) --begin;
  std::string near;
  if (!text_.empty()) {
    size_t end = begin;
    while (end < text_.size() && text_[end] != '\n' && end - begin < 40) ++end;
    near = std::string(text_.substr(begin, end - begin));
    while (!near.empty() && is_space(near.back())) near.pop_back();
  }
  // The caret: where the reader stopped inside a word, else at the start of
  // the text shown as "near".
  bool inside_word = !at_token && p < text_.size() && !is_space(text_[p]);
  size_t spot = at_token || inside_word ? p : begin;
  TextPosition at = in_.position(spot);
  // A line given that is not the spot's (line 1 of a file that is only
  // comments) gets no column.
  if (at.line != line) throw FileError(file_, line, message, near);
  throw FileError(file_, line, message, near, at.column, std::string(in_.line_text(spot)));
}

void Reader::raise(const Failure& f) const {
  std::string detail = f.detail;
  if (detail.empty()) {
    switch (f.code) {
      case Code::Eof: detail = "the file ends inside a table (closing dash line missing?)"; break;
      case Code::Syntax: detail = "this does not fit the table's layout"; break;
      default: break;
    }
  }
  raise(f.code, detail, f.offset);
}

// ------------------------------------------------------------ shared steps

std::optional<Section> Reader::next_section() {
  if (!in_.skip_comments()) return std::nullopt;
  Section section;
  section.start = in_.offset();
  std::string line = in_.read_line();
  // C string semantics: a NUL ends the line for the comparison.
  std::string cline = line.substr(0, line.find('\0'));
  for (const TitleText& t : kTitles) {
    const char* s1 = cline.c_str();
    const char* s2 = t.text;
    while (*s2 != '\0') {
      if (*s1 == ' ') ++s1;
      if (*s2 == ' ') ++s2;
      if (*s1++ != *s2++) break;
      if (*s2 == '\0') {
        section.title = t.title;
        section.rest = std::string(s1);
        return section;
      }
    }
  }
  section.rest = cline;
  return section;
}

bool Reader::open_table(const Table& table, const char* bad_header, const char* bad_dash) {
  if (!in_.skip_comments()) return false;
  // scanf's result only tells the end of input apart: a header that does not
  // match shows in the dash line.
  if (in_.literals(table.header) == Found::End) fail(Code::Syntax, bad_header);
  switch (dash_line_after_space(table.bars)) {
    case DashLine::Yes: return true;
    case DashLine::End: fail(Code::Eof);
    case DashLine::Malformed: fail(Code::Syntax, "malformed dash line (wrong number of columns?)");
    case DashLine::No: break;
  }
  fail(Code::Syntax, bad_dash);
}

bool Reader::row_follows(const Table& table, bool skip_space) {
  switch (skip_space ? dash_line_after_space(table.bars) : in_.dash_line(table.bars)) {
    case DashLine::Yes: return false;
    case DashLine::End: fail(Code::Eof);
    case DashLine::Malformed:
      pending_ = Failure{Code::Syntax, "malformed dash line (wrong number of columns?)", in_.offset()};
      break;
    case DashLine::No: break;
  }
  return in_.skip_comments();
}

void Reader::skip_pipe() {
  switch (in_.pipe()) {
    case Found::Yes: return;
    case Found::End: fail(Code::Eof);
    case Found::No: fail(Code::Syntax, "expected '|'");
  }
}

bool Reader::empty_cell() {
  switch (in_.pipe()) {
    case Found::Yes: return true;
    case Found::End: fail(Code::Eof);
    case Found::No: break;
  }
  raise_pending();
  return false;
}

std::string Reader::symbol() {
  Symbol s = in_.symbol();
  switch (s.status) {
    case Symbol::Ok: break;
    case Symbol::End: fail(Code::Eof);
    case Symbol::TooLong: fail(Code::Syntax, "name longer than 250 characters");
    case Symbol::Empty: fail(Code::Syntax, "expected a name");
  }
  return s.text;
}

std::string Reader::word(const char* what) {
  std::optional<std::string> w = in_.word();
  if (!w) fail(Code::Syntax, std::string("expected ") + what);
  return *w;
}

void Reader::symbol_ok(const std::string& name) const {
  if (name.empty() || !is_alpha(name[0]) || name.find_first_of("|,") != std::string::npos)
    fail(Code::Symbol, "\"" + name + "\"");
}

void Reader::check_function(FunctionKind kind, const std::string& name, Code code) const {
  if (!is_snns_function(kind, name)) fail(code, name + " (SNNS 4.3 has no such function)");
}

PendingUnit& Reader::unit(int number) {
  PendingUnit* u = net_.unit(number);
  if (!u) fail(Code::UnitNo, std::to_string(number) + " (the net has " + std::to_string(net_.units.size()) + " units)");
  return *u;
}

// ------------------------------------------------------------------ header

void Reader::read_header() {
  std::optional<Section> first = next_section();
  if (!first || first->title != Title::File)
    raise(Code::Format, "the first line must be \"SNNS network definition file <version>\"",
          first ? first->start : in_.offset(), first ? in_.position(first->start).line : 1);
  int first_line = in_.position(first->start).line;
  std::string version;
  if (LineScan{first->rest}.word(version) != LineScan::Match)
    raise(Code::Format, "no version after \"SNNS network definition file\"", first->start, first_line);
  three_d_ = version.find("-3D") != std::string::npos;
  int lines = (version.find("V1.4") != std::string::npos || version.find("V2.1") != std::string::npos) ? 9 : 8;
  header_end_line_ = first_line;

  for (int i = 0; i < lines; ++i) {
    std::optional<Section> s = next_section();
    // SNNS's header reader gives up quietly on a line it does not know (the
    // line is consumed); the section loop then meets the remaining header
    // lines and refuses them.
    if (!s || !s->title) return;
    const Title title = *s->title;
    int line = in_.position(s->start).line;
    header_end_line_ = line;
    LineScan::Result r = LineScan::Match;
    std::string value;
    switch (title) {
      case Title::GeneratedAt:
      case Title::SourceFiles: break;
      case Title::NetworkName:
        r = colon_word(s->rest, value);
        if (r == LineScan::Nothing) raise(Code::Syntax, "no name after \"network name :\"", s->start, line);
        net_.name = r == LineScan::Match ? value : std::string();
        r = LineScan::Match;
        break;
      case Title::NoOfUnits:
      case Title::NoOfConnections:
      case Title::NoOfUnitTypes:
      case Title::NoOfSiteTypes: r = colon_number(s->rest); break;
      case Title::LearningFunction:
      case Title::UpdateFunction:
      case Title::PruningFunction:
      case Title::SubordinateFunction:
        r = colon_word(s->rest, value);
        if (r == LineScan::Nothing)
          raise(Code::Syntax, std::string("no name after \"") + title_text(title) + " :\"", s->start, line);
        if (r == LineScan::NoMatch) value.clear();
        r = LineScan::Match;
        if (title == Title::LearningFunction) {
          net_.learning_function = value;
          net_.learning_function_at = spot_of(value, s->start);
          if (value == "PruningFeedForward") lines += 2;
        } else if (title == Title::UpdateFunction) {
          net_.update_function = value;
          net_.update_function_at = spot_of(value, s->start);
        }
        else if (title == Title::PruningFunction) net_.pruning_function = value;
        else net_.subordinate_function = value;
        break;
      default:
        raise(Code::Format, std::string("\"") + title_text(title) + "\" where a header line was expected (" +
                                std::to_string(lines) + " header lines are required for this version)",
              s->start, line);
    }
    if (r == LineScan::Nothing)
      raise(Code::Eof, std::string("no number after \"") + title_text(title) + "\"", s->start, line);
    if (r != LineScan::Match)
      raise(Code::Syntax, std::string("expected \": <number>\" after \"") + title_text(title) + "\"", s->start, line);
  }
}

// ---------------------------------------------------------------- sections

void Reader::read_sites() {
  if (!open_table(kSiteTable)) return;
  no_of_site_types_ = 0;
  while (row_follows(kSiteTable)) {
    std::string name = symbol();
    skip_pipe();
    std::string func = symbol();
    clear_pending();
    check_function(FunctionKind::Site, func, Code::SiteFunc);
    symbol_ok(name);
    if (net_.find_site(name)) fail(Code::RedefSite, name);
    net_.sites.push_back({name, func});
    ++no_of_site_types_;
  }
}

void Reader::read_types() {
  if (!open_table(kTypeTable)) return;
  while (row_follows(kTypeTable)) {
    std::optional<std::string> name, act, out;
    if (!(name = in_.word()) || in_.pipe() != Found::Yes || !(act = in_.word()) || in_.pipe() != Found::Yes ||
        !(out = in_.word()))
      fail(Code::Syntax, "expected \"name | act func | out func |\"");
    const size_t row = in_.offset();  // still on the type's row
    skip_pipe();
    std::vector<std::string> site_names;
    if (in_.newline() != Found::Yes) {
      do {
        if (static_cast<int>(site_names.size()) >= no_of_site_types_)
          fail(Code::Syntax, "more sites than the site section defines");
        site_names.push_back(symbol());
      } while (in_.comma() == Found::Yes);
    }
    clear_pending();
    symbol_ok(*name);
    if (net_.find_type(*name)) continue;  // SNNS ignores a second type of the same name
    check_function(FunctionKind::Output, *out, Code::OutFunc);
    check_function(FunctionKind::Activation, *act, Code::ActFunc);
    for (const std::string& site : site_names)
      if (!net_.find_site(site)) fail(Code::UndefSite, site);
    net_.types.push_back(UnitType{*name, *act, *out, site_names, spot_of(*act, row), spot_of(*out, row)});
  }
}

SourceSpot Reader::spot_before(size_t end, size_t length) const {
  const size_t start = end - std::min(end, length);
  const TextPosition at = in_.position(start);
  return SourceSpot{at.line, at.column, std::string(in_.line_text(start))};
}

SourceSpot Reader::spot_of(const std::string& value, size_t offset) const {
  const TextPosition at = in_.position(offset);
  const std::string text(in_.line_text(offset));
  const size_t found = text.find(value);
  return SourceSpot{at.line, found == std::string::npos ? 0 : static_cast<int>(found) + 1, text};
}

void Reader::read_defaults() {
  if (!open_table(kDefaultTable)) return;
  std::optional<float> act, bias;
  std::optional<int> subnet, layer;
  std::optional<std::string> st, act_func, out_func;
  auto bar = [&] { return in_.pipe() == Found::Yes; };
  if (!((act = in_.real()) && bar() && (bias = in_.real()) && bar() && (st = in_.word()) && bar() &&
        (subnet = in_.integer()) && bar() && (layer = in_.integer()) && bar() && (act_func = in_.word()) &&
        bar() && (out_func = in_.word())))
    fail(Code::Syntax, "expected \"act | bias | st | subnet | layer | act func | out func\"");
  std::optional<UnitRole> role = role_from_code(*st);
  if (!role) fail(Code::TType, "\"" + *st + "\"");
  check_function(FunctionKind::Activation, *act_func, Code::ActFunc);
  check_function(FunctionKind::Output, *out_func, Code::OutFunc);
  net_.defaults = UnitDefaults{*act,      *bias,     *role,
                               *subnet,   *layer,    *act_func,
                               *out_func, spot_of(*act_func, in_.offset()), spot_of(*out_func, in_.offset())};
  switch (dash_line_after_space(kDefaultTable.bars)) {
    case DashLine::Yes: return;
    case DashLine::End: fail(Code::Eof);
    case DashLine::Malformed: fail(Code::Syntax, "malformed dash line (wrong number of columns?)");
    case DashLine::No: fail(Code::Syntax, "closing dash line expected after the default row");
  }
}

void Reader::read_units() {
  if (!open_table(kUnitTable)) return;
  for (int expected = 1; row_follows(kUnitTable); ++expected) read_unit_row(expected);
}

void Reader::read_unit_row(int expected) {
  std::optional<int> number = in_.integer();
  if (!number) fail(Code::Syntax, "expected a unit number");
  if (*number != expected)
    fail(Code::UnitNo, std::to_string(*number) + " (expected " + std::to_string(expected) + ")");
  skip_pipe();

  const bool typed = !empty_cell();
  if (typed) {
    std::string name = word("a type name");
    const UnitType* type = net_.find_type(name);
    if (!type) fail(Code::FType, name);
    net_.add_unit(type);
    clear_pending();
    skip_pipe();
  } else {
    if (net_.units.size() + 1 != static_cast<size_t>(*number))
      fail(Code::Malloc1, "a second unit definition section cannot restart the numbering");
    net_.add_unit(nullptr);
  }
  // As in SNNS, the row's values go to unit `expected`, which for a typed
  // unit in a second unit section is not the unit just added.
  PendingUnit& pu = *net_.unit(expected);
  Unit& unit = pu.unit;

  if (!empty_cell()) {
    std::string name = word("a unit name");
    symbol_ok(name);
    unit.name = name;
    skip_pipe();
  }
  if (!empty_cell()) {
    std::optional<float> act = in_.real();
    if (!act) fail(Code::Syntax, "expected an activation value");
    unit.act = unit.initial_act = *act;
    skip_pipe();
  }
  if (!empty_cell()) {
    std::optional<float> bias = in_.real();
    if (!bias) fail(Code::Syntax, "expected a bias value");
    unit.bias = *bias;
    skip_pipe();
  }
  if (!empty_cell()) {
    std::string code = word("a unit type code");
    std::optional<UnitRole> role = role_from_code(code);
    if (!role) fail(Code::TType, "\"" + code + "\" (one of i, o, h, d, s, si, so, sh, sd)");
    unit.role = *role;
    skip_pipe();
  }
  // Position: "%d , %d" (2-D files) or "%d , %d, %d" (-3D files): the
  // second comma must follow y directly.
  std::optional<int> x, y, z = 0;
  bool pos_ok = (x = in_.integer()) && in_.literals(" ,") == Found::Yes && (y = in_.integer());
  if (pos_ok && three_d_) pos_ok = in_.character(',') && (z = in_.integer());
  if (!pos_ok) fail(Code::Syntax, three_d_ ? "expected a position \"x, y, z\"" : "expected a position \"x, y\"");
  unit.x = static_cast<std::int16_t>(*x);
  unit.y = static_cast<std::int16_t>(*y);
  unit.z = static_cast<std::int16_t>(*z);
  skip_pipe();

  if (typed) {
    for (int i = 0; i < 2; ++i) {
      switch (in_.pipe()) {
        case Found::Yes: break;
        case Found::End: fail(Code::Eof);
        case Found::No:
          fail(Code::Syntax, "a typed unit takes its functions from its type: leave act func and out func empty");
      }
    }
  } else {
    if (!empty_cell()) {
      std::string func = word("an activation function");
      check_function(FunctionKind::Activation, func, Code::ActFunc);
      unit.act_func = func;
      unit.act_func_at = spot_before(in_.offset(), func.size());
      skip_pipe();
    }
    if (!empty_cell()) {
      std::string func = word("an output function");
      check_function(FunctionKind::Output, func, Code::OutFunc);
      unit.out_func = func;
      unit.out_func_at = spot_before(in_.offset(), func.size());
      skip_pipe();
    }
  }
  if (in_.letter() != Found::Yes) return;
  do {
    Symbol site = in_.symbol();
    if (site.status != Symbol::Ok) fail(Code::Syntax, "expected a site name");
    if (!net_.find_site(site.text)) fail(Code::UndefSite, site.text);
    if (std::find(pu.sites_file_order.begin(), pu.sites_file_order.end(), site.text) != pu.sites_file_order.end())
      fail(Code::DupSite, site.text);
    // Untyped units prepend their sites: memory order is the reverse.
    pu.sites_file_order.insert(pu.sites_file_order.begin(), site.text);
  } while (in_.comma() == Found::Yes);
}

void Reader::read_connections() {
  if (!open_table(kConnectionTable)) return;
  bool new_unit = true, unit_has_sites = false;
  PendingUnit* unit = nullptr;
  int target = 0;
  while (row_follows(kConnectionTable)) {
    if (new_unit) {
      std::optional<int> t = in_.integer();
      if (!t) fail(Code::Syntax, "expected a target unit number");
      target = *t;
      clear_pending();
      unit = &this->unit(target);
      skip_pipe();
    }
    // A unit with sites continues with its next site group straight away.
    bool named = unit_has_sites;
    if (unit_has_sites) raise_pending();
    else named = !empty_cell();
    PendingSite* site = nullptr;
    if (named) {
      std::string name = word("a site name");
      if (unit->site_links.empty())
        fail(Code::NoSites, "unit " + std::to_string(target) + " has no sites, so its site cell must be empty");
      if (!net_.find_site(name)) fail(Code::UndefSite, name);
      for (PendingSite& s : unit->site_links)
        if (s.site == name) site = &s;
      if (!site) fail(Code::NoSuchSite, name + " on unit " + std::to_string(target));
      unit_has_sites = true;
      skip_pipe();
    } else if (!unit->site_links.empty()) {
      fail(Code::Syntax, "unit " + std::to_string(target) + " has sites: each group of links needs a site name");
    }
    do {
      in_.literals(" ");
      const size_t link_start = in_.offset();
      std::optional<int> source;
      std::optional<float> weight, a = 0.0f, b = 0.0f;
      bool ok = (source = in_.integer()) && in_.character(':') && (weight = in_.real());
      if (ok) {
        // " (%f,%f) ": optional TACOMA extras.
        in_.literals(" ");
        if (in_.character('(')) {
          ok = (a = in_.real()) && in_.character(',') && (b = in_.real());
          if (ok && in_.character(')')) in_.literals(" ");
        }
      }
      if (!ok) fail(Code::Syntax, "expected a link \"source:weight\"");
      clear_pending();
      if (!net_.unit(*source))
        raise(Failure{Code::UnitNo, "source " + std::to_string(*source) + " (the net has " +
                                        std::to_string(net_.units.size()) + " units)", link_start});
      auto& sources = site ? site->sources : unit->direct_sources;
      if (!sources.insert(*source).second)
        raise(Failure{Code::DupLink, std::to_string(*source) + " -> " + std::to_string(target), link_start});
      (site ? site->links : unit->direct).push_back(Link{*source, *weight, *a, *b});
    } while (in_.comma() == Found::Yes);
    if (unit_has_sites) {
      switch (in_.letter()) {
        case Found::Yes: new_unit = false; break;
        case Found::End: fail(Code::Eof);
        case Found::No:
          new_unit = true;
          unit_has_sites = false;
          break;
      }
    }
  }
}

void Reader::read_subnets(bool layers) {
  const Table& table = layers ? kLayerTable : kSubnetTable;
  if (!open_table(table)) return;
  while (row_follows(table)) {
    std::optional<int> value = in_.integer();
    if (!value)
      fail(Code::Syntax, layers ? "expected a layer number" : "expected a subnet number (negative ones cannot be read)");
    if (in_.pipe() != Found::Yes) fail(Code::Syntax, "expected '|'");
    do {
      std::optional<int> number = in_.integer();
      if (!number) fail(Code::Syntax, "expected a unit number");
      Unit& u = unit(*number).unit;
      if (layers) u.layer = static_cast<std::uint16_t>(*value);
      else u.subnet = static_cast<std::int16_t>(*value);
    } while (in_.comma() == Found::Yes);
  }
}

void Reader::read_translations() {
  net_.translations.clear();
  if (!open_table(kTranslationTable)) return;
  // The closing dash line must start its line here: no whitespace skipped.
  while (row_follows(kTranslationTable, false)) {
    std::optional<int> dx, dy, z;
    if (!((dx = in_.integer()) && in_.literals(" |") == Found::Yes && (dy = in_.integer()) &&
          in_.literals(" |") == Found::Yes && (z = in_.integer())))
      fail(Code::Syntax, "expected \"dx | dy | z\" (the closing dash line must start its line)");
    // SNNS skips spaces and then one more character (normally the newline).
    int c;
    do c = in_.get();
    while (c == ' ');
    net_.translations.push_back({*dx, *dy, *z});
  }
}

void Reader::read_time_delays() {
  if (!open_table(kTimeDelayTable, "bad column header", "bad dash line")) return;
  while (row_follows(kTimeDelayTable)) {
    int v[6] = {};
    const int widths[6] = {4, 4, 4, 5, 5, 6};
    for (int i = 0; i < 6; ++i) {
      std::optional<int> n;
      if ((i > 0 && in_.literals(" |") != Found::Yes) || !(n = in_.integer(widths[i])))
        fail(Code::Syntax, "expected \"no. | LLN | LUN | Toff | Soff | Ctype\"");
      v[i] = *n;
    }
    PendingUnit* u = net_.unit(v[0]);
    if (!u) fail(Code::Syntax, "unit " + std::to_string(v[0]) + " does not exist");
    u->unit.time_delay = TimeDelay{v[1], v[2], v[3], v[4], v[5]};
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
  for (const HeaderFunction& f :
       {HeaderFunction{net_.learning_function, FunctionKind::Learning, Code::LearnFunc},
        HeaderFunction{net_.update_function, FunctionKind::Update, Code::UpdateFunc},
        HeaderFunction{net_.pruning_function, FunctionKind::Pruning, Code::PruneFunc},
        HeaderFunction{net_.subordinate_function, FunctionKind::FeedForwardLearning, Code::LearnFunc}}) {
    // SNNS checks the functions after the whole header, so it reports the
    // header's last line (and no column).
    if (!f.name.empty() && !is_snns_function(f.kind, f.name))
      throw FileError(file_, header_end_line_, std::string(code_text(f.code)) + ": " + f.name +
                                                   " (SNNS 4.3 has no such function)");
  }

  std::optional<Section> stop;  // the line where SNNS stopped, if not at the end
  while (std::optional<Section> s = next_section()) {
    if (!s->title) {
      // SNNS ends the load here, successfully, ignoring the rest.
      stop = s;
      break;
    }
    switch (*s->title) {
      case Title::Sites: read_sites(); break;
      case Title::Types: read_types(); break;
      case Title::Units: read_units(); break;
      case Title::Connections:
        net_.open_site_links();
        read_connections();
        break;
      case Title::Subnets: read_subnets(false); break;
      case Title::Defaults: read_defaults(); break;
      case Title::Layers: read_subnets(true); break;
      case Title::Translations: read_translations(); break;
      case Title::TimeDelays: read_time_delays(); break;
      default:
        raise(Code::Format, std::string("\"") + title_text(*s->title) + "\" belongs in the header, not between sections",
              s->start, in_.position(s->start).line);
    }
    raise_pending();
  }
  if (net_.units.empty()) {
    std::string why = "the file defines no units";
    if (stop) {
      std::string text = stop->rest;
      while (!text.empty() && is_space(text.back())) text.pop_back();
      why += "; SNNS stops reading silently at this line, which is no section title";
      TextPosition at = in_.position(stop->start);
      throw FileError(file_, at.line, std::string(code_text(Code::NoUnits)) + ": " + why, text, at.column,
                      std::string(in_.line_text(stop->start)));
    }
    throw FileError(file_, in_.position(text_.size()).line, std::string(code_text(Code::NoUnits)) + ": " + why);
  }
  return net_.assemble();
}

}  // namespace

NetworkFile read_network_file(std::string_view text, const std::string& file_name) {
  return Reader(text, file_name).run();
}

}  // namespace snns
