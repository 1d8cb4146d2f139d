#pragma once
// SNNS's feed-forward Quickprop (learn_f.c LEARN_quickprop,
// propagateNetBackwardQuickprop, MODI_quickprop): slopes summed over the
// call's sub-patterns with SIGMOID_PRIME_OFFSET (0.1) added to every
// derivative, then one quickprop step per parameter (quickprop_step, the
// same arithmetic as JE_Quickprop, ELMAN.md §6.3).
//
// How it differs from JE_Quickprop: the sub-patterns come in the order of
// the call (JE_Quickprop: file order), no contexts or teacher forcing.
// Like JE_Quickprop it has an error tolerance (p4) in training and test.
#include <memory>
#include <vector>

#include "lib/nets/layered.h"
#include "lib/nets/learning_function.h"

namespace nets {

struct FfQuickpropOptions {
  float eta = 0;    // p1: learning rate (no default: 0 is 0)
  float mu = 0;     // p2: maximum growth factor (0 is 0)
  float decay = 0;  // p3: weight decay, a plain factor (not an exponent): the next slope starts at decay * weight
  float dmax = 0;   // p4: outputs with |target - out| <= dmax are skipped, in training and in testNet()

  // SNNS's positional parameters p1..p4 (missing ones 0). Throws
  // std::runtime_error for more than 4.
  static FfQuickpropOptions from_snns(const std::vector<float>& params);
};

class QuickpropFunction : public LearningFunction {
 public:
  // Layered nets sum their slopes through layered.h (the same sums bit for
  // bit); reference: always ff_gradient's loop (for tests).
  explicit QuickpropFunction(const FfQuickpropOptions& options, bool reference = false)
      : options_(options), reference_(reference) {}
  const char* name() const override { return "Quickprop"; }
  float train_cycle(Network& net, NetState& state, const PatternData& patterns,
                    const std::vector<int>& order) override;
  // func_tbl.c pairs Quickprop with TEST_backpropMomentum: the error with
  // the tolerance p4. Clears the init flag as SNNS's kernel does (harmless:
  // the state of a new function is 0 anyway).
  float test(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order) override;
  void network_initialised() override { needs_init_ = true; }

  const FfQuickpropOptions& options() const { return options_; }

 private:
  FfQuickpropOptions options_;
  bool reference_;
  std::unique_ptr<LayeredNet> layered_;
  // initializeQuickprop: on "network initialised" or "learning function
  // changed" (not on a topology change).
  bool needs_init_ = true;
  // Per parameter (bias u -> u, link l -> unit_count + l): slope (value_c),
  // previous slope (value_b), previous step (value_a).
  std::vector<float> slope_, previous_slope_, previous_step_;
  std::vector<float> acc_;
};

// make_learning_function's entry for "Quickprop".
std::unique_ptr<LearningFunction> make_quickprop(const std::vector<float>& params);

}  // namespace nets
