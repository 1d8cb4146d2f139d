#pragma once
// SNNS result files (.res), written exactly as SNNS 4.3's saveResult writes
// them (shared/snns/FORMATS.md §3). SNNS has no reader for them.
#include <string>
#include <vector>

namespace snns {

struct ResultBlock {
  int pattern = 1;     // 1-based pattern number as printed in "#p.s"
  int subpattern = 1;  // 1-based
  std::vector<float> input;   // printed only when the file includes inputs
  std::vector<float> target;  // printed only when the file includes teaching output
  std::vector<float> output;  // network outputs, always printed
};

struct ResultFile {
  // Header counts as SNNS prints them (it counts d and si/so units twice;
  // the caller supplies the numbers).
  int input_units = 0;
  int output_units = 0;
  int start_pattern = 1;
  int end_pattern = 1;
  bool include_input = false;
  bool include_target = false;
  // "No. of patterns" in the header; -1 means blocks.size(). SNNS prints the
  // number of blocks it is about to write, so a file cut short after its
  // header (teaching output requested from a set without outputs, §3.6)
  // announces blocks it does not contain.
  int header_block_count = -1;
  std::vector<ResultBlock> blocks;
};

// The text of one create (or one appended part: SNNS writes a full header
// again when appending).
std::string write_result_file(const ResultFile& result, const std::string& generated_at);

}  // namespace snns
