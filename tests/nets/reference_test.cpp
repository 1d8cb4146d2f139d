// ELMAN.md's reference values (SNNS printed with 9 digits) for
// eight_elman_untrained with eight_016, and the fast mode against exact.
#include <gtest/gtest.h>

#include <map>

#include "formats/number_text.h"
#include "lib/nets/files.h"
#include "lib/nets/init.h"
#include "lib/nets/training.h"
#include "support/test_support.h"

namespace {

using namespace nets;

struct Eight {
  LoadedNet loaded;
  PatternData patterns;
};

Eight load_eight() {
  // The golden case's start.net and train.pat are the corpus's
  // eight_elman_untrained.net and eight_016.pat.
  const std::string dir = test_support::shared_path("golden/train/eight-rprop/");
  Eight e{load_net(test_support::read_file(dir + "start.net"), "start.net"),
          load_patterns(test_support::read_file(dir + "train.pat"), "train.pat")};
  return e;
}

std::string g9(float v) { return snns::printf_text("%.9g", v); }

TEST(Reference, EightRpropSseAndWeights) {
  REQUIRE_SHARED();
  Eight e = load_eight();
  Network net = e.loaded.net;
  NetState state = net.loaded_state();
  JeTrainer trainer(LearnSpec::from_snns("JE_Rprop", {0.1f, 50.0f, 0.0f, 1.0f}));
  std::map<int, std::string> expected{{1, "4.52254963"}, {2, "4.38072586"}, {3, "3.91150904"}, {5, "3.54763079"},
                                      {10, "1.99071479"}, {20, "0.452389777"}, {100, "0.139811233"}};
  for (int cycle = 1; cycle <= 100; ++cycle) {
    float sse = trainer.train_cycle(net, state, e.patterns);
    if (expected.count(cycle)) {
      EXPECT_EQ(g9(sse), expected[cycle]) << "cycle " << cycle;
    }
  }
  // Unit 3 is hid1; its links in memory order are inp1, inp2, con1, ...
  EXPECT_EQ(g9(net.bias[2]), "0.650300562");
  EXPECT_EQ(g9(net.weight[net.link_begin[2]]), "-5.03667927");
  int con1 = net.contexts[0];
  for (int l = net.link_begin[2]; l < net.link_begin[3]; ++l)
    if (net.link_src[l] == con1) {
      EXPECT_EQ(g9(net.weight[l]), "-0.313994765");
    }
  int out1 = net.outputs[0];
  for (int l = net.link_begin[out1]; l < net.link_begin[out1 + 1]; ++l)
    if (net.link_src[l] == 2) {
      EXPECT_EQ(g9(net.weight[l]), "-5.1610136");
    }
}

TEST(Reference, EightRpropWeightDecay) {
  REQUIRE_SHARED();
  Eight e = load_eight();
  NetState state = e.loaded.net.loaded_state();
  JeTrainer trainer(LearnSpec::from_snns("JE_Rprop", {0.1f, 50.0f, 4.0f, 1.0f}));
  float sse = 0;
  for (int cycle = 1; cycle <= 20; ++cycle) {
    sse = trainer.train_cycle(e.loaded.net, state, e.patterns);
    if (cycle == 10) {
      EXPECT_EQ(g9(sse), "2.13015771");
    }
  }
  EXPECT_EQ(g9(sse), "0.331509024");
}

TEST(Reference, JeWeightsSeed42) {
  REQUIRE_SHARED();
  Eight e = load_eight();
  NetState state = e.loaded.net.loaded_state();
  Drand48 random(42);
  je_weights(e.loaded.net, state, {-1.0f, 1.0f, 0.5f, 1.0f, 0.5f}, random);
  const Network& net = e.loaded.net;
  EXPECT_EQ(g9(net.bias[0]), "0.489050031");
  EXPECT_EQ(g9(net.bias[1]), "-0.31459707");
  EXPECT_EQ(g9(net.bias[2]), "-0.777829409");
  EXPECT_EQ(g9(net.weight[net.link_begin[2]]), "-0.155322075");
  EXPECT_EQ(g9(net.weight[net.link_begin[2] + 1]), "-0.837777674");
  EXPECT_EQ(g9(net.weight[net.link_begin[2] + 2]), "0.712881446");
}

TEST(Reference, FastModeStaysClose) {
  REQUIRE_SHARED();
  Eight e = load_eight();
  Network exact_net = e.loaded.net, fast_net = e.loaded.net;
  NetState exact_state = exact_net.loaded_state(), fast_state = fast_net.loaded_state();
  LearnSpec spec = LearnSpec::from_snns("JE_Rprop", {0.1f, 50.0f, 0.0f, 1.0f});
  JeTrainer exact(spec), fast(spec, true);
  // The first cycle has the same weights: only summation order and activation approximations differ.
  float e1 = exact.train_cycle(exact_net, exact_state, e.patterns);
  float f1 = fast.train_cycle(fast_net, fast_state, e.patterns);
  EXPECT_NEAR(f1, e1, 1e-4 * e1);
  float ef = 0, ff = 0;
  for (int cycle = 2; cycle <= 20; ++cycle) {
    ef = exact.train_cycle(exact_net, exact_state, e.patterns);
    ff = fast.train_cycle(fast_net, fast_state, e.patterns);
  }
  EXPECT_NEAR(ff, ef, 0.05 * ef);
}

}  // namespace
