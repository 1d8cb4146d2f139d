#pragma once
// The steps across patterns that the generic and the recurrence executors
// share (executor.h), for swept patterns begin..end: the outputs from
// the slope rows, the errors and error signals, the back-propagation into
// the hidden units, the slope sums, the SSE. Each sum keeps SNNS's order.
#include "lib/nets/je_batch/executor.h"
#include "lib/nets/je_batch/kernels.h"

namespace nets::je_batch {

// finish_sums: scratch of plan.finish_width floats. Adds the SSE to w.error.
void across_patterns(const BatchPlan& plan, const Kernels& kernels, const Cycle& c, BatchWorkspace& w,
                     float* finish_sums, int begin, int end);

// What the per-pattern loop leaves in the output units: the last pattern's.
void leave_outputs(const Cycle& c, const BatchWorkspace& w, NetState& state);

}  // namespace nets::je_batch
