#include "lib/nets/training_session.h"

#include <limits>
#include <stdexcept>

#include "formats/number_text.h"

namespace nets {
namespace {

std::string g9(double v) { return snns::printf_text("%.9g", v); }

std::string log_cells(const Errors& e) { return g9(e.sse) + "\t" + g9(e.mse) + "\t" + g9(e.ssepu); }

}  // namespace

TrainingOutcome run_training(LearningFunction& function, Network net, NetState state, const PatternData& train,
                             const TrainingSessionOptions& options, PatternOrder& order, SessionObserver& observer) {
  if (options.cycles < 0) throw std::invalid_argument("the number of cycles must not be negative");
  if (options.test_interval < 1) throw std::invalid_argument("the test interval must be at least 1");
  if (options.keep_best && !options.test) throw std::invalid_argument("keeping the best net needs a test set");
  if (options.save_every < 0) throw std::invalid_argument("the checkpoint interval must not be negative");
  const int outputs = static_cast<int>(net.outputs.size());
  TrainingOutcome outcome;
  outcome.log = std::string("cycle\tSSE\tMSE\tSSEPU") + (options.test ? "\ttest_SSE\ttest_MSE\ttest_SSEPU" : "") + "\n";
  double best_sse = std::numeric_limits<double>::infinity();
  for (int cycle = 1; cycle <= options.cycles; ++cycle) {
    outcome.last = Errors::of(function.train_cycle(net, state, train, order.next(train)), train.count, outputs);
    outcome.cycles_done = cycle;
    outcome.log += std::to_string(cycle) + "\t" + log_cells(outcome.last);
    if (options.save_every > 0 && cycle % options.save_every == 0) observer.checkpoint(cycle, net, state);
    const bool last_cycle = cycle == options.cycles;
    if (last_cycle) outcome.final = {net, state};
    if (options.test && (cycle % options.test_interval == 0 || last_cycle)) {
      // The net as trained this cycle, before the test moves its contexts.
      std::optional<NetSnapshot> tested;
      if (options.keep_best) tested = NetSnapshot{net, state};
      const Errors t = Errors::of(function.test(net, state, *options.test, order.next(*options.test)), options.test->count, outputs);
      outcome.log += "\t" + log_cells(t);
      if (options.keep_best && t.sse < best_sse) {
        best_sse = t.sse;
        outcome.best = std::move(tested);
      }
      if (last_cycle) outcome.after_test = state;
    } else if (options.test) {
      outcome.log += "\t\t\t";
    }
    outcome.log += "\n";
    if (observer.stop_after(cycle, outcome.last)) {
      outcome.stopped = true;
      return outcome;
    }
  }
  if (options.cycles == 0) outcome.final = {net, state};
  return outcome;
}

}  // namespace nets
