#pragma once
// SNNS pattern files (.pat), V3.2 and V4.2 read, V4.2 written exactly as
// SNNS 4.3's krui_saveNewPatterns writes it (shared/snns/FORMATS.md §1).
#include <string>
#include <string_view>
#include <vector>

namespace snns {

struct Pattern {
  // Actual sizes of the variable dimensions (empty for fixed-size sets).
  std::vector<int> input_dims;
  std::vector<int> output_dims;
  // Values as SNNS holds them: parsed as double, stored as float32.
  // Size: inputs × product(input_dims), likewise for outputs.
  std::vector<float> input;
  std::vector<float> output;
  std::string class_name;  // empty when the set has no classes
};

struct PatternSet {
  int input_units = 0;   // C_in, the fixed part
  int output_units = 0;  // C_out; 0 = no outputs
  // Declared maxima of the variable dimensions, as read (k entries).
  std::vector<int> max_input_dims;
  std::vector<int> max_output_dims;
  std::vector<Pattern> patterns;
  // Class redistribution as read (absolute, truncated), one entry per class in
  // byte order of the class names; empty when not given.
  std::vector<int> class_redistribution;
  std::string remap_function;  // empty = none set
  std::vector<float> remap_parameters;
};

// Parses a whole pattern file. `file_name` is used in error messages.
// Throws snns::FileError ("file:line: what is wrong (near "text")").
PatternSet read_pattern_file(std::string_view text, const std::string& file_name);

// The file SNNS writes for the set; `generated_at` is the 24-character ctime
// text (see timestamp.h).
std::string write_pattern_file(const PatternSet& set, const std::string& generated_at);

}  // namespace snns
