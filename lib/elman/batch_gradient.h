#pragma once
// The gradient of JE_Rprop/JE_Quickprop, reorganised for speed. Exact
// mode changes not a single rounding: every per-unit sum, every slope sum
// over the patterns and the error sum keep SNNS's order (ELMAN.md §5.4).
//
// Only the hidden units and the contexts need to run pattern by pattern
// (the recurrence): the units of a block side by side in vector lanes, a
// TanH block's tanh at once (exact_tanh.h). On CPUs with AVX-512 and nets
// of recurrence.h's shape (one TanH block of up to 15 units, as BigNet's
// Elman nets), that pass is recurrence.h's register kernel, which leaves a
// record per pattern; elsewhere it is the generic sweep below. When no
// context reads an output unit (Elman nets), the outputs, errors, error
// signals and slope sums are computed afterwards, vectorised across
// patterns or parameters, on a second thread that follows the sweep chunk
// by chunk. Vector lanes are plain IEEE float/double lanes without FMA, so
// the vector width (SSE, AVX2 or AVX-512, chosen at run time) changes no
// rounding.
//
// Fast mode gives bit-identity up: the sums reordered, with fused
// multiply-adds; with the kernel also an approximate tanh, the context
// update folded into the weights, and (outputs Act_IdentityPlusBias, no
// tolerance) the second thread's per-pattern steps as run_backward
// (recurrence.h); without the kernel, the input units' part of the hidden
// sums as one matrix product before the sweep.
#include <Eigen/Dense>
#include <array>
#include <atomic>
#include <cstdint>
#include <thread>
#include <utility>
#include <vector>

#include "lib/elman/network.h"
#include "lib/elman/progress.h"
#include "lib/elman/recurrence.h"
#include "lib/elman/training.h"

namespace elman {

// Columns column .. column+length-1 of a row take sources source,
// source+step, ... (step 1 or -1: SNNS's memory order is often descending).
struct ColumnRun {
  int column, source, length, step;
};

class BatchGradient {
 public:
  // portable: never the AVX-512 recurrence (recurrence.h), for testing the other path.
  explicit BatchGradient(bool fast, bool portable = false) : fast_(fast), portable_(portable) {}
  ~BatchGradient();
  BatchGradient(const BatchGradient&) = delete;
  BatchGradient& operator=(const BatchGradient&) = delete;

  // Whether the net has the shape this engine handles (no context reads an output unit).
  static bool applies(const ElmanNetwork& net);

  // Adds the cycle's slopes to g exactly as the per-pattern loop would,
  // leaves `state` as SNNS leaves it, returns the SSE.
  float run(const ElmanNetwork& net, NetState& state, const PatternData& patterns, bool quickprop, float dmax,
            std::vector<float>& g);

 private:
  void build(const ElmanNetwork& net);
  void split_inputs(const ElmanNetwork& net);
  void load_weights(const ElmanNetwork& net);
  bool same_structure(const ElmanNetwork& net) const;
  bool build_recurrence(const ElmanNetwork& net, const std::vector<int>& input_index);
  void unpack_records(int begin, int end);
  void work();  // the second thread: finishes chunks as the sweep publishes them
  void sweep(const ElmanNetwork& net, NetState& state, const PatternData& patterns, int begin, int end);
  void finish(const ElmanNetwork& net, const PatternData& patterns, bool quickprop, float dmax, int begin, int end);

  // Units sharing one source list (same sources at every link position),
  // computed side by side.
  struct Block {
    std::vector<int> units;
    std::vector<int> sources;  // memory order, shared
    // Weights are copies, refreshed every cycle from their links (*_link:
    // the index into net.weight, or -1 for a zero).
    std::vector<float> w;      // [position][unit in block]
    std::vector<int> w_link;
    std::vector<float> bias;
    int lanes = 0;               // 4, 8, 12 or 16: sums in registers, weights padded to lanes
    std::vector<float> padded;   // [position][lane]
    std::vector<int> padded_link;
    // Fast mode: input sources taken out of `sources`, precomputed for all patterns.
    std::vector<int> static_inputs;
    Eigen::MatrixXf w_static;    // units × static inputs
    std::vector<int> w_static_link;  // its column-major data's links
    Eigen::MatrixXf pre;         // units × patterns
    bool uniform_tanh = false;  // all Act_TanH with Out_Identity: the block's tanh at once
    bool has_output = false;
    bool identity_plus_bias = false;  // all outputs with Act_IdentityPlusBias, Out_Identity
    // Slope blocks: the row length of slope_x_ and of the block's tiles_
    // (the sources, then a constant 1 for the bias, zero-padded to 8).
    int stride = 0;
    std::vector<const float*> delta_rows;  // per unit, into delta_
    // Slope blocks: which columns are input units' outputs (source: the
    // input index), and which other units', (column, unit).
    std::vector<ColumnRun> input_columns;
    std::vector<std::pair<int, int>> unit_columns;
    // Slope blocks: source position j sits in column[j] of the rows, the
    // bias's 1 in bias_column. With the recurrence kernel the rows are the
    // records from lane `window` on, so not in source order.
    std::vector<int> column;
    int bias_column = 0;
    int window = 0;
    // Output blocks that sum from the recurrence's units only: their sums run
    // across patterns, from those units' rows in deriv_ (still activations
    // then), one source row per position; unit_w: [unit][position].
    bool from_rows = false;
    std::vector<const float*> source_rows;
    std::vector<float> unit_w;
    int row_block = -1;      // hidden blocks: the slope block whose rows hold its sources, or -1
    bool hidden_row = false;  // slope blocks: some hidden block sums from these rows
  };
  // Slope block bi's rows: the records' window, or the block's own rows.
  const float* slope_rows(size_t bi) const {
    return use_recurrence_ ? records_.data() + slope_blocks_[bi].window : slope_x_[bi].data();
  }
  int slope_row_stride(const Block& b) const { return use_recurrence_ ? record_stride_ : b.stride; }

