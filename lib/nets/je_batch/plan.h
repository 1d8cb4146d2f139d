#pragma once
// The batched engine's plan (gradient.h): everything that follows from
// the net's structure alone, built once and then only read: the unit
// blocks, which link each weight copy comes from, the slope rows' layout,
// the recurrence kernel's record layout, and which executor runs the
// hidden/context recurrence. Weights are not part of it (workspace.h
// copies them every cycle).
#include <utility>
#include <vector>

#include "lib/nets/network.h"
#include "lib/nets/je_batch/recurrence.h"

namespace nets::je_batch {

// Columns column .. column+length-1 of a row take sources source,
// source+step, ... (step 1 or -1: SNNS's memory order is often descending).
struct ColumnRun {
  int column, source, length, step;
};

// Units sharing one source list (same sources at every link position),
// computed side by side. *_link: an index into net.weight, or -1 for a zero.
struct BlockShape {
  std::vector<int> units;
  std::vector<int> sources;  // memory order, shared
  std::vector<int> w_link;   // [position][unit in block]
  int lanes = 0;             // 4, 8, 12 or 16: sums in registers, weights padded to lanes; else 0
  std::vector<int> padded_link;  // [position][lane]
  bool uniform_tanh = false;     // all Act_TanH with Out_Identity: the block's tanh at once
};

// A block of hidden units in the generic sweep, in an order that respects dependencies.
struct HiddenBlock : BlockShape {
  // Fast mode: input sources taken out of `sources`, one matrix product for all patterns.
  std::vector<int> static_inputs;
  std::vector<int> w_static_link;  // units × static inputs, column-major
  int row_block = -1;  // the slope block whose rows hold its sources (sums from them), or -1
};

// A block of trained units (hidden, then outputs) for the outputs' sums and the slope sums.
struct SlopeBlock : BlockShape {
  bool has_output = false;
  bool identity_plus_bias = false;  // all outputs with Act_IdentityPlusBias, Out_Identity
  // Its slope rows: source position j in column[j], the bias's 1 in
  // bias_column; slope sums over `stride` columns (a multiple of 8). The
  // generic sweep lays them out in the block's own rows, in source order;
  // with the recurrence kernel they are the records from lane `window` on.
  std::vector<int> column;
  int bias_column = 0;
  int stride = 0;
  int window = 0;
  // Generic sweep: which columns are input units' outputs (source: the
  // input index), and which other units', (column, unit).
  std::vector<ColumnRun> input_columns;
  std::vector<std::pair<int, int>> unit_columns;
  bool hidden_row = false;  // some hidden block sums from these rows: the sweep fills them early
  // Recurrence kernel: an output block summing from the block's units only,
  // across patterns from their rows (one source row per position).
  bool from_rows = false;
};

// An Act_Identity/Out_Identity context with one or two links (an Elman
// context: its hidden unit and itself).
struct SmallContext {
  int unit, links;
  int src[2];
  int link[2];  // -1: none
};

// One hidden unit's links into the outputs, last output first, and those outputs.
struct BackLinks {
  std::vector<int> links;
  std::vector<int> outputs;
};

enum class Path : int {
  Generic,     // the sweep pattern by pattern over the unit blocks (every CPU)
  Recurrence,  // recurrence.h's AVX-512 kernel, then the steps across patterns
  Backward,    // fast mode: the kernel, then its per-pattern backward step, then the slope sums
};

// recurrence.h's kernel for this net (when Path::Recurrence applies).
struct KernelLayout {
  Recurrence shape;  // everything but the weights
  std::vector<int> weight_link;  // shape.weight's links
  // Fast mode: the folded terms behind shape.from_h/from_c, in order:
  // context position, its context lane, which of the context's links, and
  // the source: lane `lane` of the block (from_h) or of the contexts.
  struct FastTerm {
    int position, context, link;
    bool from_h;
    int lane;
  };
  std::vector<FastTerm> fast_terms;
  std::vector<int> record_lane;  // unit -> lane of the record holding its output, or -1
  // Path::Backward's weights: output block's [lane][output] and [output][lane].
  bool backward_capable = false;
  std::vector<int> out_weight_link, back_weight_link;
};

struct BatchPlan {
  // portable: never the AVX-512 kernel, for testing the generic path.
  BatchPlan(const Network& net, bool fast, bool portable);

  // Whether net has the structure the plan was made for (units, kinds, functions, links).
  bool fits(const Network& net) const;
  // The executor of a cycle: the kernel's backward step needs fast mode, no
  // error tolerance and no Quickprop.
  Path path(bool quickprop, float dmax) const {
    if (!recurrence) return Path::Generic;
    return kernel.backward_capable && !quickprop && dmax < 0.0f ? Path::Backward : Path::Recurrence;
  }

  Network structure;  // a copy of the net (its weights are not used)
  bool fast;
  std::vector<HiddenBlock> hidden_blocks;
  std::vector<SlopeBlock> slope_blocks;
  std::vector<int> trained;        // hidden (topological) then outputs
  std::vector<int> trained_index;  // unit -> index in trained, or -1
  bool identity_contexts = false;  // all contexts Act_Identity/Out_Identity
  std::vector<SmallContext> small_contexts;  // all contexts, when every one is small; else empty
  bool inputs_identity = false;  // all inputs Out_Identity: their outputs are the pattern
  bool inputs_in_state = false;  // some unit reads the inputs from NetState: the sweep sets them each pattern
  std::vector<BackLinks> back;   // per hidden unit (net.hidden order)
  bool recurrence = false;       // the kernel runs the recurrence (Path::Recurrence or Path::Backward)
  KernelLayout kernel;
  size_t sweep_width = 16, finish_width = 16;  // the register kernels write up to this many lanes
};

}  // namespace nets::je_batch
