// The AVX-512 recurrence (recurrence.h) and the batch engine around it: bit
// for bit the per-pattern loop on the shapes the kernel takes (and on the
// ones just outside it), fast mode close to exact, fast mode's tanh, and
// the counters the two threads hand over with.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <future>
#include <memory>
#include <thread>

#include "lib/nets/je_batch/gradient.h"
#include "lib/nets/bignet.h"
#include "lib/nets/init.h"
#include "lib/nets/je_batch/handoff_counter.h"
#include "lib/nets/je_batch/recurrence.h"
#include "lib/nets/training.h"
#include "random_patterns.h"

namespace {

using namespace nets;

PatternData random_recurrence_patterns(int count, int inputs, int outputs, long seed) {
  return nets_tests::random_patterns(count, inputs, outputs, seed, -1.0f);
}

struct Shape {
  int inputs, hidden, outputs;
  std::string output_act = "Act_IdentityPlusBias";
};

Network elman_net(const Shape& s, float self_weight, long seed, NetState& state) {
  BignetOptions o;
  o.units = {s.inputs, s.hidden, s.outputs};
  o.hidden_act = "Act_TanH";
  o.output_act = s.output_act;
  Network net = Network::from_file(make_bignet(o), "net");
  state = net.loaded_state();
  Drand48 random(seed);
  je_weights(net, state, {-0.6f, 0.6f, self_weight, 1.0f, 0.2f}, random);
  return net;
}

// Batch engine (the kernel where the CPU has AVX-512) against the plain loop.
// The same bits, except that a NaN matches any NaN (its payload depends on
// which NaN operand an operation met first, which SNNS does not fix).
bool same_values(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::isnan(a[i]) ? !std::isnan(b[i]) : std::memcmp(&a[i], &b[i], sizeof(float)) != 0) return false;
  return true;
}

void expect_same_run(const Shape& shape, const std::string& function, const std::vector<float>& params, int patterns,
                 float self_weight = 0.3f, bool diverges = false) {
  NetState state;
  Network net = elman_net(shape, self_weight, 21, state);
  PatternData data = random_recurrence_patterns(patterns, shape.inputs, shape.outputs, 13);
  Network ref_net = net;
  NetState ref_state = state;
  JeTrainer batch(LearnSpec::from_snns(function, params));
  JeTrainer reference = JeTrainer::reference(LearnSpec::from_snns(function, params));
  for (int cycle = 1; cycle <= (diverges ? 20 : 12); ++cycle) {
    const float a = batch.train_cycle(net, state, data);
    const float b = reference.train_cycle(ref_net, ref_state, data);
    ASSERT_TRUE(same_values({a}, {b})) << "cycle " << cycle << ": " << a << " vs " << b;
    if (!diverges) {
      ASSERT_TRUE(std::isfinite(a)) << "cycle " << cycle << ": the case should train, not diverge";
    }
  }
  EXPECT_TRUE(same_values(net.weight, ref_net.weight));
  EXPECT_TRUE(same_values(net.bias, ref_net.bias));
  EXPECT_TRUE(same_values(state.act, ref_state.act));
  EXPECT_TRUE(same_values(state.out, ref_state.out));
  if (diverges) {
    EXPECT_TRUE(std::any_of(net.weight.begin(), net.weight.end(), [](float w) { return std::isnan(w); }))
        << "the case should reach NaN weights";
  }
}

const std::vector<float> kRecurrenceRprop = {0.01f, 1.0f, 0.0f, 0.0f};

