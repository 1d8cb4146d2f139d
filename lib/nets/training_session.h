#pragma once
// A whole training run as a batchman script runs it: trainNet() per cycle,
// testNet() on a validation set every K cycles and after the last, the
// per-cycle error log, the best tested net kept, checkpoints every N cycles,
// and a clean stop between two cycles when asked. elman-train is its user;
// the file writing stays with the caller (SessionObserver).
#include <optional>
#include <string>

#include "lib/nets/learning_function.h"
#include "lib/nets/network.h"
#include "lib/nets/pattern_order.h"
#include "lib/nets/training.h"

namespace nets {

struct TrainingSessionOptions {
  int cycles = 0;
  const PatternData* test = nullptr;  // validation set; none: no testing
  int test_interval = 1;              // test every K cycles (and after the last)
  bool keep_best = false;             // remember the net of the lowest test SSE (needs test)
  int save_every = 0;                 // checkpoint every N cycles; 0 = none
};

// A net with the state it is saved in.
struct NetSnapshot {
  Network net;
  NetState state;
};

class SessionObserver {
 public:
  virtual ~SessionObserver() = default;
  // Every save_every cycles, after the cycle's training.
  virtual void checkpoint(int /*cycle*/, const Network& /*net*/, const NetState& /*state*/) {}
  // After each cycle (its test included): true ends the run there.
  virtual bool stop_after(int /*cycle*/, const Errors& /*train*/) { return false; }
};

struct TrainingOutcome {
  int cycles_done = 0;
  bool stopped = false;  // the observer ended the run (its last cycle may be the last one)
  Errors last;           // of the last cycle trained
  // The log: "cycle SSE MSE SSEPU" (+ "test_SSE test_MSE test_SSEPU" with a
  // test set, empty cells on untested cycles), values as %.9g.
  std::string log;
  NetSnapshot final;                 // after the last cycle's training (before its test)
  std::optional<NetSnapshot> best;   // with keep_best: the lowest test SSE's
  std::optional<NetState> after_test;  // the state the final test left
};

// Throws std::invalid_argument for negative cycles, a test interval below 1,
// keep_best without a test set or a negative save_every.
// Each trainNet() and testNet() takes its pattern order from `order`, as
// SNNS prepares one per call (drawing from the generator when shuffling).
TrainingOutcome run_training(LearningFunction& function, Network net, NetState state, const PatternData& train,
                             const TrainingSessionOptions& options, PatternOrder& order, SessionObserver& observer);

}  // namespace nets
