// Every activation and output function of arith.h against a slow, obvious
// formula written here from SNNS's C expressions (kernel/sources/trans_f.c,
// tbl_func.c): float where SNNS has float, double where a double constant or
// a libm call promotes, rounded to float where SNNS assigns or returns. Each
// rounding point that matters is also shown to matter: a naive formula
// differs at some of the points.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "lib/nets/arith.h"
#include "lib/nets/logistic_table.h"
#include "lib/nets/network.h"

namespace {

using namespace nets;

std::uint32_t act_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

// SNNS's exp_s: float argument, double limits, float result.
float ref_exp_s(float arg) {
  if (arg > 88.72) return FLT_MAX;
  if (arg < -88.0) return 0.0f;
  return static_cast<float>(std::exp(static_cast<double>(arg)));
}

struct Point {
  float net, bias;
};

// Net inputs and biases across the interesting range, and the limits.
std::vector<Point> act_points() {
  std::vector<Point> p;
  for (int i = -400; i <= 400; ++i) p.push_back({static_cast<float>(i) * 0.0371f, static_cast<float>(i % 7) * 0.0137f});
  for (float x : {0.0f, -0.0f, 1e-8f, -1e-8f, 8.0f, 9.0f, 9.5f, -9.5f, 12.0f, -12.0f, 13.0f, -13.0f, 30.0f, -30.0f,
                  88.0f, -88.0f, 88.72f, -88.72f, 88.73f, -88.73f, 89.0f, -89.0f, 100.0f, -100.0f, 1e6f, -1e6f})
    p.push_back({x, 0.0f});
  return p;
}

// Checks f against ref at every point; returns how many points a naive
// formula gets wrong (for showing that a rounding step matters).
int check_activation(ActFunc f, const std::function<float(float, float)>& ref,
                     const std::function<float(float, float)>& naive = nullptr) {
  int naive_wrong = 0;
  for (const Point& p : act_points()) {
    const float want = ref(p.net, p.bias);
    EXPECT_EQ(act_bits(activation(f, p.net, p.bias)), act_bits(want))
        << act_func_name(f) << " net " << p.net << " bias " << p.bias;
    if (naive && act_bits(naive(p.net, p.bias)) != act_bits(want)) ++naive_wrong;
  }
  return naive_wrong;
}

TEST(Activation, LogisticFamily) {
  check_activation(ActFunc::Logistic, [](float n, float b) {
    const float e = ref_exp_s(-n - b);
    return static_cast<float>(1.0 / (1.0 + e));
  });
  // Act_LogSym: the quotient is cast to float, then 0.5 (a double) is taken off.
  const int wrong = check_activation(
      ActFunc::LogSym,
      [](float n, float b) {
        const float q = static_cast<float>(1.0 / (1.0 + ref_exp_s(-n - b)));
        return static_cast<float>(q - 0.5);
      },
      [](float n, float b) { return static_cast<float>(1.0 / (1.0 + ref_exp_s(-n - b)) - 0.5); });
  EXPECT_GT(wrong, 0);
  // Act_Softmax is one unit's exp(-(net + bias)), nothing normalised.
  check_activation(ActFunc::Softmax, [](float n, float b) { return ref_exp_s(-n - b); });
  EXPECT_EQ(activation(ActFunc::Softmax, -100.0f, 0.0f), FLT_MAX);
  EXPECT_EQ(activation(ActFunc::Softmax, 100.0f, 0.0f), 0.0f);
  // exp_s's guards: 88.72f lies just above the double 88.72.
  EXPECT_EQ(activation(ActFunc::Logistic, -88.72f, 0.0f), static_cast<float>(1.0 / (1.0 + FLT_MAX)));
  EXPECT_EQ(activation(ActFunc::Logistic, 88.01f, 0.0f), 1.0f);
}

TEST(Activation, TanHFamily) {
  check_activation(ActFunc::TanH, [](float n, float b) {
    const float x = n + b;
    return static_cast<float>(std::tanh(static_cast<double>(x)));
  });
  // Act_TanH_Xdiv2: tanh(x/2) as (e^x - 1)/(e^x + 1) in float, x clipped to ±9.
  const int wrong = check_activation(
      ActFunc::TanHXdiv2,
      [](float n, float b) {
        float x = n + b;
        if (x > 9) x = 9;
        if (x < -9) x = -9;
        const float e = ref_exp_s(x);
        return (e - 1) / (e + 1);
      },
      [](float n, float b) { return static_cast<float>(std::tanh(0.5 * static_cast<double>(n + b))); });
  EXPECT_GT(wrong, 0);
  EXPECT_EQ(activation(ActFunc::TanHXdiv2, 50.0f, 0.0f), activation(ActFunc::TanHXdiv2, 9.0f, 0.0f));
  EXPECT_LT(activation(ActFunc::TanHXdiv2, 50.0f, 0.0f), 1.0f);
}

TEST(Activation, Elliott) {
  // The float sum, then a double quotient.
  const int wrong = check_activation(
      ActFunc::Elliott,
      [](float n, float b) {
        const float s = n + b;
        return static_cast<float>(s <= 0 ? s / (1.0 - s) : s / (1.0 + s));
      },
      [](float n, float b) {
        const float s = n + b;
        return s <= 0 ? s / (1.0f - s) : s / (1.0f + s);
      });
  EXPECT_GT(wrong, 0);
}

TEST(Activation, LinearAndBsb) {
  check_activation(ActFunc::Identity, [](float n, float) { return n; });
  check_activation(ActFunc::IdentityPlusBias, [](float n, float b) { return n + b; });
  check_activation(ActFunc::BSB, [](float n, float b) { return n * b; });
  check_activation(ActFunc::Product, [](float n, float) { return n; });  // net is the product
}

TEST(Activation, SinusAndExponentialTakeTheBiasInTheNet) {
  // The net input already starts from the bias (NetKind::SumFromBias).
  EXPECT_EQ(net_kind(ActFunc::Sinus), NetKind::SumFromBias);
  EXPECT_EQ(net_kind(ActFunc::Exponential), NetKind::SumFromBias);
  const int sin_wrong = check_activation(
      ActFunc::Sinus, [](float n, float) { return static_cast<float>(std::sin(0.1 * n)); },
      [](float n, float) { return std::sin(0.1f * n); });
  EXPECT_GT(sin_wrong, 0);
  // -0.5 * s * s in double, rounded to float for exp_s.
  const int exp_wrong = check_activation(
      ActFunc::Exponential,
      [](float n, float) {
        const double a = -0.5 * n * n;
        return ref_exp_s(static_cast<float>(a));
      },
      [](float n, float) { return static_cast<float>(std::exp(-0.5 * n * n)); });
  EXPECT_GT(exp_wrong, 0);
  EXPECT_EQ(activation(ActFunc::Exponential, 14.0f, 123.0f), 0.0f);  // exp_s's lower guard
}

TEST(Activation, Thresholds) {
  check_activation(ActFunc::Signum, [](float n, float) { return n > 0 ? 1.0f : -1.0f; });
  check_activation(ActFunc::Signum0, [](float n, float) { return n > 0 ? 1.0f : n < 0 ? -1.0f : 0.0f; });
  check_activation(ActFunc::StepFunc, [](float n, float) { return n > 0 ? 1.0f : 0.0f; });
  check_activation(ActFunc::Perceptron, [](float n, float b) { return n >= b ? 1.0f : 0.0f; });
  check_activation(ActFunc::CCThresh, [](float n, float b) { return n >= -b ? 1.0f : 0.0f; });
  check_activation(ActFunc::LessThan0, [](float n, float) { return n >= 0 ? 0.0f : 1.0f; });
  check_activation(ActFunc::AtMost0, [](float n, float) { return n > 0 ? 0.0f : 1.0f; });
  check_activation(ActFunc::AtLeast1, [](float n, float) { return n >= 1 ? 1.0f : 0.0f; });
  check_activation(ActFunc::AtLeast2, [](float n, float) { return n >= 2 ? 1.0f : 0.0f; });
  check_activation(ActFunc::Exactly1, [](float n, float) { return n > 0.8 && n < 1.2 ? 1.0f : 0.0f; });
  // The bias is ignored where it is no threshold; 0 is no sign.
  EXPECT_EQ(activation(ActFunc::Signum, 0.0f, 5.0f), -1.0f);
  EXPECT_EQ(activation(ActFunc::Signum0, -0.0f, 5.0f), 0.0f);
  EXPECT_EQ(activation(ActFunc::Perceptron, 0.5f, 0.5f), 1.0f);
  // Act_exactly_1's limits are doubles: 0.8f and 1.2f both lie just above
  // them, so 0.8f is in and 1.2f out.
  EXPECT_EQ(activation(ActFunc::Exactly1, 0.8f, 0.0f), 1.0f);
  EXPECT_EQ(activation(ActFunc::Exactly1, 1.2f, 0.0f), 0.0f);
  EXPECT_EQ(activation(ActFunc::Exactly1, std::nextafter(0.8f, 0.0f), 0.0f), 0.0f);
}

TEST(Derivative, FromTheActivation) {
  int tanh_wrong = 0, logsym_wrong = 0;
  for (int i = -1000; i <= 1000; ++i) {
    const float a = static_cast<float>(i) * 0.000997f;
    const float logistic_ref = static_cast<float>(a * (1.0 - a));
    EXPECT_EQ(act_bits(derivative(ActFunc::Logistic, a, 0, 0)), act_bits(logistic_ref));
    EXPECT_EQ(act_bits(derivative(ActFunc::LogisticTbl, a, 0, 0)), act_bits(logistic_ref));
    const float square = a * a;
    const float tanh_ref = static_cast<float>(1.0 - square);
    EXPECT_EQ(act_bits(derivative(ActFunc::TanH, a, 0, 0)), act_bits(tanh_ref));
    if (act_bits(static_cast<float>(1.0 - static_cast<double>(a) * a)) != act_bits(tanh_ref)) ++tanh_wrong;
    // SNNS's Act_TanH_Xdiv2 derivative is 1 - a²/2 (in float, then double).
    EXPECT_EQ(act_bits(derivative(ActFunc::TanHXdiv2, a, 0, 0)), act_bits(static_cast<float>(1.0 - square / 2)));
    const float logsym_ref = static_cast<float>(0.25 - square);
    EXPECT_EQ(act_bits(derivative(ActFunc::LogSym, a, 0, 0)), act_bits(logsym_ref));
    if (act_bits(static_cast<float>(0.25 - static_cast<double>(a) * a)) != act_bits(logsym_ref)) ++logsym_wrong;
    float e = a;
    if (e <= 0.0) e = 1.0 + e;
    else e = 1.0 - e;
    EXPECT_EQ(act_bits(derivative(ActFunc::Elliott, a, 0, 0)), act_bits(e * e));
  }
  EXPECT_GT(tanh_wrong, 0);
  EXPECT_GT(logsym_wrong, 0);
}

TEST(Derivative, FromTheNetInputBiasOrDummy) {
  for (int i = -300; i <= 300; ++i) {
    const float s = static_cast<float>(i) * 0.0413f;
    EXPECT_EQ(act_bits(derivative(ActFunc::Sinus, 0.5f, s, 9.0f)),
              act_bits(static_cast<float>(0.1 * std::cos(0.1 * s))));
    const float e = ref_exp_s(static_cast<float>(-0.5 * s * s));
    EXPECT_EQ(act_bits(derivative(ActFunc::Exponential, 0.5f, s, 9.0f)), act_bits(-s * e));
  }
  EXPECT_EQ(derivative(ActFunc::BSB, 0.3f, 2.0f, -1.75f), -1.75f);
  EXPECT_TRUE(derivative_reads_net(ActFunc::Sinus));
  EXPECT_FALSE(derivative_reads_net(ActFunc::TanH));
  for (ActFunc f : {ActFunc::Identity, ActFunc::IdentityPlusBias, ActFunc::Softmax, ActFunc::Signum,
                    ActFunc::Signum0, ActFunc::StepFunc, ActFunc::Perceptron, ActFunc::CCThresh, ActFunc::Product,
                    ActFunc::LessThan0, ActFunc::AtMost0, ActFunc::AtLeast1, ActFunc::AtLeast2, ActFunc::Exactly1})
    EXPECT_EQ(derivative(f, 0.37f, 2.5f, -3.0f), 1.0f) << act_func_name(f);
}

// Act_LogisticTbl's lookup, written out: index = (int)(x * 41.66666667) + 500.
float ref_logistic_tbl(float x) {
  const LogisticTable& t = logistic_table();
  const int index = static_cast<int>(std::trunc(static_cast<double>(x) * 41.66666667)) + 500;
  if (index < 0) return index <= -41 ? 0.0f : t.m[0] * x + t.b[0];
  if (index > 1000) return index >= 1041 ? 1.0f : t.m[1000] * x + t.b[1000];
  return t.m[index] * x + t.b[index];
}

TEST(LogisticTbl, TheLookupAndItsBorders) {
  for (int i = -1500; i <= 1500; ++i) {
    const float x = static_cast<float>(i) * 0.00931f;
    const float b = static_cast<float>(i % 5) * 0.001f;
    EXPECT_EQ(act_bits(activation(ActFunc::LogisticTbl, x, b)), act_bits(ref_logistic_tbl(x + b))) << x << " " << b;
    // make_tbl's stated error bound.
    EXPECT_NEAR(activation(ActFunc::LogisticTbl, x, 0.0f), 1.0 / (1.0 + std::exp(-static_cast<double>(x))),
                7.43e-05);
  }
  const LogisticTable& t = logistic_table();
  // Truncation toward zero: x in (-0.024, 0.024) all use segment 500, which
  // ends at 0, so a small positive x is extrapolated.
  EXPECT_EQ(logistic_tbl(0.01f), t.m[500] * 0.01f + t.b[500]);
  EXPECT_EQ(logistic_tbl(-0.01f), t.m[500] * -0.01f + t.b[500]);
  EXPECT_EQ(logistic_tbl(0.03f), t.m[501] * 0.03f + t.b[501]);
  // The border segments and the constants beyond them.
  EXPECT_EQ(logistic_tbl(-12.5f), t.m[0] * -12.5f + t.b[0]);
  EXPECT_EQ(logistic_tbl(12.5f), t.m[1000] * 12.5f + t.b[1000]);
  // The constant borders start at indices -41 and 1041, where x * scale
  // truncates to -541 and 541: at |x| = 12.984, before the table's ±13.
  EXPECT_EQ(logistic_tbl(-12.99f), 0.0f);
  EXPECT_EQ(logistic_tbl(12.99f), 1.0f);
  EXPECT_EQ(logistic_tbl(-12.98f), t.m[0] * -12.98f + t.b[0]);
  EXPECT_EQ(logistic_tbl(12.98f), t.m[1000] * 12.98f + t.b[1000]);
  // x * scale outside int's range converts to INT_MIN on x86: a huge x of
  // either sign gives 0, NaN too.
  EXPECT_EQ(logistic_tbl(1e9f), 0.0f);
  EXPECT_EQ(logistic_tbl(-1e9f), 0.0f);
  EXPECT_EQ(logistic_tbl(std::nanf("")), 0.0f);
  EXPECT_EQ(logistic_tbl(1e6f), 1.0f);
}

TEST(LogisticTbl, SnnsShippedTable) {
  // Values of SNNS 4.3's kernel/sources/sigmoid.tbl (as the C compiler reads
  // them). m[65], m[405], m[440] and m[498] are among the values its printf
  // rounded down.
  const LogisticTable& t = logistic_table();
  const struct {
    int i;
    float m, b;
  } shipped[] = {{0, 3.8838503e-06f, 5.2750378e-05f},  {1, 6.218459e-06f, 8.0765682e-05f},
                 {65, 2.8889458e-05f, 0.0003308443f},   {405, 0.083363708f, 0.28286221f},
                 {440, 0.15371044f, 0.41288839f},       {498, 0.24977214f, 0.49999137f},
                 {500, 0.249988f, 0.5f},                {1000, 3.8838503e-06f, 0.99994725f}};
  for (const auto& s : shipped) {
    EXPECT_EQ(t.m[s.i], s.m) << s.i;
    EXPECT_EQ(t.b[s.i], s.b) << s.i;
  }
  // The table is symmetric: slopes mirror around segment 500.5.
  for (int i = 2; i <= 999; ++i) EXPECT_EQ(t.m[i], t.m[1001 - i]) << i;
}

TEST(NetInput, EachFunctionsOwnForm) {
  // Units 1, 2 inputs (outputs 0.3, -0.7); output 3 reads both and hidden
  // unit 4, which has no links.
  snns::NetworkFile f;
  auto add = [&](snns::UnitRole role, const char* act) {
    snns::Unit u;
    u.role = role;
    u.act_func = act;
    u.out_func = "Out_Identity";
    f.units.push_back(u);
  };
  add(snns::UnitRole::Input, "Act_Identity");
  add(snns::UnitRole::Input, "Act_Identity");
  add(snns::UnitRole::Output, "Act_Sinus");
  add(snns::UnitRole::Hidden, "Act_Sinus");
  f.units[2].links = {{1, 1.90760016f}, {2, 0.9f}, {4, 1.0f}};
  f.units[2].bias = f.units[3].bias = 0.45f;
  const std::vector<float> out = {0.3f, -0.7f, 0.0f, 2.0f};
  auto net_of = [&](const char* act, int u) {
    f.units[u].act_func = act;
    return net_input(Network::from_file(f, "n.net"), out, u);
  };
  const float w1 = 1.90760016f * 0.3f, w2 = 0.9f * -0.7f, w3 = 1.0f * 2.0f;
  EXPECT_EQ(act_bits(net_of("Act_Logistic", 2)), act_bits(((0.0f + w1) + w2) + w3));
  // From the bias: here (b + w1) + w2 rounds differently from (w1 + w2) + b.
  EXPECT_EQ(act_bits(net_of("Act_Sinus", 2)), act_bits(((0.45f + w1) + w2) + w3));
  EXPECT_NE(act_bits((0.45f + w1) + w2), act_bits(((0.0f + w1) + w2) + 0.45f));
  EXPECT_EQ(act_bits(net_of("Act_Exponential", 2)), act_bits(((0.45f + w1) + w2) + w3));
  EXPECT_EQ(act_bits(net_of("Act_Product", 2)), act_bits(((1.0f * w1) * w2) * w3));
  // The product stops at the first 0.
  f.units[2].links = {{4, 1.0f}, {1, 0.0f}, {2, INFINITY}};  // 0 * inf would be NaN: never formed
  EXPECT_EQ(net_of("Act_Product", 2), 0.0f);
  // No links: the product is 1, the sum from the bias the bias.
  EXPECT_EQ(net_of("Act_Product", 3), 1.0f);
  EXPECT_EQ(net_of("Act_Sinus", 3), 0.45f);
}

TEST(NetInput, DerivativeRecomputesTheNetInput) {
  snns::NetworkFile f;
  for (snns::UnitRole role : {snns::UnitRole::Input, snns::UnitRole::Output}) {
    snns::Unit u;
    u.role = role;
    u.act_func = role == snns::UnitRole::Input ? "Act_Identity" : "Act_Sinus";
    u.out_func = "Out_Identity";
    f.units.push_back(u);
  }
  f.units[1].links = {{1, 2.5f}};
  f.units[1].bias = -0.5f;
  const Network net = Network::from_file(f, "n.net");
  NetState state = net.loaded_state();
  state.out[0] = state.act[0] = 0.8f;
  update_unit(net, state, 1);
  const float s = -0.5f + 2.5f * 0.8f;
  EXPECT_EQ(state.act[1], static_cast<float>(std::sin(0.1 * s)));
  EXPECT_EQ(unit_derivative(net, state, 1), static_cast<float>(0.1 * std::cos(0.1 * s)));
}

TEST(Output, Functions) {
  for (float a : {-2.0f, -1.0f, -0.3f, 0.0f, 0.3f, 0.4999f, 0.5f, 0.9f, 1.0f, 1.5f}) {
    EXPECT_EQ(output(OutFunc::Identity, a), a);
    EXPECT_EQ(output(OutFunc::Clip01, a), a < 0 ? 0.0f : a > 1 ? 1.0f : a);
    EXPECT_EQ(output(OutFunc::Clip11, a), a < -1 ? -1.0f : a > 1 ? 1.0f : a);
    EXPECT_EQ(output(OutFunc::Threshold05, a), a < 0.5f ? 0.0f : 1.0f);
  }
}

TEST(FunctionNames, EveryFunctionBothWays) {
  for (const char* name :
       {"Act_Logistic", "Act_LogisticTbl", "Act_LogSym", "Act_Elliott", "Act_TanH", "Act_TanH_Xdiv2", "Act_Identity",
        "Act_IdentityPlusBias", "Act_BSB", "Act_Sinus", "Act_Exponential", "Act_Softmax", "Act_Signum",
        "Act_Signum0", "Act_StepFunc", "Act_Perceptron", "Act_CC_Thresh", "Act_less_than_0", "Act_at_most_0",
        "Act_at_least_1", "Act_at_least_2", "Act_exactly_1", "Act_Product"})
    EXPECT_STREQ(act_func_name(parse_act_func(name)), name);
  EXPECT_EQ(parse_out_func("Out_Identity"), OutFunc::Identity);
  EXPECT_EQ(parse_out_func("Out_Clip_01"), OutFunc::Clip01);
  EXPECT_EQ(parse_out_func("Out_Clip_11"), OutFunc::Clip11);
  EXPECT_EQ(parse_out_func("Out_Threshold05"), OutFunc::Threshold05);
  // Stateful functions, sites' and other net types' functions, and names
  // SNNS 4.3 does not have are refused by name.
  for (const char* name : {"Act_HystStep", "Act_BAM", "Act_RM", "Act_TD_Logistic", "Act_RBF_Gaussian",
                           "Act_Euclid", "Act_TanHPlusBias", "Act_MinOutPlusWeight", "Act_logistic"}) {
    try {
      parse_act_func(name);
      ADD_FAILURE() << name;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), std::string("activation function not supported: ") + name);
    }
  }
  EXPECT_THROW(parse_out_func("Out_ART2_Noise_PLin"), std::runtime_error);
}

}  // namespace
