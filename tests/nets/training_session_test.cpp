// run_training: the per-cycle loop of elman-train against a loop written out
// here with the same JeTrainer calls: the log, the tested cycles, the best net,
// the checkpoints and a stop between two cycles.
#include "lib/nets/training_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "nets/random_patterns.h"
#include "lib/nets/bignet.h"
#include "lib/nets/init.h"

namespace {

using namespace nets;

struct Workload {
  Network net;
  NetState state;
  PatternData train, test;
};

Workload workload() {
  BignetOptions o;
  o.units = {3, 4, 2};
  o.hidden_act = "Act_TanH";
  Network net = Network::from_file(make_bignet(o), "net");
  NetState state = net.loaded_state();
  Drand48 random(3);
  je_weights(net, state, {-0.5f, 0.5f, 0.3f, 1.0f, 0.2f}, random);
  return {net, state, nets_tests::random_patterns(40, 3, 2, 7, 0.0f), nets_tests::random_patterns(20, 3, 2, 8, 0.0f)};
}

LearnSpec rprop() { return LearnSpec::from_snns("JE_Rprop", {0.05f, 10.0f, 0.0f, 1.0f}); }

// The JE_ functions take the patterns in file order whatever the order.
Drand48 session_random;
PatternOrder session_file_order({}, session_random);

struct Recorder : SessionObserver {
  std::vector<int> checkpoints;
  std::vector<std::vector<float>> checkpoint_weights;
  int stop_at = -1;
  void checkpoint(int cycle, const Network& net, const NetState&) override {
    checkpoints.push_back(cycle);
    checkpoint_weights.push_back(net.weight);
  }
  bool stop_after(int cycle, const Errors&) override { return cycle == stop_at; }
};

TEST(TrainingSession, MatchesTheLoopWrittenOut) {
  Workload s = workload();
  TrainingSessionOptions options;
  options.cycles = 12;
  options.test = &s.test;
  options.test_interval = 5;
  options.keep_best = true;
  options.save_every = 4;
  JeTrainer trainer(rprop());
  Recorder recorder;
  const TrainingOutcome outcome = run_training(trainer, s.net, s.state, s.train, options, session_file_order, recorder);

  JeTrainer by_hand(rprop());
  Network net = s.net;
  NetState state = s.state;
  double best_sse = 1e300;
  std::vector<float> best_weights;
  int lines = 0;
  for (int cycle = 1; cycle <= 12; ++cycle) {
    const Errors e = Errors::of(by_hand.train_cycle(net, state, s.train), s.train.count, 2);
    if (cycle % 4 == 0) {
      EXPECT_EQ(recorder.checkpoint_weights.at(cycle / 4 - 1), net.weight) << cycle;
    }
    if (cycle == 12) {
      EXPECT_EQ(outcome.final.net.weight, net.weight);
      EXPECT_EQ(outcome.last.sse, e.sse);
    }
    if (cycle % 5 == 0 || cycle == 12) {
      const std::vector<float> trained = net.weight;
      const Errors t = Errors::of(by_hand.test(net, state, s.test), s.test.count, 2);
      if (t.sse < best_sse) {
        best_sse = t.sse;
        best_weights = trained;
      }
    }
    ++lines;
  }
  EXPECT_EQ(recorder.checkpoints, (std::vector<int>{4, 8, 12}));
  ASSERT_TRUE(outcome.best);
  EXPECT_EQ(outcome.best->net.weight, best_weights);
  ASSERT_TRUE(outcome.after_test);
  EXPECT_EQ(outcome.after_test->act, state.act);
  EXPECT_EQ(outcome.cycles_done, 12);
  EXPECT_FALSE(outcome.stopped);
  // A header, then one row per cycle; untested rows have three empty cells.
  EXPECT_EQ(std::count(outcome.log.begin(), outcome.log.end(), '\n'), lines + 1);
  EXPECT_EQ(outcome.log.rfind("cycle\tSSE\tMSE\tSSEPU\ttest_SSE\ttest_MSE\ttest_SSEPU\n1\t", 0), 0u);
  EXPECT_NE(outcome.log.find("\t\t\t\n5\t"), std::string::npos) << outcome.log;
}

TEST(TrainingSession, StopsAfterTheCycleTheObserverSays) {
  Workload s = workload();
  TrainingSessionOptions options;
  options.cycles = 100;
  JeTrainer trainer(rprop());
  Recorder recorder;
  recorder.stop_at = 3;
  const TrainingOutcome outcome = run_training(trainer, s.net, s.state, s.train, options, session_file_order, recorder);
  EXPECT_TRUE(outcome.stopped);
  EXPECT_EQ(outcome.cycles_done, 3);
  EXPECT_EQ(std::count(outcome.log.begin(), outcome.log.end(), '\n'), 4);
}

TEST(TrainingSession, ZeroCyclesKeepTheStartingNetAndBadOptionsAreRefused) {
  Workload s = workload();
  TrainingSessionOptions options;
  JeTrainer trainer(rprop());
  Recorder recorder;
  const TrainingOutcome outcome = run_training(trainer, s.net, s.state, s.train, options, session_file_order, recorder);
  EXPECT_EQ(outcome.final.net.weight, s.net.weight);
  EXPECT_EQ(outcome.log, "cycle\tSSE\tMSE\tSSEPU\n");
  options.keep_best = true;
  EXPECT_THROW(run_training(trainer, s.net, s.state, s.train, options, session_file_order, recorder), std::invalid_argument);
  options.keep_best = false;
  options.test_interval = 0;
  EXPECT_THROW(run_training(trainer, s.net, s.state, s.train, options, session_file_order, recorder), std::invalid_argument);
}

}  // namespace
