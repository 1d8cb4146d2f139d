#pragma once
// One SNNS learning function as a session holds it (batchman's
// setLearnFunc): its parameters, mapped once onto the function's options
// struct, and the learning state it keeps between cycles on the net's links
// and units. Every family (the JE_ functions, Std_Backpropagation and its
// variants, Rprop, Quickprop, SCG) is one implementation of this interface;
// make_learning_function() is the one table of SNNS names.
#include <memory>
#include <string>
#include <vector>

#include "lib/nets/network.h"
#include "lib/nets/pattern_data.h"

namespace nets {

class LearningFunction {
 public:
  virtual ~LearningFunction() = default;
  // SNNS's name, as the saved net's "learning function" line carries it.
  virtual const char* name() const = 0;
  // One trainNet(): one cycle over the sub-patterns in `order` (indices into
  // `patterns`, as PatternOrder::next gave them for this call). Returns the
  // SSE SNNS returns for the cycle. May change the net's weights and biases
  // and, where the function prunes, its links.
  virtual float train_cycle(Network& net, NetState& state, const PatternData& patterns,
                            const std::vector<int>& order) = 0;
  // One testNet() with the function's own test function. Never changes
  // weights or learning state; may change activations (and, as in SNNS, the
  // init flags). Returns SSE.
  virtual float test(const Network& net, NetState& state, const PatternData& patterns,
                     const std::vector<int>& order) = 0;
  // Throws std::runtime_error where SNNS would fail (or crash) training or
  // testing this net on these patterns; called before anything is written.
  virtual void check(const Network& /*net*/, const PatternData& /*patterns*/) const {}
  // initNet() ran: the next cycle initialises the learning state again.
  virtual void network_initialised() = 0;
  // Where SNNS's function has a termination criterion (SCG): true once it
  // has been met; trainNet() after that changes nothing.
  virtual bool converged() const { return false; }
};

// Options shared by every learning function that has them.
struct LearningSetup {
  // JE_Rprop and JE_Quickprop on Elman nets: reordered sums, not
  // bit-identical to SNNS (je_batch/gradient.h).
  bool fast = false;
};

// SNNS's name and positional parameters (a parameter not given is 0, as
// batchman passes it). Throws std::runtime_error naming the function for an
// unknown name or too many parameters.
std::unique_ptr<LearningFunction> make_learning_function(const std::string& name, const std::vector<float>& params,
                                                         const LearningSetup& setup = {});

// The names make_learning_function knows, for --help and refusals.
std::vector<std::string> learning_function_names();

}  // namespace nets