TEST(Recurrence, PaperShapeThreaded) { expect_same_run({16, 10, 12}, "JE_Rprop", kRecurrenceRprop, 700); }
TEST(Recurrence, PaperShapeOneThread) { expect_same_run({16, 10, 12}, "JE_Rprop", kRecurrenceRprop, 100); }
TEST(Recurrence, ZeroSelfWeights) { expect_same_run({16, 10, 12}, "JE_Rprop", kRecurrenceRprop, 300, 0.0f); }
TEST(Recurrence, LogisticOutputs) { expect_same_run({5, 7, 3, "Act_Logistic"}, "JE_Rprop", kRecurrenceRprop, 500); }
TEST(Recurrence, MoreThanSixteenInputs) { expect_same_run({21, 6, 2}, "JE_Rprop", kRecurrenceRprop, 400); }
TEST(Recurrence, FifteenHiddenUnits) { expect_same_run({4, 15, 16}, "JE_Rprop", kRecurrenceRprop, 400); }
TEST(Recurrence, SixteenHiddenUnitsFallBack) { expect_same_run({4, 16, 3}, "JE_Rprop", kRecurrenceRprop, 400); }
TEST(Recurrence, QuickpropWithTolerance) {
  expect_same_run({6, 8, 4}, "JE_Quickprop", {0.002f, 1.75f, 0.0001f, 0.1f, 1.0f}, 600);
}
// Quickprop with too large a step: weights and sums overflow to inf and NaN,
// which must go through the kernel (tanh of NaN included) as through SNNS.
TEST(Recurrence, DivergingQuickprop) {
  expect_same_run({6, 8, 4}, "JE_Quickprop", {0.05f, 1.75f, 0.0001f, 0.1f, 1.0f}, 600, 0.3f, true);
}
TEST(Recurrence, RpropWithWeightDecay) { expect_same_run({6, 8, 4}, "JE_Rprop", {0.05f, 10.0f, 3.0f, 1.0f}, 600); }

// Fast mode: the first cycle (same weights) agrees to 1e-4, the error
// after 40 cycles to 1%.
void expect_fast_close(const Shape& shape, const std::string& function, const std::vector<float>& params) {
  NetState state;
  Network net = elman_net(shape, 0.0f, 9, state);
  PatternData data = random_recurrence_patterns(900, shape.inputs, shape.outputs, 17);
  Network fast_net = net;
  NetState fast_state = state;
  auto spec = LearnSpec::from_snns(function, params);
  JeTrainer exact(spec), fast(spec, true);
  float e = 0, f = 0;
  for (int cycle = 1; cycle <= 40; ++cycle) {
    e = exact.train_cycle(net, state, data);
    f = fast.train_cycle(fast_net, fast_state, data);
    if (cycle == 1) {
      EXPECT_NEAR(f, e, 1e-4 * e);
      for (size_t i = 0; i < state.out.size(); ++i) EXPECT_NEAR(fast_state.out[i], state.out[i], 1e-4) << i;
    }
    ASSERT_TRUE(std::isfinite(f));
  }
  // Later the weights drift apart; the errors stay close.
  EXPECT_NEAR(f, e, 0.01 * e);
}

TEST(Recurrence, FastWithOutputStep) { expect_fast_close({16, 10, 12}, "JE_Rprop", kRecurrenceRprop); }
TEST(Recurrence, FastLogisticOutputs) { expect_fast_close({5, 7, 3, "Act_Logistic"}, "JE_Rprop", kRecurrenceRprop); }
TEST(Recurrence, FastQuickprop) { expect_fast_close({6, 8, 4}, "JE_Quickprop", {0.0005f, 1.5f, 0.0001f, 0.0f, 1.0f}); }

TEST(Recurrence, FastTanhWithinOneMillionth) {
  if (!recurrence_supported()) GTEST_SKIP() << "this CPU has no AVX-512: fast mode's kernel does not run here";
  std::vector<float> x, y;
  for (int i = -2000000; i <= 2000000; ++i) x.push_back(static_cast<float>(i) * 1e-5f);  // -20 .. 20
  x.push_back(1e30f);
  x.push_back(-1e30f);
  x.push_back(-0.0f);
  y.resize(x.size());
  fast_tanh(x.data(), y.data(), static_cast<int>(x.size()));
  double worst = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, std::fabs(static_cast<double>(y[i]) - std::tanh(static_cast<double>(x[i]))));
    ASSERT_LE(std::fabs(y[i]), 1.0f) << x[i];
  }
  EXPECT_LT(worst, 1e-6);
  const float nan = std::nanf("");
  float out = 0;
  fast_tanh(&nan, &out, 1);
  EXPECT_TRUE(std::isnan(out));
}

