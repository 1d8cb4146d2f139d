// The arithmetic rules of ELMAN.md, each on a tiny net built here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "lib/nets/arith.h"
#include "lib/nets/init.h"
#include "lib/nets/network.h"
#include "lib/nets/order.h"
#include "lib/nets/random.h"
#include "lib/nets/training.h"

namespace {

using namespace nets;

std::uint32_t bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

// 1 input, 1 hidden, 1 output, 1 context (Elman): units 1 i, 2 h, 3 o, 4 sh.
snns::NetworkFile tiny_elman(const char* hidden_act = "Act_Logistic") {
  snns::NetworkFile f;
  auto unit = [&](snns::UnitRole role, const char* act) {
    snns::Unit u;
    u.role = role;
    u.act_func = act;
    u.out_func = "Out_Identity";
    f.units.push_back(u);
  };
  unit(snns::UnitRole::Input, "Act_Identity");
  unit(snns::UnitRole::Hidden, hidden_act);
  unit(snns::UnitRole::Output, "Act_Logistic");
  unit(snns::UnitRole::SpecialHidden, "Act_Identity");
  f.units[1].links = {{1, 0.5f}, {4, -0.25f}};
  f.units[1].bias = 0.1f;
  f.units[2].links = {{2, 0.75f}};
  f.units[2].bias = -0.2f;
  f.units[3].links = {{2, 1.0f}, {4, 0.5f}};
  f.units[3].act = f.units[3].initial_act = 0.3f;
  return f;
}

PatternData patterns(std::vector<float> in, std::vector<float> out, int n_in = 1, int n_out = 1) {
  PatternData p;
  p.inputs = n_in;
  p.outputs = n_out;
  p.count = static_cast<int>(in.size()) / n_in;
  p.input = std::move(in);
  p.target = std::move(out);
  return p;
}

TEST(SafeExp, LimitsAreDoubleComparisons) {
  EXPECT_EQ(safe_exp(88.73f), 3.40282347e38f);
  // 88.72f is slightly above the double 88.72, so it already saturates.
  EXPECT_EQ(safe_exp(88.72f), 3.40282347e38f);
  EXPECT_EQ(safe_exp(-88.01f), 0.0f);
  EXPECT_EQ(safe_exp(1.0f), static_cast<float>(std::exp(1.0)));
}

TEST(Logistic, ExpIsRoundedToFloatBeforeOnePlus) {
  for (float s : {0.3f, -1.7f, 4.25f, 12.5f}) {
    float e = static_cast<float>(std::exp(static_cast<double>(-s)));
    EXPECT_EQ(bits(logistic(s, 0.0f)), bits(static_cast<float>(1.0 / (1.0 + e)))) << s;
  }
  // Saturated: exp is capped at the largest float, leaving a subnormal
  // activation that must not be flushed to zero.
  EXPECT_EQ(logistic(-100.0f, 0.0f), static_cast<float>(1.0 / (1.0 + 3.40282347e38)));
  EXPECT_GT(logistic(-100.0f, 0.0f), 0.0f);
  EXPECT_EQ(logistic(100.0f, 0.0f), 1.0f);
}

TEST(TanhDerivative, SquareIsAFloatProduct) {
  // Find an activation where the float square and the double square round differently.
  bool found = false;
  for (float a = 0.1f; a < 1.0f && !found; a = std::nextafter(a, 1.0f) + 1e-4f) {
    float with_float = static_cast<float>(1.0 - static_cast<double>(a * a));
    float with_double = static_cast<float>(1.0 - static_cast<double>(a) * a);
    if (with_float != with_double) {
      found = true;
      EXPECT_EQ(bits(derivative(ActFunc::TanH, a, 0.0f, 0.0f)), bits(with_float));
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(derivative(ActFunc::Logistic, 0.25f, 0.0f, 0.0f), static_cast<float>(0.25 * 0.75));
  EXPECT_EQ(derivative(ActFunc::IdentityPlusBias, 7.0f, 0.0f, 0.0f), 1.0f);
}

TEST(TeacherForcing, MixesInDoubleWithFloatProduct) {
  const float p = 0.3f, t = 0.9f, o = 0.123456f;
  EXPECT_EQ(bits(teacher_mix(p, t, o)), bits(static_cast<float>((1.0 - p) * t + static_cast<double>(p * o))));
  EXPECT_EQ(teacher_mix(0.0f, t, o), t);
  EXPECT_EQ(teacher_mix(1.0f, t, o), o);
}

TEST(Drand48, MatchesGlibc) {
  for (long seed : {1L, 7L, 42L, 12345L, -3L, 0x1234567890L}) {
    Drand48 ours(seed);
    srand48(seed);
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(ours.drand48(), ::drand48()) << seed << " draw " << i;
    EXPECT_EQ(ours.lrand48(), ::lrand48());
  }
}

TEST(JeWeights, DrawOrderAndContexts) {
  Network net = Network::from_file(tiny_elman(), "tiny");
  NetState state = net.loaded_state();
  Drand48 random(99);
  je_weights(net, state, {-0.5f, 0.5f, 0.25f, 0.75f, 0.125f}, random);
  Drand48 ref(99);
  auto draw = [&] { return static_cast<float>(ref.drand48()) * 1.0f + -0.5f; };
  EXPECT_EQ(net.bias[0], draw());  // the input unit draws too
  EXPECT_EQ(net.bias[1], draw());
  EXPECT_EQ(net.weight[0], draw());  // links in memory order
  EXPECT_EQ(net.weight[1], draw());
  EXPECT_EQ(net.bias[2], draw());
  EXPECT_EQ(net.weight[2], draw());
  EXPECT_EQ(net.bias[3], 0.5f);  // context: no draws
  EXPECT_EQ(net.weight[3], 0.75f);
  EXPECT_EQ(net.weight[4], 0.25f);  // self-link
  EXPECT_EQ(net.initial_act[3], 0.125f);
  EXPECT_EQ(state.act[3], 0.125f);
  EXPECT_THROW(JeWeightsOptions::from_snns({1, 2, 3}), std::runtime_error);
}

TEST(RpropStep, Branches) {
  float g = -2.0f, s = 0.0f, d = 0.1f;
  // q == 0: first step against the slope.
  EXPECT_EQ(rprop_step(1.0f, g, s, d, 0.0f, 50.0f), 0.1f);
  EXPECT_EQ(g, 0.0f);
  // Same sign again: grow by 1.2 in double, clamp at delta_max.
  g = -1.0f;
  EXPECT_EQ(rprop_step(1.0f, g, s, d, 0.0f, 50.0f), static_cast<float>(0.1f * 1.2));
  g = -1.0f;
  float d2 = 0.1f, s2 = 0.1f;
  EXPECT_EQ(rprop_step(1.0f, g, s2, d2, 0.0f, 0.11f), 0.11f);
  // Sign change: no move, halve.
  g = 1.0f;
  EXPECT_EQ(rprop_step(1.0f, g, s, d, 0.0f, 50.0f), 0.0f);
  EXPECT_EQ(d, static_cast<float>(static_cast<float>(0.1f * 1.2) * 0.5));
  // Lower limit.
  float tiny = 1.5e-6f, st = 1.0f;
  g = 1.0f;
  rprop_step(0.0f, g, st, tiny, 0.0f, 50.0f);
  EXPECT_EQ(tiny, static_cast<float>(1e-6));
  // G == 0 with q == 0: the previous step is applied again (SNNS quirk).
  float sq = -0.25f, dq = 0.5f, gq = 0.0f;
  EXPECT_EQ(rprop_step(1.0f, gq, sq, dq, 0.0f, 50.0f), -0.25f);
  // Weight decay adds lambda * value to the slope first.
  float gd = 0.0f, sd = 0.0f, dd = 0.1f;
  EXPECT_EQ(rprop_step(2.0f, gd, sd, dd, 1e-4f, 50.0f), -0.1f);
}

TEST(Network, ChecksWithClearMessages) {
  auto message = [](const snns::NetworkFile& f) {
    try {
      Network::from_file(f, "n.net");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  snns::NetworkFile cyc = tiny_elman();
  cyc.units[1].links.push_back({2, 1.0f});  // hidden self-loop without a context
  EXPECT_NE(message(cyc).find("cycles"), std::string::npos) << message(cyc);
  snns::NetworkFile dead = tiny_elman();
  snns::Unit extra = dead.units[1];
  extra.links = {{1, 1.0f}};
  dead.units.push_back(extra);
  EXPECT_NE(message(dead).find("dead units"), std::string::npos) << message(dead);
  snns::NetworkFile fed = tiny_elman();
  fed.units[0].links = {{4, 1.0f}};
  EXPECT_NE(message(fed).find("input unit 1 has incoming links"), std::string::npos) << message(fed);
  snns::NetworkFile outfeed = tiny_elman();
  snns::Unit o2 = outfeed.units[2];
  o2.links = {{3, 1.0f}};
  outfeed.units.push_back(o2);
  EXPECT_NE(message(outfeed).find("non-context"), std::string::npos) << message(outfeed);
  snns::NetworkFile noout = tiny_elman();
  noout.units[2].role = snns::UnitRole::Hidden;
  EXPECT_NE(message(noout).find("no output units"), std::string::npos) << message(noout);
  snns::NetworkFile badfunc = tiny_elman("Act_HystStep");
  EXPECT_NE(message(badfunc).find("not supported: Act_HystStep"), std::string::npos) << message(badfunc);
}

TEST(Training, ContextsResetEveryCycleAndUpdatedSequentially) {
  Network net = Network::from_file(tiny_elman(), "tiny");
  NetState state = net.loaded_state();
  PatternData p = patterns({1.0f, 0.5f}, {0.2f, 0.8f});
  JeTrainer tester(LearnSpec::from_snns("JE_Rprop", {}));
  // Manual reference: two patterns, context from i_act 0.3.
  float ctx = 0.3f, sse = 0.0f;
  for (int k = 0; k < 2; ++k) {
    float h = logistic(0.5f * p.input[k] + (-0.25f) * ctx, 0.1f);
    float o = logistic(0.75f * h, -0.2f);
    float d = p.target[k] - o;
    sse = sse + d * d;
    ctx = 1.0f * h + 0.5f * ctx;  // self-link reads the old output
  }
  EXPECT_EQ(bits(tester.test(net, state, p)), bits(sse));
  EXPECT_EQ(bits(state.act[3]), bits(ctx));
  // A second test starts from i_act again, not from the state left.
  EXPECT_EQ(bits(tester.test(net, state, p)), bits(sse));
}

TEST(Training, TestBeforeTrainingDisablesRprop) {
  Network net = Network::from_file(tiny_elman(), "tiny");
  NetState state = net.loaded_state();
  PatternData p = patterns({1.0f, 0.5f}, {0.2f, 0.8f});
  JeTrainer trainer(LearnSpec::from_snns("JE_Rprop", {0.1f, 50.0f, 0.0f, 1.0f}));
  trainer.test(net, state, p);
  std::vector<float> before = net.weight;
  float e1 = trainer.train_cycle(net, state, p);
  float e2 = trainer.train_cycle(net, state, p);
  EXPECT_EQ(net.weight, before);
  EXPECT_EQ(e1, e2);
  // initNet() sets the flag again.
  trainer.network_initialised();
  trainer.train_cycle(net, state, p);
  EXPECT_NE(net.weight, before);
  EXPECT_EQ(net.weight[3], 1.0f);  // links into contexts stay frozen
}

TEST(Training, JordanTeacherForcingReachesContexts) {
  // Context reads the output unit: p = 0 propagates the target.
  snns::NetworkFile f = tiny_elman();
  f.units[3].links = {{3, 1.0f}};
  Network net = Network::from_file(f, "jordan");
  NetState state = net.loaded_state();
  PatternData p = patterns({1.0f}, {0.625f});
  JeTrainer forced(LearnSpec::from_snns("JE_BP", {0.0f, 0.0f, 0.0f}));
  forced.train_cycle(net, state, p);
  EXPECT_EQ(state.act[3], 0.625f);
  JeTrainer free_running(LearnSpec::from_snns("JE_BP", {0.0f, 0.0f, 1.0f}));
  free_running.train_cycle(net, state, p);
  EXPECT_EQ(state.act[3], state.out[2]);
}

TEST(LearnSpec, ParametersAndBlockSize) {
  EXPECT_THROW(LearnSpec::from_snns("JE_Rprop", {1, 2, 3, 4, 5}), std::runtime_error);
  EXPECT_THROW(LearnSpec::from_snns("Std_Backpropagation", {}), std::runtime_error);
  auto spec = LearnSpec::from_snns("JE_Rprop", {0.1f, 50.0f, 16.0f});
  EXPECT_THROW(check_rprop_block_size(std::get<RpropOptions>(spec.options), 16), std::runtime_error);
  EXPECT_NO_THROW(check_rprop_block_size(std::get<RpropOptions>(spec.options), 17));
  EXPECT_THROW(check_rprop_block_size(RpropOptions{0, 0, -1.0f, 0}, 16), std::runtime_error);
  EXPECT_NO_THROW(check_rprop_block_size(RpropOptions{0, 0, -0.5f, 0}, 16));
  EXPECT_EQ(LearnSpec::from_snns("JE_BP", {0.2f, 0.1f, 2.0f}).teacher_forcing(), 1.0f);
}

TEST(JeOrder, ContextsUpdateSynchronously) {
  // Two contexts where the second reads the first: JE_Order uses the old value.
  snns::NetworkFile f = tiny_elman();
  snns::Unit c2 = f.units[3];
  c2.links = {{4, 1.0f}};
  c2.act = c2.initial_act = 0.0f;
  f.units.push_back(c2);
  f.units[1].links.push_back({5, 0.0f});
  Network net = Network::from_file(f, "two");
  JeOrderState s = je_order_start(net);
  float out = 0;
  const float in = 1.0f;
  je_order_step(net, s, &in, &out);
  EXPECT_EQ(s.units.act[4], 0.3f);  // the old context 1, not its new value
}

}  // namespace
