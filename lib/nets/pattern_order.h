#pragma once
// The order in which SNNS presents sub-patterns to a learning or test
// function (kr_initSubPatternOrder): file order, or shuffled patterns and/or
// shuffled sub-patterns, drawn from the session's generator exactly as SNNS
// draws them, so a shuffled run repeats SNNS's.
#include <vector>

#include "lib/nets/pattern_data.h"
#include "lib/nets/random.h"

namespace nets {

struct PatternOrderOptions {
  bool shuffle = false;      // setShuffle(TRUE): patterns in a new random order every call
  bool sub_shuffle = false;  // setSubShuffle(TRUE): sub-patterns of a pattern likewise
};

class PatternOrder {
 public:
  // `random` is the session's generator (setSeed's), shared with the init
  // functions; it must outlive the order.
  PatternOrder(PatternOrderOptions options, Drand48& random) : options_(options), random_(&random) {}
  // What one learning or test call of SNNS prepares: the sub-pattern indices
  // of `patterns` in the order they are presented. Draws from the generator
  // as SNNS does (also where the caller then ignores the order, as the JE_
  // functions do).
  const std::vector<int>& next(const PatternData& patterns);
  const PatternOrderOptions& options() const { return options_; }

 private:
  PatternOrderOptions options_;
  Drand48* random_;
  std::vector<int> order_;
};

}  // namespace nets
