#pragma once
// SNNS's update functions (kernel update_f.c; JE_Order in
// shared/snns/ELMAN.md §8): one network update, as saveResult and updateNet
// run it. Learning and test functions never use them; they run their own
// forward pass.
#include <optional>
#include <string>
#include <vector>

#include "formats/result_file.h"
#include "lib/nets/network.h"
#include "lib/nets/pattern_data.h"
#include "lib/nets/random.h"

namespace nets {

// JE_Order without context reset or teacher forcing, contexts updated
// synchronously. Used for result files and by closed-loop controllers.
struct JeOrderState {
  NetState units;
  std::vector<float> next_context;  // scratch for the synchronous update
};

// Starts from the net file's activations, or with every context unit's
// activation (and output) set to `context_act`.
JeOrderState je_order_start(const Network& net, std::optional<float> context_act = std::nullopt);
// Wraps an existing state (e.g. the one a training run left).
JeOrderState je_order_continue(const Network& net, NetState state);

// One step: `inputs` has net.inputs.size() values, `outputs` receives
// net.outputs.size() values (the output units' out).
void je_order_step(const Network& net, JeOrderState& state, const float* inputs, float* outputs);

// An update function by its SNNS name. In every one an input unit keeps the
// act it was given and only gets out = outfunc(act) when it is visited;
// every other unit visited gets act = actfunc(the outputs as they are at
// that moment), then out = outfunc(act).
struct UpdateFunction {
  enum Kind {
    TopologicalOrder,   // inputs, hidden units (topologically), outputs; no context units allowed
    SerialOrder,        // every unit in unit-number order
    RandomOrder,        // N units drawn with replacement: unit lrand48() % N (N units in the net)
    RandomPermutation,  // the units of a permutation drawn once (see NetUpdate)
    JeOrder,            // ELMAN.md §8
  };
  Kind kind = TopologicalOrder;

  // Throws std::runtime_error for an unknown name, listing the known ones.
  static UpdateFunction from_snns(const std::string& name);
  const char* name() const;
};

std::vector<std::string> update_function_names();

// The update function a tool uses for `net`: `requested` if given, else the
// net file's own (`file_function`), except that nets with context units
// take JE_Order, the only one SNNS can run on them.
UpdateFunction update_function_for(const Network& net, const std::string& file_function,
                                   const std::string& requested);

// An update function with what SNNS keeps for it between updates: the
// Random_Permutation order and JE_Order's scratch.
class NetUpdate {
 public:
  // Throws std::runtime_error where SNNS's update would fail on this net
  // (Topological_Order on a net with context units: SNNS's feed-forward sort
  // finds their loops).
  NetUpdate(const Network& net, UpdateFunction function);

  // One update for one sub-pattern, as saveResult does it: the input units'
  // act is set from `inputs` (net.inputs.size() values), the update function
  // runs on `state`, `outputs` receives the output units' out
  // (net.outputs.size() values). Random_Order and Random_Permutation draw
  // lrand48() from `random`.
  void step(const Network& net, NetState& state, const float* inputs, float* outputs, Drand48& random);

  // SNNS sorted the net since the last update (any trainNet() or testNet(),
  // or a new net): Random_Permutation draws a new permutation at its next
  // update. Without this it keeps the one it drew, as SNNS does.
  void net_sorted() { permutation_.reset(); }

  UpdateFunction function() const { return function_; }
  // Random_Permutation's current order (0-based units), once drawn.
  const std::optional<std::vector<int>>& permutation() const { return permutation_; }

 private:
  UpdateFunction function_;
  std::optional<std::vector<int>> permutation_;
  std::vector<float> next_context_;
};

// SNNS's kr_makeUnitPermutation for a net of `units` units: it shuffles an
// array of the N units and a leading end marker with N+1 swaps of two
// positions drawn with lrand48() % (N+1) each, then writes the end marker at
// the front again. The update runs from position 1 to the marker, so where a
// swap moved the marker inwards only the units before it are updated, and
// the unit swapped to the front is never updated. (Where the marker ends at
// the front, SNNS reads one entry past the N units, which is the end of a
// freshly allocated array; this returns the N units then.)
std::vector<int> snns_unit_permutation(int units, Drand48& random);

struct ResultOptions {
  // Patterns (PatternData::patterns, batchman's PAT), not sub-patterns: the
  // file has a block for every sub-pattern of each.
  int start = 1;  // 1-based first pattern
  int end = 0;    // 1-based last pattern; 0 = the last one
  bool include_input = false;
  bool include_target = false;
};

// What saveResult writes: one update per sub-pattern of the patterns from
// start to end, in file order, continuing from `state` (which it advances).
// Nothing is reset before the first pattern. Throws std::runtime_error for
// a bad range.
snns::ResultFile result_file(const Network& net, NetUpdate& update, NetState& state, const PatternData& patterns,
                             const ResultOptions& options, Drand48& random);
// The same with JE_Order (which draws nothing).
snns::ResultFile result_file(const Network& net, JeOrderState& state, const PatternData& patterns,
                             const ResultOptions& options);

// The output values of `result`, one TSV row per pattern, each "%.9g" (which
// gives a float back exactly): what elman-test --outputs writes and what an
// exported net is compared with.
std::string outputs_tsv(const snns::ResultFile& result);

}  // namespace nets
