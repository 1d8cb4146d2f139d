#pragma once
// The order in which SNNS presents sub-patterns to a learning or test
// function (kr_initSubPatternOrder, kr_getSubPatternByOrder in
// kr_newpattern.c): file order, or shuffled patterns and/or shuffled
// sub-patterns, drawn from the session's generator exactly as SNNS draws
// them, so a shuffled run repeats SNNS's.
//
// What SNNS does, and this class with it:
// * setShuffle alone: every call permutes the pattern order with
//   lrand48() % (n − i) for i = 0 .. n−1, swapping entry i with entry i + draw
//   (n draws). The permutation is applied to the previous call's order, not
//   to file order: SNNS keeps its order array between calls and starts it
//   again from file order only when the pattern set is switched (setPattern,
//   loadPattern) or the range changes.
// * setSubShuffle alone: the sub-patterns of each pattern are permuted the
//   same way when the pattern comes up (n_sub draws), again continuing from
//   the previous pattern's sub-pattern order while the count stays the same.
// * both: no permutation at all; each of the `count` presentations is
//   sub-pattern lrand48() % count, drawn with replacement.
// * with class redistribution and setShuffle, the class chunk lists are
//   reshuffled instead (kr_np_order_chunk_arrays) and the virtual sequence is
//   built from them again.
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
  // functions; it must outlive the order. One session has one order for all
  // its pattern sets, as SNNS has one: a call with another PatternData than
  // the call before starts again from file order, as SNNS's setPattern does.
  PatternOrder(PatternOrderOptions options, Drand48& random) : options_(options), random_(&random) {}

  // One learning or test call of a function that goes through SNNS's order
  // (kr_initSubPatternOrder(0, patterns − 1), then kr_getSubPatternByOrder
  // until the end): the sub-pattern indices of `patterns` in the order they
  // are presented, with every draw that makes.
  const std::vector<int>& next(const PatternData& patterns);

  // Only kr_initSubPatternOrder(first, last) (0-based patterns): what the
  // JE_ functions do, which then ignore the order (ELMAN.md §5.1, §10), and
  // what saveResult does before writing. Draws what that preparation draws
  // (pattern shuffling: last − first + 1; sub-pattern shuffling alone: the
  // sub-patterns of the first pattern in the order; both: none) and leaves
  // the state as SNNS leaves it. Throws std::runtime_error for a bad range.
  void prepare(const PatternData& patterns, int first, int last);

  const PatternOrderOptions& options() const { return options_; }

 private:
  void switch_to(const PatternData& patterns);
  // The patterns of one call, in order (0-based virtual patterns).
  void order_patterns(const PatternData& patterns, int first, int last);
  void order_sub_patterns(int n_sub);
  void shuffle_chunks(const PatternData& patterns);
  void permute(std::vector<int>& v);

  PatternOrderOptions options_;
  Drand48* random_;
  const PatternData* current_ = nullptr;
  std::vector<int> order_;  // what next() returns

  // SNNS's np_pat_train_order and np_sub_pat_train_order with what they were
  // made for; empty = to be started again from file order.
  std::vector<int> patterns_;
  int first_ = 0;
  int last_ = -1;
  std::vector<int> subs_;
  // With class redistribution: each class's chunk list (pat_nums).
  std::vector<std::vector<int>> chunks_;
};

}  // namespace nets
