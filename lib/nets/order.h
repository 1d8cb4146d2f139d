#pragma once
// SNNS's update function JE_Order (shared/snns/ELMAN.md §8): one network
// update without context reset or teacher forcing, contexts updated
// synchronously. Used for result files and by closed-loop controllers.
#include <optional>
#include <string>
#include <vector>

#include "formats/result_file.h"
#include "lib/nets/network.h"
#include "lib/nets/pattern_data.h"

namespace nets {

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

struct ResultOptions {
  // Patterns (PatternData::patterns, batchman's PAT), not sub-patterns: the
  // file has a block for every sub-pattern of each.
  int start = 1;  // 1-based first pattern
  int end = 0;    // 1-based last pattern; 0 = the last one
  bool include_input = false;
  bool include_target = false;
};

// What saveResult writes: JE_Order once per sub-pattern of the patterns
// from start to end, continuing from `state` (which it advances). Throws
// std::runtime_error for a bad range.
snns::ResultFile result_file(const Network& net, JeOrderState& state, const PatternData& patterns,
                             const ResultOptions& options);

// The output values of `result`, one TSV row per pattern, each "%.9g" (which
// gives a float back exactly): what elman-test --outputs writes and what an
// exported net is compared with.
std::string outputs_tsv(const snns::ResultFile& result);

}  // namespace nets
