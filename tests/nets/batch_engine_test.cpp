// The batched exact engine against the plain per-pattern loop: bit for bit,
// on nets and settings the golden cases do not cover (two hidden layers,
// mixed functions, a tolerance, enough patterns for the second thread).
#include <gtest/gtest.h>

#include <cstring>

#include "lib/nets/bignet.h"
#include "lib/nets/init.h"
#include "lib/nets/training.h"
#include "random_patterns.h"

namespace {

using namespace nets;

PatternData random_patterns(int count, int inputs, int outputs, long seed) {
  return nets_tests::random_patterns(count, inputs, outputs, seed, 0.0f);
}

void expect_same(const std::string& function, const std::vector<float>& params, int patterns) {
  BignetOptions o;
  o.units = {3, 5, 4, 2};
  o.hidden_act = "Act_TanH";
  snns::NetworkFile file = make_bignet(o);
  file.units[3].act_func = "Act_Logistic";  // one hidden unit differs from its layer
  Network net = Network::from_file(file, "net");
  NetState state = net.loaded_state();
  Drand48 random(5);
  je_weights(net, state, {-0.8f, 0.8f, 0.3f, 1.0f, 0.4f}, random);
  PatternData data = random_patterns(patterns, 3, 2, 11);
  Network ref_net = net;
  NetState ref_state = state;
  JeTrainer batch(LearnSpec::from_snns(function, params));
  JeTrainer reference = JeTrainer::reference(LearnSpec::from_snns(function, params));
  for (int cycle = 1; cycle <= 15; ++cycle) {
    const float a = batch.train_cycle(net, state, data);
    const float b = reference.train_cycle(ref_net, ref_state, data);
    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << function << " cycle " << cycle << ": " << a << " vs " << b;
  }
  EXPECT_EQ(net.weight, ref_net.weight);
  EXPECT_EQ(net.bias, ref_net.bias);
  EXPECT_EQ(state.act, ref_state.act);
  EXPECT_EQ(state.out, ref_state.out);
}

TEST(BatchEngine, FastModeStaysCloseToExact) {
  BignetOptions o;
  o.units = {3, 6, 2};
  o.hidden_act = "Act_TanH";
  o.output_act = "Act_IdentityPlusBias";
  Network net = Network::from_file(make_bignet(o), "net");
  NetState state = net.loaded_state();
  Drand48 random(8);
  je_weights(net, state, {-0.5f, 0.5f, 0.0f, 1.0f, 0.2f}, random);
  PatternData data = random_patterns(1100, 3, 2, 12);
  Network fast_net = net;
  NetState fast_state = state;
  auto spec = LearnSpec::from_snns("JE_Rprop", {0.01f, 1.0f, 0.0f, 0.0f});
  JeTrainer exact(spec), fast(spec, true);
  float e = 0, f = 0;
  for (int cycle = 1; cycle <= 30; ++cycle) {
    e = exact.train_cycle(net, state, data);
    f = fast.train_cycle(fast_net, fast_state, data);
    if (cycle == 1) {
      EXPECT_NEAR(f, e, 1e-4 * e);  // same weights: only sum order and tanh differ
    }
  }
  EXPECT_NEAR(f, e, 0.01 * e);
}

TEST(BatchEngine, RpropSmallSet) { expect_same("JE_Rprop", {0.05f, 10.0f, 3.0f, 1.0f}, 40); }
TEST(BatchEngine, RpropThreaded) { expect_same("JE_Rprop", {0.05f, 10.0f, 0.0f, 1.0f}, 1100); }
TEST(BatchEngine, QuickpropWithTolerance) { expect_same("JE_Quickprop", {0.05f, 1.75f, 0.0001f, 0.1f, 1.0f}, 700); }

}  // namespace
