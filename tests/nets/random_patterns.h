#pragma once
// Pattern sets drawn from SNNS's drand48 for the engine tests: inputs in
// [-1, 1), targets in [target_low, 1).
#include "lib/nets/random.h"
#include "lib/nets/training.h"

namespace nets_tests {

inline nets::PatternData random_patterns(int count, int inputs, int outputs, long seed, float target_low) {
  nets::Drand48 r(seed);
  nets::PatternData p;
  p.inputs = inputs;
  p.outputs = outputs;
  p.count = count;
  for (int i = 0; i < count * inputs; ++i) p.input.push_back(static_cast<float>(r.drand48() * 2 - 1));
  for (int i = 0; i < count * outputs; ++i)
    p.target.push_back(static_cast<float>(target_low + r.drand48() * (1.0 - target_low)));
  return p;
}

}  // namespace nets_tests
