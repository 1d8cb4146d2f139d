#include "formats/result_file.h"

#include "formats/number_text.h"

namespace snns {
namespace {

void append_line(std::string& out, const char* label, int value) {
  out += label;
  out += std::to_string(value);
  out += '\n';
}

// Input and teaching-output values: up to 10 per line, no trailing space,
// a line break after the last (also when there are none).
void append_pattern_values(std::string& out, const std::vector<float>& values) {
  for (size_t j = 1; j <= values.size(); ++j) {
    out += result_text(values[j - 1]);
    if (j < values.size()) out += j % 10 == 0 ? '\n' : ' ';
  }
  out += '\n';
}

// Network outputs: a space or (after every 10th) a line break after each
// value, then one more line break.
void append_output_values(std::string& out, const std::vector<float>& values) {
  for (size_t j = 1; j <= values.size(); ++j) {
    out += result_text(values[j - 1]);
    out += j % 10 == 0 ? '\n' : ' ';
  }
  out += '\n';
}

}  // namespace

std::string write_result_file(const ResultFile& result, const std::string& generated_at) {
  std::string out = "SNNS result file V1.4-3D\n";
  out += "generated at " + generated_at + "\n\n";
  append_line(out, "No. of patterns     : ",
              result.header_block_count >= 0 ? result.header_block_count
                                             : static_cast<int>(result.blocks.size()));
  append_line(out, "No. of input units  : ", result.input_units);
  append_line(out, "No. of output units : ", result.output_units);
  append_line(out, "startpattern        : ", result.start_pattern);
  append_line(out, "endpattern          : ", result.end_pattern);
  if (result.include_input) out += "input patterns included\n";
  if (result.include_target) out += "teaching output included\n";
  for (const ResultBlock& block : result.blocks) {
    out += "#" + std::to_string(block.pattern) + "." + std::to_string(block.subpattern) + "\n";
    if (result.include_input) append_pattern_values(out, block.input);
    if (result.include_target) append_pattern_values(out, block.target);
    append_output_values(out, block.output);
  }
  return out;
}

}  // namespace snns
