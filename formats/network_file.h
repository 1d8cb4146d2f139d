#pragma once
// SNNS network definition files (.net), V1.4-3D and older versions read,
// V1.4-3D written exactly as SNNS 4.3's saveNet writes it
// (shared/snns/FORMATS.md §2).
//
// The model holds what SNNS holds after loading a file. All lists are in
// SNNS's *memory* order, which for links, sites, site types and unit types is
// the reverse of the order in the file read (FORMATS.md §2.15); the writer
// emits them in memory order, so load followed by save matches SNNS.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace snns {

// The `st` column.
enum class UnitRole { Input, Output, Hidden, Dual, Special, SpecialInput, SpecialOutput, SpecialHidden, SpecialDual };

// "i", "o", "h", "d", "s", "si", "so", "sh", "sd".
const char* role_code(UnitRole role);
std::optional<UnitRole> role_from_code(std::string_view code);

// Where a value was read, for messages about it after reading: 1-based line
// and column and that line's text; line 0: not read from a file.
struct SourceSpot {
  int line = 0;
  int column = 0;
  std::string text;
};

struct SiteType {
  std::string name;
  std::string function;
};

struct UnitType {
  std::string name;
  std::string act_func;
  std::string out_func;
  std::vector<std::string> sites;  // memory order
  SourceSpot act_func_at, out_func_at;
};

struct Link {
  int source = 0;  // 1-based unit number
  float weight = 0.0f;
  // TACOMA extras "(a,b)" after the weight, kept as read.
  float tacoma_a = 0.0f;
  float tacoma_b = 0.0f;
};

struct SiteLinks {
  std::string site;         // site name
  std::vector<Link> links;  // memory order
};

struct TimeDelay {
  int lln = 0, lun = 0, toff = 0, soff = 0, ctype = 0;
};

struct UnitDefaults {
  float act = 0.0f;
  float bias = 0.0f;
  UnitRole role = UnitRole::Hidden;
  int subnet = 0;
  int layer = 1;
  std::string act_func = "Act_Logistic";
  std::string out_func = "Out_Identity";
  SourceSpot act_func_at, out_func_at;
};

struct Unit {
  std::string type_name;  // empty: untyped
  std::string name;       // empty: unnamed
  float act = 0.0f;          // current activation (the `act` column)
  float initial_act = 0.0f;  // i_act; the reader sets it to the `act` column
  float bias = 0.0f;
  UnitRole role = UnitRole::Hidden;
  std::int16_t x = 0, y = 0, z = 0;  // SNNS stores positions as 16-bit signed
  int subnet = 0;
  std::uint16_t layer = 1;  // 16-bit unsigned in SNNS
  // Resolved functions (from the row, the type, or the defaults).
  std::string act_func;
  std::string out_func;
  // Untyped units: their own site list (memory order). Typed units: empty
  // here, the type's list applies.
  std::vector<std::string> sites;
  std::vector<Link> links;            // direct incoming links, memory order
  std::vector<SiteLinks> site_links;  // incoming links per site, in the unit's site order
  TimeDelay time_delay;
  // Where act_func and out_func were read: the unit's row, its type's or the
  // default section's.
  SourceSpot act_func_at, out_func_at;
};

struct Translation3D {
  int dx = 0, dy = 0, z = 0;
};

struct NetworkFile {
  // nullopt: the net never had a name (written "UNTITLED").
  std::optional<std::string> name;
  std::string learning_function = "Std_Backpropagation";
  std::string update_function = "Topological_Order";
  std::string pruning_function;               // only with PruningFeedForward
  std::string subordinate_learning_function;  // only with PruningFeedForward
  SourceSpot learning_function_at, update_function_at;  // their header lines
  UnitDefaults defaults;
  std::vector<SiteType> site_types;  // memory order
  std::vector<UnitType> unit_types;  // memory order
  std::vector<Unit> units;           // unit i is units[i - 1]
  std::vector<Translation3D> translations;
};

// Parses a whole network file as SNNS 4.3's loader does, including its
// silent stop at an unknown line between sections. Throws snns::FileError
// (SNNS's message, then what exactly is wrong). A file that yields no units
// is refused too ("No Units defined"): SNNS loads it but cannot save it, and
// nothing can be done with such a net.
NetworkFile read_network_file(std::string_view text, const std::string& file_name);

// Where SNNS's save fails because a table row would exceed 250 characters.
// SNNS leaves a truncated file behind; we write nothing, but keep the text
// SNNS would have left (everything before the failing section) for tests.
class NetworkSaveError : public std::runtime_error {
 public:
  NetworkSaveError(const std::string& message, std::string partial_text)
      : std::runtime_error(message), partial_text_(std::move(partial_text)) {}
  const std::string& partial_text() const { return partial_text_; }

 private:
  std::string partial_text_;
};

// The file SNNS writes for the net; `generated_at` is the 24-character ctime
// text (see timestamp.h). Throws NetworkSaveError where SNNS's save fails
// (a row longer than 250 characters) and std::invalid_argument for a net SNNS
// cannot hold (no units, a link to a unit that does not exist).
std::string write_network_file(const NetworkFile& net, const std::string& generated_at);

// The sites of a unit in the unit's own order: an untyped unit's `sites`, or
// for a typed unit its type's sites in the order SNNS gives them to the unit
// (the reverse of the type's memory order, i.e. the type row's file order).
std::vector<std::string> unit_site_order(const NetworkFile& net, const Unit& unit);

// Reverses every list that loading reverses (links, site and type tables,
// site lists), turning memory order into file order and back. Writing after
// this gives a file in the order it was read: not what SNNS does, but a
// layout that load-reverse-save leaves unchanged.
void reverse_list_order(NetworkFile& net);

}  // namespace snns
