#pragma once
// Patterns as training and inference read them: every sub-pattern SNNS cuts
// from a pattern file, as flat float arrays, in the order SNNS numbers them
// (kr_TotalNoOfSubPatPairs, kr_getSubPatternByNo in kr_newpattern.c).
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/nets/network.h"

namespace nets {

// How one variable dimension is cut into windows: batchman's
// setSubPattern(in_size, in_step, out_size, out_step, ...) takes these four
// per dimension. A window of `size` positions starts at 0, step, 2·step, ...
// while it fits into the pattern.
struct SubPatternDimension {
  int input_size = 1;
  int input_step = 1;
  int output_size = 1;
  int output_step = 1;
};

// The sub-pattern scheme (krui_DefTrainSubPat): one entry per variable
// dimension of the pattern set.
//
// Empty (the default): fixed-size sets give one sub-pattern per pattern, as in
// SNNS. For variable-size sets batchman passes all zeros, on which SNNS's
// kernel divides by zero; the default here is instead the pairing the
// variable-size corpus sets are made for and the one SNNS's result file
// golden/res/watch__watch.res shows: every output position is one window
// (size 1, step 1) and the input window, shifted by one, is as much larger as
// the first pattern's input is larger than its output
// (in_size = in_dim − out_dim + 1), so each input window meets one output
// position. For watch.pat ([223 171] → [221 169]) that is
// setSubPattern(3, 1, 1, 1, 3, 1, 1, 1). Sets whose output has no variable
// dimensions have no such default and need a scheme.
struct SubPatternOptions {
  std::vector<SubPatternDimension> dimensions;

  // setSubPattern's positional arguments: groups of four per dimension.
  // Throws std::runtime_error for a count that is not 4 or 8.
  static SubPatternOptions from_snns(const std::vector<int>& args);
};

// A class of a pattern set with classes, for class redistribution.
struct PatternClass {
  std::string name;
  int chunk_amount = 0;      // patterns of this class per chunk (the redistribution entry)
  std::vector<int> members;  // 0-based physical pattern numbers, in file order
};

struct PatternData {
  int inputs = 0;   // values of one input sub-pattern
  int outputs = 0;  // values of one output sub-pattern
  int count = 0;    // sub-patterns in all (SNNS's krui_getTotalNoOfSubPatterns)
  std::vector<float> input;   // count × inputs
  std::vector<float> target;  // count × outputs
  const float* input_of(int p) const { return input.data() + static_cast<size_t>(p) * inputs; }
  const float* target_of(int p) const { return target.data() + static_cast<size_t>(p) * outputs; }

  // SNNS's patterns: the file's patterns, or with class redistribution active
  // the "virtual" sequence of chunks (FORMATS.md §1.5), in which a pattern can
  // occur more than once or not at all. `patterns` is batchman's PAT.
  int patterns = 0;
  // Sub-patterns of pattern v (0-based): pattern_begin[v] .. pattern_begin[v+1]−1.
  std::vector<int> pattern_begin;  // patterns + 1 entries
  // Per sub-pattern: the 1-based file pattern number and sub-pattern number,
  // what a result file prints as "#p.s".
  std::vector<int> pattern_no;
  std::vector<int> sub_no;

  // The same, also for data made by hand with only inputs, outputs, count and
  // the values set: that reads as `count` patterns of one sub-pattern each.
  int pattern_count() const { return pattern_begin.empty() ? count : patterns; }
  int first_sub_pattern(int v) const { return pattern_begin.empty() ? v : pattern_begin[v]; }  // v ≤ pattern_count()
  int pattern_number(int i) const { return pattern_no.empty() ? i + 1 : pattern_no[i]; }
  int sub_pattern_number(int i) const { return sub_no.empty() ? 1 : sub_no[i]; }

  // Class redistribution (the file's "Class redistribution" line; without it
  // SNNS keeps the file's order and count, and classes change nothing).
  bool redistribution = false;
  std::vector<PatternClass> classes;  // sorted by name (strcmp), as SNNS numbers them
  int global_chunks = 0;              // chunks per epoch
  // Per file pattern: its first pattern in the virtual sequence, −1 if none.
  std::vector<int> first_virtual;

  // Cuts `set` into sub-patterns with `options`. Rejects values that are not
  // finite numbers, an impossible scheme (wrong number of dimensions, a size
  // or step below 1, a window larger than a pattern) and remap functions
  // (they change the teaching output; not reproduced). Throws
  // std::runtime_error "NAME: what is wrong".
  static PatternData from_set(const snns::PatternSet& set, const std::string& name,
                              const SubPatternOptions& options = {});
};

// Class redistribution's walk through one epoch (kr_np_fill_virtual_to_void_mapping,
// kr_np_order_chunked_pat_entries): the class of each pattern of the virtual
// sequence, in order. Each of the `global_chunks` chunks takes chunk_amount
// patterns of every class, interleaved by each class's share of the chunk;
// the n-th time a class comes up it takes entry n of its chunk list.
std::vector<int> chunk_walk(const std::vector<PatternClass>& classes, int global_chunks);

// SNNS's -113/-43 checks: the net's input and output counts must match the
// sub-pattern sizes, and there must be patterns.
void check_fits(const Network& net, const PatternData& patterns, const std::string& name);

}  // namespace nets
