// Each executor of the batched engine (lib/nets/je_batch/executor.h) alone
// against the plain per-pattern loop: the generic sweep and the AVX-512
// kernel bit for bit, fast mode's executors close. The suite's name starts
// with BatchEngine, so the portable tests run it on valgrind's CPU too
// (where only the generic sweep runs and the others skip).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "lib/nets/je_batch/gradient.h"
#include "lib/nets/bignet.h"
#include "lib/nets/init.h"
#include "lib/nets/je_batch/recurrence.h"
#include "lib/nets/training.h"
#include "random_patterns.h"

namespace {

using namespace nets;
using je_batch::Path;

struct Case {
  Network net;
  NetState state;
  PatternData data;
};

// BigNet's Elman shape, one TanH hidden layer: what the kernel takes.
Case kernel_shaped(const std::string& output_act, int patterns) {
  BignetOptions o;
  o.units = {4, 7, 3};
  o.hidden_act = "Act_TanH";
  o.output_act = output_act;
  Case c{Network::from_file(make_bignet(o), "net"), {}, {}};
  c.state = c.net.loaded_state();
  Drand48 random(3);
  je_weights(c.net, c.state, {-0.6f, 0.6f, 0.3f, 1.0f, 0.4f}, random);
  c.data = nets_tests::random_patterns(patterns, 4, 3, 9, output_act == "Act_TanH" ? -1.0f : 0.0f);
  return c;
}

// The executor the engine limited to `limit` takes for this case's first cycle.
Path path_taken(const Case& c, bool fast, Path limit, bool quickprop, float dmax) {
  NetState state = c.state;
  BatchGradient engine(fast, limit);
  std::vector<float> g(static_cast<size_t>(c.net.parameter_count()), 0.0f);
  engine.run(c.net, state, c.data, quickprop, dmax, g);
  return engine.last_path();
}

struct Learning {
  std::string function;
  std::vector<float> params;
  bool quickprop;
  float dmax;
};

const Learning kRprop{"JE_Rprop", {0.05f, 10.0f, 0.0f, 1.0f}, false, -1.0f};
const Learning kQuickprop{"JE_Quickprop", {0.05f, 1.75f, 0.0001f, 0.1f, 1.0f}, true, 0.1f};

// Trains 12 cycles with the limited engine and with the reference loop:
// exact, every SSE, weight, bias and state the same bits; fast, close.
void expect_like_reference(Case c, const Learning& l, bool fast, Path limit, Path expected) {
  ASSERT_EQ(path_taken(c, fast, limit, l.quickprop, l.dmax), expected);
  Case ref = c;
  JeTrainer engine = JeTrainer::limited(LearnSpec::from_snns(l.function, l.params), fast, limit);
  JeTrainer reference = JeTrainer::reference(LearnSpec::from_snns(l.function, l.params));
  float a = 0, b = 0;
  for (int cycle = 1; cycle <= 12; ++cycle) {
    a = engine.train_cycle(c.net, c.state, c.data);
    b = reference.train_cycle(ref.net, ref.state, ref.data);
    if (fast) {
      if (cycle == 1) {
        EXPECT_NEAR(a, b, 1e-4 * b) << l.function;  // same weights: only sum order and tanh differ
      }
      continue;
    }
    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << l.function << " cycle " << cycle << ": " << a << " vs " << b;
  }
  if (fast) {
    EXPECT_NEAR(a, b, 0.01 * b) << l.function;
    return;
  }
  EXPECT_EQ(c.net.weight, ref.net.weight);
  EXPECT_EQ(c.net.bias, ref.net.bias);
  EXPECT_EQ(c.state.act, ref.state.act);
  EXPECT_EQ(c.state.out, ref.state.out);
}

TEST(BatchEngineExecutors, GenericSweepIsTheReferenceBitForBit) {
  for (int patterns : {40, 1100}) {
    expect_like_reference(kernel_shaped("Act_Logistic", patterns), kRprop, false, Path::Generic, Path::Generic);
    expect_like_reference(kernel_shaped("Act_IdentityPlusBias", patterns), kQuickprop, false, Path::Generic,
                          Path::Generic);
  }
}

TEST(BatchEngineExecutors, KernelIsTheReferenceBitForBit) {
  if (!recurrence_supported()) GTEST_SKIP() << "this CPU has no AVX-512";
  for (int patterns : {40, 1100}) {
    expect_like_reference(kernel_shaped("Act_Logistic", patterns), kRprop, false, Path::Backward, Path::Recurrence);
    expect_like_reference(kernel_shaped("Act_IdentityPlusBias", patterns), kQuickprop, false, Path::Backward,
                          Path::Recurrence);
  }
}

TEST(BatchEngineExecutors, FastExecutorsStayCloseToTheReference) {
  const Case c = kernel_shaped("Act_IdentityPlusBias", 1100);
  expect_like_reference(c, kRprop, true, Path::Generic, Path::Generic);
  if (!recurrence_supported()) GTEST_SKIP() << "this CPU has no AVX-512: only the generic sweep runs here";
  expect_like_reference(c, kRprop, true, Path::Recurrence, Path::Recurrence);
  expect_like_reference(c, kQuickprop, true, Path::Backward, Path::Recurrence);  // Quickprop: no backward step
  expect_like_reference(c, kRprop, true, Path::Backward, Path::Backward);
}

}  // namespace
