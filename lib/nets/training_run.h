#pragma once
// What snns-train runs, as one value: the batchman program
//   loadNet(NET); loadPattern(TRAIN) [; loadPattern(TEST)]
//   setLearnFunc(F, p...); setUpdateFunc(U); setShuffle(S); setSeed(SEED)
//   [setInitFunc(I, q...); initNet()]
//   for c := 1 to N do trainNet() [; every K cycles and after the last:
//     testNet() on TEST] endfor
//   saveResult(TRAIN) before the final testNet(), saveResult(TEST) after it
// with every random draw (init, shuffled orders, saveResult's order) from
// one generator in SNNS's sequence. Everything is checked when the run is
// made, so a tool writes nothing for a run that cannot start.
#include <optional>
#include <string>
#include <vector>

#include "lib/nets/files.h"
#include "lib/nets/init.h"
#include "lib/nets/learning_function.h"
#include "lib/nets/order.h"
#include "lib/nets/pattern_order.h"
#include "lib/nets/training_session.h"

namespace nets {

struct TrainingRunOptions {
  std::string learn_func;           // SNNS's name; empty: the net file's
  std::vector<float> learn_params;  // positional; unset ones are 0, as in batchman
  LearningSetup setup;
  std::string update_func;  // for result files; empty: the file's (JE_Order for nets with context units)
  bool shuffle = false;     // setShuffle(TRUE)
  bool sub_shuffle = false; // setSubShuffle(TRUE)
  long seed = 0;            // setSeed(seed)
  std::optional<InitSpec> init;    // initNet() with it before the first cycle
  TrainingSessionOptions session;  // its `test` is set by the run from the test set given
  bool train_result = false;       // the training set's result file after the last cycle
  bool test_result = false;        // the test set's, after the final test
};

// The files a run reads, as loaded; the names are for messages.
struct TrainingRunInputs {
  LoadedNet net;
  PatternData train;
  std::string train_name;
  std::optional<PatternData> test;
  std::string test_name;
};

struct TrainingRunOutcome {
  TrainingOutcome training;
  std::optional<std::string> train_result, test_result;  // result files' texts, where asked for
};

class TrainingRun {
 public:
  // Throws std::runtime_error (naming the file where it comes from one) for
  // a learning, init or update function we do not support, patterns that do
  // not fit the net, or settings SNNS would fail on.
  TrainingRun(TrainingRunInputs inputs, TrainingRunOptions options);

  // The net training starts from: after initNet() where an init function is
  // set, else the file's.
  const NetSnapshot& start() const { return start_; }
  // The net file SNNS's saveNet writes for `snapshot`.
  std::string net_text(const Network& net, const NetState& state) const;

  // The cycles; `observer` gets the checkpoints and may stop the run
  // between two cycles.
  TrainingRunOutcome train(SessionObserver& observer);

 private:
  std::string result_text(const Network& net, NetState state, const PatternData& patterns);

  TrainingRunInputs in_;
  TrainingRunOptions options_;
  std::unique_ptr<LearningFunction> learning_;
  Drand48 random_;
  PatternOrder order_;
  UpdateFunction update_;
  NetSnapshot start_;
};

}  // namespace nets