// One cycle's gradient from the kernel and from the generic sweep (what
// CPUs without AVX-512 run): the same bits in exact mode, close in fast mode.
struct Gradient {
  float sse;
  std::vector<float> g;
  NetState state;
};

Gradient one_cycle(bool fast, bool portable, int patterns) {
  NetState state;
  const Network net = elman_net({16, 10, 12}, 0.3f, 4, state);
  const PatternData data = random_recurrence_patterns(patterns, 16, 12, 6);
  BatchGradient engine(fast, portable);
  std::vector<float> g(static_cast<size_t>(net.parameter_count()), 0.0f);
  const float sse = engine.run(net, state, data, false, -1.0f, g);
  return {sse, g, state};
}

TEST(Recurrence, KernelAndGenericSweepAgreeBitForBit) {
  if (!recurrence_supported()) GTEST_SKIP() << "this CPU has no AVX-512: only the generic sweep runs here";
  for (int patterns : {100, 700}) {
    const Gradient kernel = one_cycle(false, false, patterns), generic = one_cycle(false, true, patterns);
    EXPECT_EQ(std::memcmp(&kernel.sse, &generic.sse, sizeof kernel.sse), 0) << kernel.sse << " vs " << generic.sse;
    EXPECT_EQ(kernel.g, generic.g);
    EXPECT_EQ(kernel.state.act, generic.state.act);
    EXPECT_EQ(kernel.state.out, generic.state.out);
  }
}

TEST(Recurrence, FastKernelAndFastGenericSweepAgreeClosely) {
  const Gradient exact = one_cycle(false, true, 700), kernel = one_cycle(true, false, 700),
                 generic = one_cycle(true, true, 700);
  for (const Gradient* fast : {&kernel, &generic}) {
    EXPECT_NEAR(fast->sse, exact.sse, 1e-4 * exact.sse);
    ASSERT_EQ(fast->g.size(), exact.g.size());
    for (size_t i = 0; i < exact.g.size(); ++i)
      EXPECT_NEAR(fast->g[i], exact.g[i], 1e-3 * (1 + std::fabs(exact.g[i]))) << i;
  }
}

TEST(HandoffCounter, WaiterSeesEveryValueItWaitsFor) {
  HandoffCounter progress;
  std::atomic<int> seen{0};
  std::thread waiter([&] {
    for (std::uint64_t v = 1; v <= 2000; ++v) {
      progress.wait_for(v);
      seen = static_cast<int>(v);
    }
  });
  for (std::uint64_t v = 1; v <= 2000; ++v) progress.publish(v);
  waiter.join();
  EXPECT_EQ(seen, 2000);
}

TEST(HandoffCounter, SleepingWaiterIsWoken) {
  // Shared with the waiter, which outlives the test if the wake-up is lost.
  auto progress = std::make_shared<HandoffCounter>();
  auto started = std::make_shared<std::atomic<bool>>(false);
  std::promise<void> returned;
  std::future<void> woken = returned.get_future();
  std::thread waiter([progress, started, returned = std::move(returned)]() mutable {
    *started = true;
    progress->wait_for(1);
    returned.set_value();
  });
  while (!*started) std::this_thread::yield();
  // Far past its millisecond of spinning: the waiter sleeps on the condition.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(woken.wait_for(std::chrono::seconds(0)), std::future_status::timeout) << "returned before the publish";
  progress->publish(1);
  const bool woke = woken.wait_for(std::chrono::seconds(10)) == std::future_status::ready;
  EXPECT_TRUE(woke) << "publish did not wake the sleeping waiter within 10 s";
  if (woke)
    waiter.join();
  else
    waiter.detach();
}

}  // namespace
