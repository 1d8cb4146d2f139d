#pragma once
// SNNS's backpropagation family for feed-forward nets (kernel learn_f.c):
// Std_Backpropagation, BackpropMomentum, BackpropWeightDecay (with its link
// pruning), BackpropBatch and BackpropChunk, each with the test function
// SNNS's function table pairs with it. One train_cycle is one trainNet():
// every sub-pattern of `order` once, forward in topological order, then the
// backward pass with SNNS's float arithmetic in SNNS's order (see
// backprop.cpp for each rounding step).
#include <memory>
#include <vector>

#include "lib/nets/layered.h"
#include "lib/nets/learning_function.h"

namespace nets {

// Each struct maps SNNS's positional parameters once, in their order; a
// parameter not given is 0, as batchman passes it.
struct BackpropOptions {  // Std_Backpropagation, BackpropBatch
  float eta = 0;   // p1: learning rate
  float dmax = 0;  // p2: an output within dmax of its target counts as no error (train and test)
};
struct BackpropMomentumOptions {
  float eta = 0;        // p1: learning rate
  float mu = 0;         // p2: momentum: the share of the previous change added to this one
  float flat_spot = 0;  // p3: added to every derivative (flat spot elimination)
  float dmax = 0;       // p4: as BackpropOptions::dmax
};
struct BackpropWeightDecayOptions {
  float eta = 0;         // p1: learning rate
  float decay = 0;       // p2: every step also subtracts decay * value from each weight and bias
  float min_weight = 0;  // p3: a link whose |weight| falls below it after a step is removed (0: none)
  float dmax = 0;        // p4: as BackpropOptions::dmax
};
struct BackpropChunkOptions {
  float eta = 0;    // p1: learning rate (divided by the sub-patterns of the chunk)
  float dmax = 0;   // p2: as BackpropOptions::dmax
  float chunk = 0;  // p3: sub-patterns per weight update, truncated to int; below 1 updates after each
};

// Online backpropagation: weights change after every sub-pattern.
// Layered nets take layered.h's fast path (the same values bit for bit);
// reference: always the plain per-pattern loop (for tests).
class Backprop : public LearningFunction {
 public:
  explicit Backprop(BackpropOptions options, bool reference = false) : options_(options), reference_(reference) {}
  const char* name() const override { return "Std_Backpropagation"; }
  float train_cycle(Network& net, NetState& state, const PatternData& patterns,
                    const std::vector<int>& order) override;
  float test(const Network& net, NetState& state, const PatternData& patterns,
             const std::vector<int>& order) override;
  void network_initialised() override {}

 private:
  BackpropOptions options_;
  bool reference_;
  std::vector<float> error_;  // per unit: the error summed from its successors (SNNS's Aux)
  std::unique_ptr<LayeredNet> layered_;
};

// Fast path and reference as Backprop.
class BackpropMomentum : public LearningFunction {
 public:
  explicit BackpropMomentum(BackpropMomentumOptions options, bool reference = false)
      : options_(options), reference_(reference) {}
  const char* name() const override { return "BackpropMomentum"; }
  float train_cycle(Network& net, NetState& state, const PatternData& patterns,
                    const std::vector<int>& order) override;
  float test(const Network& net, NetState& state, const PatternData& patterns,
             const std::vector<int>& order) override;
  // The previous changes are zeroed at the next call (SNNS's flags also
  // start set, and a learn or test call clears them).
  void network_initialised() override { needs_init_ = true; }

 private:
  BackpropMomentumOptions options_;
  bool reference_;
  bool needs_init_ = true;
  // Per parameter (bias u -> u, link l -> unit_count + l): its previous change.
  std::vector<float> previous_change_;
  std::vector<float> error_;
  std::unique_ptr<LayeredNet> layered_;
};

class BackpropWeightDecay : public LearningFunction {
 public:
  explicit BackpropWeightDecay(BackpropWeightDecayOptions options) : options_(options) {}
  const char* name() const override { return "BackpropWeightDecay"; }
  // Also removes pruned links, then (as SNNS's pr_checkDeadUnits after every
  // call) hidden units left without incoming or outgoing links, and marks
  // input units without outgoing and output units without incoming links
  // special (si/so); every other unit's special mark is cleared.
  float train_cycle(Network& net, NetState& state, const PatternData& patterns,
                    const std::vector<int>& order) override;
  float test(const Network& net, NetState& state, const PatternData& patterns,
             const std::vector<int>& order) override;
  void network_initialised() override {}

 private:
  BackpropWeightDecayOptions options_;
  std::vector<float> error_;
};

// Batch backpropagation: slopes summed over a chunk of sub-patterns, then one
// step of eta / (the chunk's sub-patterns) on every non-special unit.
class ChunkedBackprop : public LearningFunction {
 public:
  const char* name() const override { return name_; }
  float train_cycle(Network& net, NetState& state, const PatternData& patterns,
                    const std::vector<int>& order) override;
  float test(const Network& net, NetState& state, const PatternData& patterns,
             const std::vector<int>& order) override;
  void network_initialised() override {}

 protected:
  // chunk: sub-patterns per step; 0: one step at the end of the cycle.
  // chunk 0 on layered nets: the slopes through layered.h (the same sums bit
  // for bit) unless `reference`.
  ChunkedBackprop(const char* name, float eta, float dmax, int chunk, bool reference = false)
      : name_(name), eta_(eta), dmax_(dmax), chunk_(chunk), reference_(reference) {}

 private:
  void step(Network& net, int summed);
  const char* name_;
  float eta_, dmax_;
  int chunk_;
  bool reference_;
  std::unique_ptr<LayeredNet> layered_;
  std::vector<float> slope_;  // per parameter (bias u -> u, link l -> unit_count + l)
  std::vector<float> error_;
};

class BackpropBatch : public ChunkedBackprop {
 public:
  explicit BackpropBatch(BackpropOptions options, bool reference = false)
      : ChunkedBackprop("BackpropBatch", options.eta, options.dmax, 0, reference) {}
};

class BackpropChunk : public ChunkedBackprop {
 public:
  explicit BackpropChunk(BackpropChunkOptions options)
      : ChunkedBackprop("BackpropChunk", options.eta, options.dmax, chunk_size(options.chunk)) {}
  // SNNS's (int) p3 as x86 converts it (out of range or NaN: INT_MIN); a
  // size below 1 updates after every sub-pattern.
  static int chunk_size(float p3);
};

// The layered plan for `net` in `plan`, made again when the net's structure
// changed; nullptr where the net is not layered (or `reference`).
LayeredNet* layered_plan(std::unique_ptr<LayeredNet>& plan, const Network& net, bool reference);

// SNNS's testNetBackward2 after a forward pass per sub-pattern: the summed
// squared output differences beyond dmax, outputs in reverse order.
float backprop_test_error(const Network& net, NetState& state, const PatternData& patterns,
                          const std::vector<int>& order, float dmax);

// The factories for make_learning_function's table; each takes SNNS's
// positional parameters and throws std::runtime_error naming the function
// for more than it has.
std::unique_ptr<LearningFunction> make_backprop(const std::vector<float>& params);                // Std_Backpropagation
std::unique_ptr<LearningFunction> make_backprop_momentum(const std::vector<float>& params);       // BackpropMomentum
std::unique_ptr<LearningFunction> make_backprop_weight_decay(const std::vector<float>& params);   // BackpropWeightDecay
std::unique_ptr<LearningFunction> make_backprop_batch(const std::vector<float>& params);          // BackpropBatch
std::unique_ptr<LearningFunction> make_backprop_chunk(const std::vector<float>& params);          // BackpropChunk

}  // namespace nets
