#pragma once
// A cycle's data for the batched engine (gradient.h), sized from its
// plan: the weight copies (refreshed every cycle), the per-pattern rows the
// sweep fills and the steps across patterns read, and the slope sums.
#include <Eigen/Dense>

#include <array>
#include <vector>

#include "lib/nets/je_batch/plan.h"
#include "lib/nets/network.h"

namespace nets::je_batch {

// A block's weights, laid out as its links in the plan.
struct BlockWeights {
  std::vector<float> w;       // [position][unit in block]
  std::vector<float> padded;  // [position][lane]
  std::vector<float> bias;
};

struct HiddenWeights : BlockWeights {
  Eigen::MatrixXf w_static;  // fast mode: units × static inputs
  Eigen::MatrixXf pre;       // its product with the patterns: units × patterns
};

struct SlopeWeights : BlockWeights {
  std::vector<float> unit_w;  // [unit][position], for the sums across patterns
};

struct BatchWeights {
  // Every weight and bias the plan's blocks, contexts and back links read, from the net.
  void load(const BatchPlan& plan, const Network& net);

  std::vector<HiddenWeights> hidden;       // per plan.hidden_blocks
  std::vector<SlopeWeights> slope;         // per plan.slope_blocks
  std::vector<std::array<float, 2>> small_context;  // per plan.small_contexts (0 for a missing link)
  std::vector<std::vector<float>> back;    // per plan.back
};

// What the sweep and the steps across patterns share; rows are [unit][pattern].
struct BatchWorkspace {
  // Sizes everything for n patterns; keeps the slope rows' constant columns
  // (bias 1, zero padding) while n stays the same. One workspace per plan.
  void size_for(const BatchPlan& plan, const Network& net, int n);
  // The slope sums from and back to g (bias u -> g[u], link l -> g[unit_count + l]).
  void load_slopes(const BatchPlan& plan, const Network& net, const std::vector<float>& g);
  void store_slopes(const BatchPlan& plan, const Network& net, std::vector<float>& g) const;

  int n = 0;
  BatchWeights weights;
  std::vector<float> out_t;   // output units
  std::vector<float> deriv;   // hidden and output units
  std::vector<float> acc;
  std::vector<float> delta;   // SNNS's delta (not negated)
  std::vector<unsigned char> skip;  // [output k][pattern]: inside the tolerance
  std::vector<float> e;       // [pattern]
  std::vector<float> tiles;   // slope sums per block, [block][unit][stride]: links, then the bias
  // Per slope block: its rows (pattern p's at rows + p * row_stride), its
  // units' delta rows, and for from_rows blocks their sources' rows.
  std::vector<const float*> slope_rows;
  std::vector<int> row_stride;
  std::vector<std::vector<const float*>> delta_rows;
  std::vector<std::vector<const float*>> source_rows;
  std::vector<std::vector<const float*>> back_rows;  // per plan.back: its outputs' delta rows
  std::vector<std::vector<float>> own_rows;  // the generic sweep's slope rows, [pattern][stride] per block
  std::vector<float> records;                // the kernel's, record_stride per pattern
  std::vector<float> last_output_act;        // per output: its activation of the last pattern
  float error = 0.0f;

 private:
  int rows_n_ = -1;  // the pattern count the slope rows' constant columns are laid out for
};

}  // namespace nets::je_batch
