#pragma once
// Patterns as training and inference read them: a pattern file's fixed-size
// patterns as flat float arrays, in file order.
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/nets/network.h"

namespace nets {

// Fixed-size patterns as flat float arrays, in file order.
struct PatternData {
  int inputs = 0;
  int outputs = 0;
  int count = 0;
  std::vector<float> input;   // count × inputs
  std::vector<float> target;  // count × outputs
  const float* input_of(int p) const { return input.data() + static_cast<size_t>(p) * inputs; }
  const float* target_of(int p) const { return target.data() + static_cast<size_t>(p) * outputs; }

  // Rejects variable-size patterns and values that are not finite numbers.
  // Throws std::runtime_error "NAME: what is wrong".
  static PatternData from_set(const snns::PatternSet& set, const std::string& name);
};

// SNNS's -113/-43 checks: the net's input and output counts must match the
// pattern sizes, and there must be patterns.
void check_fits(const Network& net, const PatternData& patterns, const std::string& name);

}  // namespace nets
