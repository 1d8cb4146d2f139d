#pragma once
// The per-cycle passes SNNS's feed-forward batch learning functions share
// (learn_f.c: propagateNetBackwardRprop, propagateNetBackwardQuickprop,
// propagateNetBackwardBatch, and the test functions' error sums): for every
// sub-pattern of the call's order a Topological_Order forward pass, then the
// error signals backwards, summed into one slope per trainable parameter.
//
// Rounding as SNNS: every value is a float; the only double step is
// Quickprop's derivative offset (deriv + 0.1, a double constant). Per
// pattern the error e sums (target - out)^2 over the outputs from the last
// to the first, and the cycle's error adds each pattern's e in order.
#include <memory>
#include <vector>

#include "lib/nets/layered.h"
#include "lib/nets/network.h"
#include "lib/nets/pattern_data.h"

namespace nets {

struct FfGradientRule {
  // Outputs with |target - out| <= dmax contribute neither error nor signal
  // (Quickprop's and BackpropBatch's delta max); negative: every output
  // contributes (Rprop has no tolerance).
  float dmax = -1.0f;
  // Quickprop adds SIGMOID_PRIME_OFFSET (0.1, double) to every derivative.
  bool prime_offset = false;
  // The sign of what is summed: Rprop and Quickprop add -delta*x into their
  // slopes (value_c, dE/dw); BackpropBatch and SCG add +delta*x (value_a).
  // Both sums are exact negations of each other, bit for bit, but the sign
  // of an all-zero sum differs, so each keeps SNNS's.
  bool plus = false;
};

// Feed-forward nets only (no context units): throws std::runtime_error
// "<function>: ..." naming `function` for a net with contexts or patterns of
// the wrong size.
void check_feed_forward(const Network& net, const PatternData& patterns, const char* function);

// A feed-forward function's positional parameters padded with 0 to `count`
// (as batchman passes them); throws std::runtime_error for more than `count`.
std::vector<float> ff_parameters(const char* function, const std::vector<float>& params, size_t count);

// One pass over `order` (indices into `patterns`): adds each sub-pattern's
// signals into `slope` (bias u at u, link l at unit_count + l; hidden and
// output units only) and returns the summed error. `acc` is scratch, sized
// by the call. Leaves `state` as the last forward pass set it.
float ff_gradient(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                  const FfGradientRule& rule, float* slope, std::vector<float>& acc);

// The same through layered.h where the net is layered and not `reference`:
// `plan` is made (again) when missing or made for another structure.
float ff_gradient(std::unique_ptr<LayeredNet>& plan, bool reference, const Network& net, NetState& state,
                  const PatternData& patterns, const std::vector<int>& order, const FfGradientRule& rule,
                  float* slope, std::vector<float>& acc);

// The test functions' error (TEST_rprop with dmax < 0; TEST_backprop and
// TEST_backpropMomentum with their tolerance): forward passes only.
float ff_test_error(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                    float dmax);

}  // namespace nets
