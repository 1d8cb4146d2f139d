#pragma once
// SNNS's feed-forward Rprop (learn_f.c LEARN_rprop, MODI_rprop, TEST_rprop):
// batch Rprop without weight backtracking, one trainNet() = one cycle over
// the call's sub-pattern order, the update after the cycle.
//
// How it differs from JE_Rprop (ELMAN.md §5): the sub-patterns come in the
// order of the call (shuffled where shuffling is on; JE_Rprop always uses
// file order), there is no context reset or teacher forcing and no block
// size quirk, the error signal goes to every output (no tolerance, as in
// JE_Rprop). The per-parameter step (rprop_step) is the same arithmetic.
#include <memory>
#include <vector>

#include "lib/nets/layered.h"
#include "lib/nets/learning_function.h"

namespace nets {

struct FfRpropOptions {
  float delta0 = 0;          // p1: initial update value; 0 = 0.001; clamped to delta_max; used only when initialising
  float delta_max = 0;       // p2: largest update value; 0 = 2.0
  float decay_exponent = 0;  // p3: weight decay 10^-p3 (float), added to every slope; 0 = none

  // SNNS's positional parameters p1..p3 (missing ones 0). Throws
  // std::runtime_error for more than 3.
  static FfRpropOptions from_snns(const std::vector<float>& params);
};

class RpropFunction : public LearningFunction {
 public:
  // Layered nets sum their slopes through layered.h and the steps go 16
  // parameters at a time (rprop_steps), the same values bit for bit;
  // reference: always ff_gradient's loop and the scalar step (for tests).
  explicit RpropFunction(const FfRpropOptions& options, bool reference = false)
      : options_(options), reference_(reference) {}
  const char* name() const override { return "Rprop"; }
  float train_cycle(Network& net, NetState& state, const PatternData& patterns,
                    const std::vector<int>& order) override;
  // TEST_rprop: the summed error of every output, no tolerance. Clears the
  // init flag as SNNS's kernel does after any test call, and TEST_rprop's
  // topology check clears "net modified": a testNet() before the first
  // trainNet() keeps every update value at 0, and the net never learns.
  float test(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order) override;
  void network_initialised() override { needs_init_ = true; }

  const FfRpropOptions& options() const { return options_; }

 private:
  FfRpropOptions options_;
  bool reference_;
  std::unique_ptr<LayeredNet> layered_;
  // initializeRprop runs when "net modified", "network initialised" or
  // "learning function changed" is set: all true for a new function.
  bool needs_init_ = true;
  // Per parameter (bias u -> u, link l -> unit_count + l), as SNNS keeps
  // them on units and links, created 0: slope (value_c), last step
  // (value_b), update value (value_a).
  std::vector<float> slope_, step_, update_;
  std::vector<float> acc_;
};

// training.h's rprop_step on n parameters side by side (value[i], slope
// g[i], step s[i], update value delta[i]), bit for bit the same, 16 at a
// time; each value moves by its step unless `fixed`. portable: never the
// AVX-512 build (for testing the other one).
void rprop_steps(float* value, float* g, float* s, float* delta, int n, float lambda, float delta_max, bool fixed,
                 bool portable = false);

// make_learning_function's entry for "Rprop".
std::unique_ptr<LearningFunction> make_rprop(const std::vector<float>& params);

}  // namespace nets
