#pragma once
// The gradient of JE_Rprop/JE_Quickprop, reorganised for speed. Exact
// mode changes not a single rounding: every per-unit sum, every slope sum
// over the patterns and the error sum keep SNNS's order (ELMAN.md §5.4).
//
// Only the hidden units and the contexts need to run pattern by pattern
// (the recurrence). When no context reads an output unit (Elman nets), the
// outputs, errors, error signals and slope sums are computed afterwards,
// vectorised across patterns or parameters, on a second thread that
// follows the recurrence chunk by chunk.
//
// The engine's parts: a plan made once from the net's structure
// (plan.h), a workspace sized from it for each cycle
// (workspace.h), and one executor per way of running the recurrence
// (executor.h): the generic sweep over the unit blocks (every CPU),
// recurrence.h's AVX-512 kernel (nets of BigNet's Elman shape: one TanH
// block of up to 15 units), and in fast mode the kernel with its backward
// step. The vector kernels are kernels.h's. This class picks the
// executor for each cycle and runs it on the two threads.
//
// Fast mode gives bit-identity up: the sums reordered, with fused
// multiply-adds; with the kernel also an approximate tanh, the context
// update folded into the weights, and (outputs Act_IdentityPlusBias, no
// tolerance) the per-pattern backward steps as run_backward
// (recurrence.h); without the kernel, the input units' part of the hidden
// sums as one matrix product before the sweep.
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "lib/nets/je_batch/executor.h"
#include "lib/nets/je_batch/plan.h"
#include "lib/nets/je_batch/workspace.h"
#include "lib/nets/network.h"
#include "lib/nets/je_batch/handoff_counter.h"
#include "lib/nets/training.h"

namespace nets {

class BatchGradient {
 public:
  // portable: never the AVX-512 kernel (recurrence.h), for testing the generic path.
  explicit BatchGradient(bool fast, bool portable = false)
      : BatchGradient(fast, portable ? je_batch::Path::Generic : je_batch::Path::Backward) {}
  // limit: the last executor of Generic, Recurrence, Backward this engine may
  // take (each where the net, the CPU and the cycle allow it), for testing them one by one.
  BatchGradient(bool fast, je_batch::Path limit) : fast_(fast), limit_(limit) {}
  ~BatchGradient();
  BatchGradient(const BatchGradient&) = delete;
  BatchGradient& operator=(const BatchGradient&) = delete;

  // Whether the net has the shape this engine handles (no context reads an
  // output unit; Act_Logistic, Act_TanH, Act_Identity, Act_IdentityPlusBias only).
  static bool applies(const Network& net);

  // Adds the cycle's slopes to g exactly as the per-pattern loop would,
  // leaves `state` as SNNS leaves it, returns the SSE.
  float run(const Network& net, NetState& state, const PatternData& patterns, bool quickprop, float dmax,
            std::vector<float>& g);

  // The executor of the last cycle run.
  je_batch::Path last_path() const { return last_path_; }

 private:
  void work();  // the second thread: finishes chunks as the sweep publishes them

  bool fast_;
  je_batch::Path limit_;
  je_batch::Path last_path_ = je_batch::Path::Generic;
  std::unique_ptr<je_batch::BatchPlan> plan_;
  je_batch::BatchWorkspace workspace_;
  std::unique_ptr<je_batch::Executor> executors_[3];  // by Path, made when first needed

  // A persistent second thread (starting one per cycle costs more than it
  // saves). Cycle number c hands over through the counters: jobs_ reaches c
  // when job_ is set, swept_ reaches (c << 32) + p when patterns below p are
  // swept, done_ reaches c when the worker has finished them all.
  struct Job {
    je_batch::Executor* executor = nullptr;
    const je_batch::Cycle* cycle = nullptr;
  };
  std::thread worker_;
  Job job_;
  std::uint64_t cycle_ = 0;
  HandoffCounter jobs_, swept_, done_;
  std::atomic<bool> stop_{false};
};

}  // namespace nets
