#pragma once
// The fast gradient for the batch JE_ functions (JE_Rprop, JE_Quickprop):
// the same model, but sums in any order and float activation
// approximations, batched over patterns with Eigen. Only the recurrence
// (units that read contexts, contexts themselves) runs pattern by pattern;
// everything that depends on the pattern alone, the outputs of Elman nets,
// and the whole backward pass (which does not propagate through time,
// ELMAN.md §5.4) are matrix products. Not bit-identical to SNNS.
#include <Eigen/Dense>
#include <vector>

#include "lib/elman/network.h"
#include "lib/elman/training.h"

namespace elman {

class FastGradient {
 public:
  // Adds the cycle's slopes to g (bias u -> u, link l -> unit_count + l),
  // leaves `state` as the sweep left it, returns the SSE.
  float run(const ElmanNetwork& net, NetState& state, const PatternData& patterns, bool quickprop, float dmax,
            float teacher, std::vector<float>& g);

 private:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
  // Kept between cycles so that the large buffers are not allocated again.
  std::vector<Matrix> pre_;
  Matrix out_, act_, acc_, src_, sum_, rows_, diff_, delta_, gw_;
};

}  // namespace elman
