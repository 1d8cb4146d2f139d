#pragma once
// SNNS's init function JE_Weights (shared/snns/ELMAN.md §9).
#include <vector>

#include "lib/nets/network.h"
#include "lib/nets/random.h"

namespace nets {

// JE_Weights' five positional parameters.
struct JeWeightsOptions {
  float min = 1.0f;            // p1: forward weights and biases from [min, max)
  float max = -1.0f;           // p2 (min > max is accepted: the range is then negative)
  float self_weight = 0.3f;    // p3: self-links of context units
  float context_weight = 1.0f; // p4: all other links into context units
  float context_act = 0.5f;    // p5: initial activation of context units
  // Exactly five values, as SNNS requires; throws std::runtime_error otherwise.
  static JeWeightsOptions from_snns(const std::vector<float>& params);
};

// Draws biases and weights in SNNS's order and sets the contexts' initial and
// current activation (the state's act/out of context units too).
void je_weights(Network& net, NetState& state, const JeWeightsOptions& options, Drand48& random);

}  // namespace nets
