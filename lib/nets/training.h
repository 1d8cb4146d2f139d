#pragma once
// SNNS's JE_ learning and test functions (shared/snns/ELMAN.md §3-§7, §11):
// JE_Rprop, JE_BP, JE_BP_Momentum, JE_Quickprop, one call = one cycle.
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "lib/nets/learning_function.h"
#include "lib/nets/network.h"
#include "lib/nets/pattern_data.h"

namespace nets {

class BatchGradient;
namespace je_batch {
enum class Path : int;  // je_batch/plan.h
}

// batchman's SSE, MSE and SSEPU after trainNet()/testNet().
struct Errors {
  double sse = 0, mse = 0, ssepu = 0;
  static Errors of(float sse, int patterns, int output_units);
};

// Every options struct holds SNNS's positional parameters in their order;
// a parameter not given is 0, as batchman passes it.
struct RpropOptions {
  float delta0 = 0;           // p1: initial update value; 0 = SNNS's 0.001; clamped to delta_max
  float delta_max = 0;        // p2: largest update value; 0 = SNNS's 2.0
  float decay_exponent = 0;   // p3: weight decay 10^-p3 (0 = none); (int)p3 is also a block size
  float teacher_forcing = 0;  // p4: 1 = propagate the real output, 0 = the target
};
struct BpOptions {
  float eta = 0;              // p1: learning rate
  float dmax = 0;             // p2: error tolerance
  float teacher_forcing = 0;  // p3
};
struct MomentumOptions {
  float eta = 0;              // p1: learning rate
  float mu = 0;               // p2: momentum
  float flat_spot = 0;        // p3: added to the derivative
  float dmax = 0;             // p4: error tolerance
  float teacher_forcing = 0;  // p5
};
struct QuickpropOptions {
  float eta = 0;              // p1: learning rate
  float mu = 0;               // p2: maximum growth factor
  float decay = 0;            // p3: weight decay factor (not an exponent)
  float dmax = 0;             // p4: error tolerance
  float teacher_forcing = 0;  // p5
};

struct LearnSpec {
  std::variant<RpropOptions, BpOptions, MomentumOptions, QuickpropOptions> options;

  const char* name() const;
  // The SNNS name and positional parameters (at most as many as the function
  // has). Throws std::runtime_error for an unknown name or too many values.
  static LearnSpec from_snns(const std::string& name, const std::vector<float>& params);
  float teacher_forcing() const;
  // The test function's error tolerance; negative: none (JE_Rprop).
  float test_tolerance() const;
};

// JE_Rprop's p3 quirk (ELMAN.md §5.1): (int)p3 must lie in 0 .. N-1, else
// SNNS overruns an array. Throws std::runtime_error saying so.
void check_rprop_block_size(const RpropOptions& options, int pattern_count);

// Rprop's per-parameter step at the end of a cycle (ELMAN.md §5.5): updates
// slope g (zeroed), step s and update value delta; returns the step.
inline float rprop_step(float value, float& g, float& s, float& delta, float lambda, float delta_max) {
  g = g + lambda * value;
  const float q = s * g;
  if (q < 0.0f) {
    delta = static_cast<float>(static_cast<double>(delta) * 1.2);
    if (delta > delta_max) delta = delta_max;
    s = g < 0.0f ? delta : -delta;
  } else if (q > 0.0f) {
    s = 0.0f;
    delta = static_cast<float>(static_cast<double>(delta) * 0.5);
    if (static_cast<double>(delta) < 1e-6) delta = static_cast<float>(1e-6);
  } else if (g < 0.0f) {
    s = delta;
  } else if (g > 0.0f) {
    s = -delta;
  }  // g == 0 with q == 0: SNNS repeats the previous step
  g = 0.0f;
  return s;
}

// Quickprop's per-parameter update (ELMAN.md §6.3); returns the new value.
float quickprop_step(float value, float& g, float& p, float& s, const QuickpropOptions& options, float shfac);

// One trainer = one SNNS session's JE_ learning function: it keeps the
// learning state between cycles and SNNS's "needs initialisation" flags.
// The JE_ functions present the patterns in file order whatever the order
// given (SNNS prepares a shuffled order for them and ignores it).
class JeTrainer : public LearningFunction {
 public:
  // fast: JE_Rprop and JE_Quickprop on Elman nets use reordered sums
  // (je_batch/gradient.h; not bit-identical to SNNS).
  explicit JeTrainer(LearnSpec spec, bool fast = false);
  JeTrainer(JeTrainer&&) noexcept;
  JeTrainer& operator=(JeTrainer&&) noexcept;
  ~JeTrainer() override;
  // Always the plain per-pattern loop of ELMAN.md (what the batched exact
  // engine must agree with bit for bit); for checking.
  static JeTrainer reference(LearnSpec spec);
  // The batched engine with its executors up to `limit` only (je_batch/plan.h),
  // for checking each of them against reference().
  static JeTrainer limited(LearnSpec spec, bool fast, je_batch::Path limit);

  // One trainNet(): one cycle over all patterns in file order. Returns SSE.
  float train_cycle(Network& net, NetState& state, const PatternData& patterns);
  // One testNet() (ELMAN.md §7). Returns SSE. Clears the init flags as SNNS does.
  float test(const Network& net, NetState& state, const PatternData& patterns);

  const char* name() const override { return spec_.name(); }
  float train_cycle(Network& net, NetState& state, const PatternData& patterns, const std::vector<int>&) override {
    return train_cycle(net, state, patterns);
  }
  float test(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>&) override {
    return test(net, state, patterns);
  }
  void check(const Network& net, const PatternData& patterns) const override;
  // What initNet() does to the flags: the next cycle re-initialises.
  void network_initialised() override { needs_init_ = true; }

  const LearnSpec& spec() const { return spec_; }

 private:
  void prepare(const Network& net, const PatternData& patterns);
  float cycle_rprop(Network& net, NetState& state, const PatternData& patterns, const RpropOptions& o);
  float cycle_bp(Network& net, NetState& state, const PatternData& patterns, const BpOptions& o);
  float cycle_momentum(Network& net, NetState& state, const PatternData& patterns, const MomentumOptions& o);
  float cycle_quickprop(Network& net, NetState& state, const PatternData& patterns, const QuickpropOptions& o);
  float gradient(const Network& net, NetState& state, const PatternData& patterns, bool quickprop,
                 float dmax, float teacher);

  LearnSpec spec_;
  bool fast_;
  bool reference_ = false;
  bool needs_init_ = true;  // SNNS starts with "network initialised" and "function changed" set
  // Per parameter (bias u -> u, link l -> unit_count + l), as SNNS keeps them
  // on its links and units: the slope of this cycle; the parameter's previous
  // change (Rprop's last step, undone on a sign change; Quickprop's previous
  // step; BP_Momentum's previous change); Rprop's update values; Quickprop's
  // previous slope.
  std::vector<float> slope_, previous_change_, update_value_, previous_slope_;
  std::vector<float> acc_, saved_;
  // The gradient of JE_Rprop/JE_Quickprop for Elman nets; it runs a thread of
  // its own, so a JeTrainer is moved, never copied.
  std::unique_ptr<BatchGradient> batch_;
  std::optional<je_batch::Path> limit_;       // for batch_, when limited()
};

// Sections 3 and 4, exposed for the engines and the tests.
void forward(const Network& net, NetState& state, const float* input);
// ELMAN.md §4.2; `saved` is scratch of at least outputs.size() floats.
void update_contexts(const Network& net, NetState& state, const float* target, float teacher, float* saved);

}  // namespace nets