  bool fast_, portable_;
  bool built_ = false;
  ElmanNetwork built_for_;  // its structure (weights are not used)
  // The recurrence runs in recurrence.h's kernel when the net has its shape;
  // the second thread then lays the records out for the other steps.
  bool use_recurrence_ = false;
  bool fused_ = false;  // fast mode on AVX-512: the other steps' sums with fused multiply-adds
  Recurrence recurrence_;
  std::vector<int> recurrence_weight_link_;  // recurrence_.weight's links
  // Fast mode: the folded terms behind recurrence_.from_h/from_c, in order:
  // context position, its context lane, which of the context's links, and
  // the source: lane `lane` of the block (from_h) or of the contexts.
  struct FastTerm {
    int position, context, link;
    bool from_h;
    int lane;
  };
  std::vector<FastTerm> fast_terms_;
  std::vector<float> records_;      // record_stride_ per pattern
  int record_stride_ = 0;
  std::vector<float*> activation_rows_;  // the block's deriv_ rows
  std::vector<int> record_lane_;    // unit -> lane of the record holding its output, or -1
  RecurrenceData recurrence_data_;
  std::array<float, kRecurrenceLanes> last_output_{};  // the backward step's outputs of the last pattern
  // Fast mode: the second thread can take run_backward's step from the
  // records (recurrence.h); it does when the cycle has no error tolerance
  // and is not Quickprop's.
  bool backward_capable_ = false, backward_ = false;
  std::vector<int> out_weight_link_, back_weight_link_;  // recurrence_'s backward weights' links
  std::vector<Block> hidden_blocks_;  // in an order that respects dependencies
  std::vector<Block> slope_blocks_;   // hidden and output units, for the slope sums
  std::vector<int> trained_;          // hidden (topological) then outputs
  std::vector<int> trained_index_;    // unit -> index in trained_, or -1
  bool identity_contexts_ = false;
  bool inputs_in_state_ = false;  // some unit reads the inputs from NetState: the sweep sets them each pattern
  // Act_Identity/Out_Identity contexts with one or two links each (an
  // Elman context: its hidden unit and itself).
  struct SmallContext {
    int unit, links;
    int src[2];
    int link[2];
    float w[2];
  };
  std::vector<SmallContext> small_contexts_;
  std::vector<float> in_out_;  // one pattern's input unit outputs
  bool inputs_identity_ = false;  // all inputs Out_Identity: their outputs are the pattern
  // Per hidden unit (net.hidden order): the links from it into the outputs,
  // last output first, and those outputs' delta_ rows.
  struct Back {
    std::vector<float> w;
    std::vector<int> links;
    std::vector<int> outputs;
    std::vector<const float*> rows;
  };
  std::vector<Back> back_;

  int n_ = 0;
  std::vector<float> out_t_;   // [unit][pattern], output units
  std::vector<float> deriv_;   // [unit][pattern], hidden and output units
  std::vector<float> acc_;     // [unit][pattern]
  std::vector<float> delta_;   // [unit][pattern], SNNS's delta (not negated)
  std::vector<unsigned char> skip_;  // [output k][pattern]: inside the tolerance
  std::vector<float> e_;       // [pattern]
  std::vector<float> tiles_;   // slope sums per block, [block][unit][stride]: links, then the bias
  std::vector<float> sums_, finish_sums_, last_output_act_;
  std::vector<std::vector<float>> slope_x_;  // per slope block: [pattern][position] source outputs
  float error_ = 0.0f;

  struct Job {
    const ElmanNetwork* net = nullptr;
    const PatternData* patterns = nullptr;
    bool quickprop = false;
    float dmax = 0.0f;
  };
  // A persistent second thread (starting one per cycle costs more than it
  // saves). Cycle number c hands over through the counters: jobs_ reaches c
  // when job_ is set, swept_ reaches (c << 32) + p when patterns below p are
  // swept, done_ reaches c when the worker has finished them all.
  std::thread worker_;
  Job job_;
  std::uint64_t cycle_ = 0;
  Progress jobs_, swept_, done_;
  std::atomic<bool> stop_{false};
};

}  // namespace elman
