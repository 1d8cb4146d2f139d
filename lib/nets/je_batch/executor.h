#pragma once
// The batched engine's executors (gradient.h): one per way of running
// a cycle's hidden/context recurrence, all behind one interface, each built
// from a plan (plan.h) and working in a workspace sized from it
// (workspace.h). A cycle is begin, then sweep chunk after chunk in
// pattern order on one thread while finish follows chunk by chunk on
// another (finish(b, e) only after sweep(.., e) has returned), then end.
// A new way of running the recurrence is a new executor and a new Path.
#include <memory>

#include "lib/nets/je_batch/plan.h"
#include "lib/nets/je_batch/workspace.h"
#include "lib/nets/network.h"
#include "lib/nets/training.h"

namespace nets::je_batch {

struct Cycle {
  const Network& net;
  const PatternData& patterns;
  bool quickprop;
  float dmax;
};

class Executor {
 public:
  virtual ~Executor() = default;
  // The workspace is sized and its weights loaded, state's contexts reset.
  virtual void begin(const Cycle& c, BatchWorkspace& w, NetState& state) = 0;
  // The recurrence, pattern after pattern, for patterns begin..end.
  virtual void sweep(const Cycle& c, BatchWorkspace& w, NetState& state, int begin, int end) = 0;
  // Outputs, errors, error signals and slope sums of swept patterns begin..end; adds their SSE to w.error.
  virtual void finish(const Cycle& c, BatchWorkspace& w, int begin, int end) = 0;
  // Leaves state as the per-pattern loop leaves it.
  virtual void end(const Cycle& c, BatchWorkspace& w, NetState& state) = 0;
};

// The plan must outlive the executor; Path::Recurrence and Path::Backward need plan.recurrence.
std::unique_ptr<Executor> make_executor(const BatchPlan& plan, Path path);

std::unique_ptr<Executor> make_generic_executor(const BatchPlan& plan);
std::unique_ptr<Executor> make_recurrence_executor(const BatchPlan& plan);
std::unique_ptr<Executor> make_backward_executor(const BatchPlan& plan);

}  // namespace nets::je_batch
