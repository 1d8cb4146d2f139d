#pragma once
// SNNS pattern files (.pat): every version up to V4.2 read with SNNS 4.3's
// grammar, V4.2 written exactly as SNNS 4.3's krui_saveNewPatterns writes it
// (shared/snns/FORMATS.md §1).
#include <string>
#include <string_view>
#include <vector>

namespace snns {

struct Pattern {
  // Actual sizes of the variable dimensions (empty for fixed-size sets).
  std::vector<int> input_dims;
  std::vector<int> output_dims;
  // Values as SNNS holds them: parsed as double, stored as float32.
  // Size: inputs × product(input_dims), likewise for outputs. The last
  // listed dimension varies fastest, the fixed-size values innermost.
  std::vector<float> input;
  std::vector<float> output;
  // Empty when the set has no classes; then it is empty for every pattern.
  std::string class_name;
};

struct PatternSet {
  int input_units = 0;   // C_in, the fixed part
  int output_units = 0;  // C_out; 0 = no outputs
  // Declared maxima of the variable dimensions, as read (k entries). The
  // writer ignores them and recomputes the maxima from the patterns.
  std::vector<int> max_input_dims;
  std::vector<int> max_output_dims;
  std::vector<Pattern> patterns;
  // Class redistribution as read (absolute, truncated), one entry per class:
  // entry i belongs to class_names()[i]. Empty when not given (inactive).
  std::vector<int> class_redistribution;
  std::string remap_function;  // empty = none set; else a known remap function
  std::vector<float> remap_parameters;

  // The distinct class names sorted by byte order (strcmp), which is the
  // order SNNS numbers its classes in. Empty when the set has no classes.
  std::vector<std::string> class_names() const;
};

// Parses a whole pattern file. `file_name` is used in error messages; names
// ending in .gz or .Z are refused (SNNS would decompress them).
// Throws snns::FileError ("file:line: what is wrong (near "text")").
PatternSet read_pattern_file(std::string_view text, const std::string& file_name);

// The file SNNS writes for the set; `generated_at` is the 24-character ctime
// text (see timestamp.h). Throws std::invalid_argument for a set SNNS could
// not save (no patterns) or an inconsistent one (redistribution entries not
// matching the classes).
std::string write_pattern_file(const PatternSet& set, const std::string& generated_at);

// The patterns of all `sets` in order, as one set (imitation learning's data
// aggregation). Throws std::invalid_argument naming the set (`names`, one per
// set) whose unit counts differ from the first's, or that has variable
// dimensions or classes, which an aggregate could not keep apart.
PatternSet concatenate(const std::vector<PatternSet>& sets, const std::vector<std::string>& names);

}  // namespace snns
