#pragma once
// SNNS's scaled conjugate gradient (scaled_conj_grad.c LEARN_SCG, Møller
// 1993) for feed-forward nets. One trainNet() is one SCG iteration: it
// evaluates the batch gradient (BackpropBatch's pass over the call's
// sub-patterns) up to three times: at the start (only on the first call
// after an initialisation), at w + sigma*p for the curvature (after a
// successful step), and at the trial point w + alpha*p.
//
// The parameter vector: every unit that is neither an input nor special, in
// unit-number order, its bias, then its incoming links in memory order. The
// scalars are floats as in SNNS; the few double steps (sqrt, the divisions
// by double constants, the comparison test) are marked in scg.cpp.
//
// The cycle's error is the error at the point SCG ends the call on (the
// trial point when the step succeeds, else the old point's error), not the
// error before the step as with the other batch functions.
#include <memory>
#include <vector>

#include "lib/nets/layered.h"
#include "lib/nets/learning_function.h"

namespace nets {

struct ScgOptions {
  float sigma1 = 0;     // p1: sigma_1, the curvature probe's scale; 0 = 1e-4
  float lambda1 = 0;    // p2: lambda_1, the initial scale of the Hessian's regulariser; 0 = 1e-6.
                        //     As given (0 stays 0) it is also testNet()'s error tolerance (TEST_backprop's p2)
  float dmax = 0;       // p3: outputs with |target - out| <= dmax contribute nothing to the gradient (no default)
  float tolerance = 0;  // p4: the stopping tolerance; 0 = 1e-8

  // SNNS's positional parameters p1..p4 (missing ones 0). Throws
  // std::runtime_error for more than 4.
  static ScgOptions from_snns(const std::vector<float>& params);
};

class ScgFunction : public LearningFunction {
 public:
  // Layered nets sum their gradient through layered.h (the same sums bit
  // for bit); reference: always ff_gradient's loop (for tests).
  explicit ScgFunction(const ScgOptions& options, bool reference = false) : options_(options), reference_(reference) {}
  const char* name() const override { return "SCG"; }
  // Once SCG has stopped (converged()), a call changes nothing and returns
  // the last error again; batchman's trainNet() then reports that SSE every
  // cycle.
  float train_cycle(Network& net, NetState& state, const PatternData& patterns,
                    const std::vector<int>& order) override;
  // TEST_SCG = TEST_backprop with tolerance p2 as given. SNNS's kernel clears
  // "network initialised" and "learning function changed" after a test, but
  // TEST_SCG keeps "net modified", which a freshly loaded net has set: a
  // testNet() before the first trainNet() does not stop SCG from starting.
  float test(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order) override;
  void network_initialised() override { init_flags_ = true; }
  // SNNS's stop: three successive steps whose error change is under the
  // tolerance (2|E_old - E| <= tol (|E_old| + |E| + 1e-10)), |r| <= tol, or
  // |p|^2 <= tol^2.
  bool converged() const override { return stopped_ && !net_modified_ && !init_flags_; }

  const ScgOptions& options() const { return options_; }

 private:
  float gradient(Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order);

  ScgOptions options_;
  bool reference_;
  std::unique_ptr<LayeredNet> layered_;
  bool net_modified_ = true;  // as after loadNet; cleared by the first trainNet()
  bool init_flags_ = true;    // "network initialised" or "learning function changed"
  // LEARN_SCG's static state.
  int k_ = 0;
  bool restart_ = false, stopped_ = false, success_ = false;
  int count_under_tolerance_ = 0;
  float delta_ = 0, norm_of_p_2_ = 0, lambda_ = 0, lambda_bar_ = 0, current_error_ = 0, old_error_ = 0,
        norm_of_rk_ = 0;
  // The parameter vector as indices (bias u -> u, link l -> unit_count + l).
  std::vector<int> index_;
  std::vector<float> gradient_, old_gradient_, p_, r_, old_weights_, step_;
  std::vector<float> value_a_, acc_;
};

// make_learning_function's entry for "SCG".
std::unique_ptr<LearningFunction> make_scg(const std::vector<float>& params);

}  // namespace nets
