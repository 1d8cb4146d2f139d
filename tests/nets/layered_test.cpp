// The layered fast path (layered.h) against the plain per-pattern loops:
// Std_Backpropagation and BackpropMomentum with reference = true
// (backprop.cpp's online_cycle) and ff_gradient (the batch functions' sums),
// bit for bit, on random layered nets: one and two hidden layers, Logistic,
// TanH and Identity units, sources in file or reversed order, first layers
// with receptive fields, with and without momentum, flat spot and dmax;
// both builds of the kernels. Nets it must refuse keep the plain loop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>

#include "lib/nets/backprop.h"
#include "lib/nets/exact_logistic.h"
#include "lib/nets/ff_gradient.h"
#include "lib/nets/files.h"
#include "lib/nets/layered.h"
#include "lib/nets/quickprop.h"
#include "lib/nets/random.h"
#include "lib/nets/rprop.h"
#include "lib/nets/scg.h"
#include "nets/random_patterns.h"
#include "support/test_support.h"

namespace layered_test {

using namespace nets;

std::uint32_t bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

struct Shape {
  int inputs = 7;
  std::vector<int> hidden = {5};
  int outputs = 3;
  ActFunc hidden_act = ActFunc::Logistic;
  ActFunc output_act = ActFunc::Logistic;
  bool reversed = true;       // sources from the last unit of the layer before to the first (SNNS's memory order)
  int receptive = 0;          // > 0: each first-layer unit reads this many inputs of its own
  bool shortcuts = false;     // outputs also read the inputs
  int special_hidden = -1;    // a hidden unit marked special
  float weight_scale = 1.0f;  // larger: units driven into saturation
};

Network layered_net(const Shape& shape, long seed) {
  Drand48 r(seed);
  Network net;
  std::vector<std::vector<int>> layers;
  int u = 0;
  auto layer = [&](int n, Kind kind) {
    layers.emplace_back();
    for (int i = 0; i < n; ++i) layers.back().push_back(u++), net.kind.push_back(kind);
  };
  layer(shape.inputs, Kind::Input);
  for (int h : shape.hidden) layer(h, Kind::Hidden);
  layer(shape.outputs, Kind::Output);
  net.unit_count = u;
  net.special.assign(u, 0);
  net.out_func.assign(u, OutFunc::Identity);
  net.act_func.assign(u, shape.hidden_act);
  for (int i : layers.front()) net.act_func[i] = ActFunc::Identity;
  for (int o : layers.back()) net.act_func[o] = shape.output_act;
  net.initial_act.assign(u, 0.0f);
  net.file_act.assign(u, 0.0f);
  for (int i = 0; i < u; ++i) net.bias.push_back(static_cast<float>(r.drand48() - 0.5));
  net.link_begin.assign(u + 1, 0);
  for (size_t k = 1; k < layers.size(); ++k)
    for (int v : layers[k]) {
      net.link_begin[v] = static_cast<int>(net.link_src.size());
      std::vector<int> sources = layers[k - 1];
      if (k == 1 && shape.receptive > 0) {
        // A random subset of the inputs, in a random order.
        for (int i = static_cast<int>(sources.size()) - 1; i > 0; --i)
          std::swap(sources[i], sources[static_cast<int>(r.drand48() * (i + 1))]);
        sources.resize(static_cast<size_t>(shape.receptive));
      } else if (shape.reversed) {
        std::reverse(sources.begin(), sources.end());
      }
      if (shape.shortcuts && k + 1 == layers.size()) sources.insert(sources.end(), layers[0].begin(), layers[0].end());
      for (int s : sources) {
        net.link_src.push_back(s);
        net.weight.push_back(static_cast<float>((r.drand48() * 2.0 - 1.0) * shape.weight_scale));
      }
    }
  net.link_begin[u] = static_cast<int>(net.link_src.size());
  net.inputs = layers.front();
  for (size_t k = 1; k + 1 < layers.size(); ++k) net.hidden.insert(net.hidden.end(), layers[k].begin(), layers[k].end());
  net.outputs = layers.back();
  if (shape.special_hidden >= 0) net.special[net.hidden[shape.special_hidden]] = 1;
  return net;
}

NetState zero_state(const Network& net) {
  return NetState{std::vector<float>(net.unit_count, 0.0f), std::vector<float>(net.unit_count, 0.0f)};
}

std::vector<int> shuffled(int count, long seed) {
  std::vector<int> order(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) order[i] = i;
  Drand48 r(seed);
  for (int i = count - 1; i > 0; --i) std::swap(order[i], order[static_cast<int>(r.drand48() * (i + 1))]);
  return order;
}

void expect_same(const Network& a, const NetState& sa, const Network& b, const NetState& sb, const std::string& what) {
  for (size_t i = 0; i < a.bias.size(); ++i) ASSERT_EQ(bits(a.bias[i]), bits(b.bias[i])) << what << " bias " << i;
  for (size_t i = 0; i < a.weight.size(); ++i) ASSERT_EQ(bits(a.weight[i]), bits(b.weight[i])) << what << " weight " << i;
  for (size_t i = 0; i < sa.act.size(); ++i) {
    ASSERT_EQ(bits(sa.act[i]), bits(sb.act[i])) << what << " act " << i;
    ASSERT_EQ(bits(sa.out[i]), bits(sb.out[i])) << what << " out " << i;
  }
}

// Trains two copies of the net, one with the fast path and one with the
// plain loop, and compares everything after every cycle.
template <class Function, class Options>
void compare_online(const Shape& shape, const Options& options, long seed, int cycles = 6) {
  const Network start = layered_net(shape, seed);
  std::string why;
  ASSERT_TRUE(LayeredNet::plan(start, &why)) << why;
  const PatternData patterns = nets_tests::random_patterns(23, shape.inputs, shape.outputs, seed + 1, 0.0f);
  Network fast_net = start, plain_net = start;
  NetState fast_state = zero_state(start), plain_state = zero_state(start);
  Function plain(options, true), fast(options);
  for (int c = 0; c < cycles; ++c) {
    const std::vector<int> order = shuffled(patterns.count, seed + 10 + c);
    const float e_plain = plain.train_cycle(plain_net, plain_state, patterns, order);
    const float e_fast = fast.train_cycle(fast_net, fast_state, patterns, order);
    ASSERT_EQ(bits(e_plain), bits(e_fast)) << "SSE, cycle " << c;
    expect_same(plain_net, plain_state, fast_net, fast_state, "cycle " + std::to_string(c));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// The plan on its own, with a given kernel build, against the plain function.
void compare_rule(const Shape& shape, const OnlineRule& rule, long seed, bool portable) {
  const Network start = layered_net(shape, seed);
  std::unique_ptr<LayeredNet> plan = LayeredNet::plan(start, nullptr, portable);
  ASSERT_TRUE(plan);
  const PatternData patterns = nets_tests::random_patterns(19, shape.inputs, shape.outputs, seed + 2, 0.0f);
  Network fast_net = start, plain_net = start;
  NetState fast_state = zero_state(start), plain_state = zero_state(start);
  std::vector<float> change(static_cast<size_t>(start.parameter_count()), 0.0f);
  std::unique_ptr<LearningFunction> plain;
  if (rule.momentum)
    plain = std::make_unique<BackpropMomentum>(
        BackpropMomentumOptions{rule.eta, rule.mu, rule.flat_spot, rule.dmax}, true);
  else
    plain = std::make_unique<Backprop>(BackpropOptions{rule.eta, rule.dmax}, true);
  for (int c = 0; c < 5; ++c) {
    const std::vector<int> order = shuffled(patterns.count, seed + 20 + c);
    const float e_plain = plain->train_cycle(plain_net, plain_state, patterns, order);
    const float e_fast = plan->online_cycle(fast_net, fast_state, patterns, order, rule, change.data());
    ASSERT_EQ(bits(e_plain), bits(e_fast)) << "SSE, cycle " << c;
    expect_same(plain_net, plain_state, fast_net, fast_state, "cycle " + std::to_string(c));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

std::vector<Shape> shapes() {
  std::vector<Shape> list;
  list.push_back(Shape{});                                                         // 7-5-3 Logistic, reversed sources
  Shape file_order;
  file_order.reversed = false;
  list.push_back(file_order);
  Shape two;
  two.inputs = 19, two.hidden = {21, 17}, two.outputs = 18;  // two hidden layers, several vectors and padding
  list.push_back(two);
  Shape tanh = two;
  tanh.hidden_act = ActFunc::TanH, tanh.output_act = ActFunc::Identity;
  list.push_back(tanh);
  Shape fields;
  fields.inputs = 30, fields.hidden = {20}, fields.outputs = 9, fields.receptive = 6;  // font's shape, small
  list.push_back(fields);
  Shape fields2 = fields;
  fields2.hidden = {20, 7}, fields2.hidden_act = ActFunc::TanH;
  list.push_back(fields2);
  Shape wide;
  wide.inputs = 40, wide.hidden = {70}, wide.outputs = 33, wide.weight_scale = 4.0f;  // saturated units
  list.push_back(wide);
  return list;
}

TEST(Layered, BackpropMatchesThePlainLoop) {
  long seed = 100;
  for (const Shape& shape : shapes())
    for (float dmax : {0.0f, 0.1f}) {
      SCOPED_TRACE("shape " + std::to_string(seed) + " dmax " + std::to_string(dmax));
      compare_online<Backprop>(shape, BackpropOptions{0.7f, dmax}, seed++);
      if (HasFatalFailure()) return;
    }
}

TEST(Layered, BackpropMomentumMatchesThePlainLoop) {
  long seed = 200;
  for (const Shape& shape : shapes())
    for (const BackpropMomentumOptions& o : {BackpropMomentumOptions{0.2f, 0.9f, 0.1f, 0.0f},
                                             BackpropMomentumOptions{0.5f, 0.5f, 0.0f, 0.15f}}) {
      SCOPED_TRACE("shape " + std::to_string(seed));
      compare_online<BackpropMomentum>(shape, o, seed++);
      if (HasFatalFailure()) return;
    }
}

TEST(Layered, BothKernelBuildsMatchThePlainLoop) {
  long seed = 300;
  for (bool portable : {true, false}) {
    if (!portable && !layered_avx512()) continue;
    for (const Shape& shape : shapes())
      for (const OnlineRule& rule : {OnlineRule{0.6f, 0.0f}, OnlineRule{0.3f, 0.05f, true, 0.8f, 0.1f}}) {
        SCOPED_TRACE(std::string(portable ? "portable" : "avx512") + " shape " + std::to_string(seed));
        compare_rule(shape, rule, seed++, portable);
        if (HasFatalFailure()) return;
      }
  }
}

TEST(Layered, GradientMatchesFfGradient) {
  long seed = 400;
  for (bool portable : {true, false}) {
    if (!portable && !layered_avx512()) continue;
    for (const Shape& shape : shapes())
      for (const FfGradientRule& rule : {FfGradientRule{}, FfGradientRule{0.1f, true, false},
                                         FfGradientRule{0.0f, false, true}}) {
        SCOPED_TRACE(std::string(portable ? "portable" : "avx512") + " shape " + std::to_string(seed));
        const Network net = layered_net(shape, seed);
        const PatternData patterns = nets_tests::random_patterns(17, shape.inputs, shape.outputs, seed + 3, 0.0f);
        std::unique_ptr<LayeredNet> plan = LayeredNet::plan(net, nullptr, portable);
        ASSERT_TRUE(plan);
        // Slopes summed onto earlier values, over two calls, as Rprop keeps them.
        std::vector<float> plain(static_cast<size_t>(net.parameter_count())), fast;
        Drand48 r(seed);
        for (float& g : plain) g = static_cast<float>(r.drand48() - 0.5);
        fast = plain;
        NetState plain_state = zero_state(net), fast_state = zero_state(net);
        std::vector<float> acc;
        for (int c = 0; c < 2; ++c) {
          const std::vector<int> order = shuffled(patterns.count, seed + c);
          const float e_plain = ff_gradient(net, plain_state, patterns, order, rule, plain.data(), acc);
          const float e_fast = plan->gradient(net, fast_state, patterns, order,
                                              GradientRule{rule.dmax, rule.prime_offset, rule.plus}, fast.data());
          ASSERT_EQ(bits(e_plain), bits(e_fast));
        }
        // Which operand's not-a-number a product or sum passes on is the
        // compiler's choice (it commutes them freely), so a not-a-number matches
        // any other; every number, and the sign of every zero, must match.
        for (size_t i = 0; i < plain.size(); ++i) {
          if (!(std::isnan(plain[i]) && std::isnan(fast[i]))) {
            ASSERT_EQ(bits(plain[i]), bits(fast[i])) << "slope " << i << ", dmax " << rule.dmax;
          }
        }
        for (int u = 0; u < net.unit_count; ++u) ASSERT_EQ(bits(plain_state.out[u]), bits(fast_state.out[u]));
        ++seed;
      }
  }
}

TEST(Layered, RefusesNetsThatAreNotLayered) {
  std::string why;
  Shape shortcut;
  shortcut.shortcuts = true;
  EXPECT_FALSE(LayeredNet::plan(layered_net(shortcut, 1), &why));
  EXPECT_NE(why.find("layer"), std::string::npos) << why;
  Shape special;
  special.special_hidden = 2;
  EXPECT_FALSE(LayeredNet::plan(layered_net(special, 2), &why));
  EXPECT_NE(why.find("special"), std::string::npos) << why;
  Network clipped = layered_net(Shape{}, 3);
  clipped.out_func[clipped.outputs[0]] = OutFunc::Clip01;
  EXPECT_FALSE(LayeredNet::plan(clipped, &why));
  EXPECT_NE(why.find("Out_Identity"), std::string::npos) << why;
  // Units of one layer with different link counts.
  Shape fields;
  fields.inputs = 10, fields.receptive = 4;
  Network uneven = layered_net(fields, 4);
  const int u = uneven.hidden[0];
  uneven.link_src.erase(uneven.link_src.begin() + uneven.link_begin[u]);
  uneven.weight.erase(uneven.weight.begin() + uneven.link_begin[u]);
  for (int v = u + 1; v <= uneven.unit_count; ++v) --uneven.link_begin[v];
  EXPECT_FALSE(LayeredNet::plan(uneven, &why));
  EXPECT_NE(why.find("numbers of links"), std::string::npos) << why;
  // And the learning functions train them with the plain loop: the same as the reference.
  for (const Shape& s : {shortcut, special}) {
    const Network start = layered_net(s, 5);
    const PatternData patterns = nets_tests::random_patterns(9, s.inputs, s.outputs, 6, 0.0f);
    Network a = start, b = start;
    NetState sa = zero_state(start), sb = zero_state(start);
    BackpropMomentum fast(BackpropMomentumOptions{0.3f, 0.6f, 0.1f, 0.0f}), plain(BackpropMomentumOptions{0.3f, 0.6f, 0.1f, 0.0f}, true);
    for (int c = 0; c < 3; ++c) {
      const std::vector<int> order = shuffled(patterns.count, c);
      EXPECT_EQ(bits(fast.train_cycle(a, sa, patterns, order)), bits(plain.train_cycle(b, sb, patterns, order)));
    }
    expect_same(b, sb, a, sa, "refused net");
  }
}

TEST(Layered, PlanIsRemadeWhenTheNetChanges) {
  // A net whose structure changes between cycles (as pruning does) is
  // planned again: the results stay the plain loop's.
  Shape s;
  s.inputs = 12, s.hidden = {9}, s.outputs = 4;
  Network a = layered_net(s, 7);
  std::unique_ptr<LayeredNet> plan = LayeredNet::plan(a);
  ASSERT_TRUE(plan);
  EXPECT_TRUE(plan->fits(a));
  EXPECT_EQ(plan->summary(), "12 inputs -> 9 (12 links each, dense) -> 4 (9 links each, dense)");
  Network changed = a;
  changed.act_func[changed.outputs[1]] = ActFunc::TanH;
  EXPECT_FALSE(plan->fits(changed));
}

TEST(Layered, ExactLogisticMatchesLibm) {
  std::vector<float> net, bias;
  Drand48 r(9);
  for (int i = 0; i < 200000; ++i) {
    const double scale = std::pow(10.0, r.drand48() * 4 - 2);  // 0.01 .. 100
    net.push_back(static_cast<float>((r.drand48() * 2 - 1) * scale));
    bias.push_back(static_cast<float>(r.drand48() - 0.5));
  }
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  // SNNS's guards and their neighbours, zeros, denormal results, not-numbers.
  for (float x : {88.0f, -88.0f, 88.72f, -88.72f, 87.5f, -87.5f, 88.0001f, 87.9999f, 103.0f, -103.0f, 0.0f, -0.0f,
                  1e-30f, -1e-30f, 1e-45f, inf, -inf, nan}) {
    for (float b : {0.0f, -0.0f}) net.push_back(x), bias.push_back(b);
  }
  const int n = static_cast<int>(net.size());
  std::vector<float> want(n), got(n);
  for (int i = 0; i < n; ++i) want[i] = logistic(net[i], bias[i]);
  auto check = [&](const char* which) {
    for (int i = 0; i < n; ++i)
      ASSERT_EQ(bits(want[i]), bits(got[i])) << which << ": logistic(" << net[i] << ", " << bias[i] << ")";
  };
  logistic_exact_portable(net.data(), bias.data(), got.data(), n);
  check("portable");
  // One bias for a whole row (a unit over many patterns).
  for (float b : {0.0f, -0.0f, 0.37f}) {
    for (int i = 0; i < n; ++i) want[i] = logistic(net[i], b);
    logistic_exact_portable(net.data(), b, got.data(), n);
    check("portable row");
    if (layered_avx512()) {
      logistic_exact_avx512(net.data(), b, got.data(), n);
      check("avx512 row");
    }
  }
  for (int i = 0; i < n; ++i) want[i] = logistic(net[i], bias[i]);
  if (layered_avx512()) {
    logistic_exact_avx512(net.data(), bias.data(), got.data(), n);
    check("avx512");
    // Every length up to two vectors (the masked tail).
    for (int len = 0; len < 33; ++len) {
      std::fill(got.begin(), got.end(), 7.0f);
      logistic_exact_avx512(net.data(), bias.data(), got.data(), len);
      for (int i = 0; i < len; ++i) ASSERT_EQ(bits(want[i]), bits(got[i]));
      ASSERT_EQ(got[len], 7.0f);
    }
  }
}

// --- One lane per sub-pattern (layered_batch.h) ---------------------------

// The batch rules as the four functions sum them.
std::vector<FfGradientRule> batch_rules() {
  return {FfGradientRule{},                   // Rprop
          FfGradientRule{0.1f, true, false},  // Quickprop with a tolerance
          FfGradientRule{0.0f, false, true},  // BackpropBatch
          FfGradientRule{0.2f, false, true}}; // SCG with a tolerance
}

// Orders of several kinds: shuffled, the same again (the chunks' cache), a
// subset with repeats, file order.
std::vector<std::vector<int>> orders(int count, long seed) {
  std::vector<std::vector<int>> list{shuffled(count, seed), shuffled(count, seed)};
  std::vector<int> some;
  Drand48 r(seed);
  for (int i = 0; i < count / 2 + 1; ++i) some.push_back(static_cast<int>(r.drand48() * count));
  list.push_back(some);
  list.push_back(shuffled(count, seed + 1));
  std::vector<int> file(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) file[i] = i;
  list.push_back(file);
  return list;
}

TEST(PatternLanes, TakenForDenseNetsOnly) {
  for (const Shape& shape : shapes()) {
    std::unique_ptr<LayeredNet> plan = LayeredNet::plan(layered_net(shape, 1));
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan->pattern_lanes(), shape.receptive == 0) << plan->summary();
    plan->use_unit_lanes();
    EXPECT_FALSE(plan->pattern_lanes());
  }
}

// Slopes, errors and the last state against ff_gradient, over several calls
// summing onto random earlier slopes; pattern counts of one chunk or
// several, full or not; both builds; the unit-lane kernel beside it.
TEST(PatternLanes, MatchFfGradient) {
  long seed = 700;
  for (bool portable : {true, false}) {
    if (!portable && !layered_avx512()) continue;
    for (const Shape& shape : shapes()) {
      if (shape.receptive > 0) continue;
      for (int count : {1, 17, 64, 65, 150})
        for (const FfGradientRule& rule : batch_rules()) {
          SCOPED_TRACE(std::string(portable ? "portable" : "avx512") + " seed " + std::to_string(seed) + " count " +
                       std::to_string(count) + " dmax " + std::to_string(rule.dmax));
          const Network net = layered_net(shape, seed);
          PatternData patterns = nets_tests::random_patterns(count, shape.inputs, shape.outputs, seed + 3, 0.0f);
          std::unique_ptr<LayeredNet> lanes = LayeredNet::plan(net, nullptr, portable);
          std::unique_ptr<LayeredNet> units = LayeredNet::plan(net, nullptr, portable);
          ASSERT_TRUE(lanes && lanes->pattern_lanes());
          units->use_unit_lanes();
          std::vector<float> plain(static_cast<size_t>(net.parameter_count()));
          Drand48 r(seed);
          for (float& g : plain) g = static_cast<float>(r.drand48() - 0.5);
          std::vector<float> fast = plain, by_unit = plain, acc;
          NetState plain_state = zero_state(net), fast_state = zero_state(net), unit_state = zero_state(net);
          const GradientRule g{rule.dmax, rule.prime_offset, rule.plus};
          int call = 0;
          for (const std::vector<int>& order : orders(count, seed)) {
            // A value changed in place (to -0 where it was 0): the cached chunks must not be used.
            if (call++ == 2) patterns.input[0] = patterns.input[0] == 0.0f ? -0.0f : patterns.input[0] * 0.5f;
            const float e_plain = ff_gradient(net, plain_state, patterns, order, rule, plain.data(), acc);
            const float e_fast = lanes->gradient(net, fast_state, patterns, order, g, fast.data());
            const float e_unit = units->gradient(net, unit_state, patterns, order, g, by_unit.data());
            ASSERT_EQ(bits(e_plain), bits(e_fast)) << "call " << call;
            ASSERT_EQ(bits(e_plain), bits(e_unit)) << "call " << call;
            for (size_t i = 0; i < plain.size(); ++i) {
              ASSERT_EQ(bits(plain[i]), bits(fast[i])) << "slope " << i << ", call " << call;
              ASSERT_EQ(bits(plain[i]), bits(by_unit[i])) << "slope " << i << ", call " << call;
            }
            for (int u = 0; u < net.unit_count; ++u) {
              ASSERT_EQ(bits(plain_state.act[u]), bits(fast_state.act[u])) << "unit " << u;
              ASSERT_EQ(bits(plain_state.out[u]), bits(fast_state.out[u])) << "unit " << u;
            }
          }
          ++seed;
        }
    }
  }
}

// An output error of exactly 0 (targets equal to the outputs' 0.5 when every
// weight and bias is 0), negative zeros in the slopes, a not-a-number input
// (its pattern's slopes and error not numbers, the others' numbers).
TEST(PatternLanes, ZerosAndNotNumbers) {
  Shape shape;
  Network net = layered_net(shape, 3);
  std::fill(net.weight.begin(), net.weight.end(), 0.0f);
  std::fill(net.bias.begin(), net.bias.end(), 0.0f);
  PatternData patterns = nets_tests::random_patterns(20, shape.inputs, shape.outputs, 4, 0.0f);
  for (int p = 0; p < 10; ++p)
    for (int k = 0; k < shape.outputs; ++k) patterns.target[p * shape.outputs + k] = 0.5f;
  patterns.input[15 * shape.inputs + 2] = std::numeric_limits<float>::quiet_NaN();
  for (const FfGradientRule& rule : batch_rules()) {
    std::vector<float> plain(static_cast<size_t>(net.parameter_count()), -0.0f), fast = plain, acc;
    NetState plain_state = zero_state(net), fast_state = zero_state(net);
    std::unique_ptr<LayeredNet> plan = LayeredNet::plan(net);
    const std::vector<int> order = shuffled(patterns.count, 5);
    const float e_plain = ff_gradient(net, plain_state, patterns, order, rule, plain.data(), acc);
    const float e_fast = plan->gradient(net, fast_state, patterns, order, GradientRule{rule.dmax, rule.prime_offset, rule.plus},
                                        fast.data());
    ASSERT_EQ(bits(e_plain), bits(e_fast));
    // Which operand's not-a-number a product or sum passes on is the
    // compiler's choice (it commutes them freely), so a not-a-number matches
    // any other; every number, and the sign of every zero, must match.
    for (size_t i = 0; i < plain.size(); ++i) {
      if (!(std::isnan(plain[i]) && std::isnan(fast[i]))) {
        ASSERT_EQ(bits(plain[i]), bits(fast[i])) << "slope " << i << ", dmax " << rule.dmax;
      }
    }
  }
}

// rprop_steps against rprop_step, element by element: every branch, the
// clamps, zero slopes and steps, not-numbers, fixed parameters; lengths
// with and without a scalar tail.
TEST(RpropSteps, MatchRpropStep) {
  Drand48 r(11);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int n = 16 * 7 + 5;
  std::vector<float> value(n), g(n), s(n), delta(n);
  const float picks[] = {0.0f, -0.0f, 1.0f, -1.0f, 1e-7f, -3e-3f, nan};
  for (int i = 0; i < n; ++i) {
    value[i] = static_cast<float>(r.drand48() * 4 - 2);
    g[i] = r.drand48() < 0.3 ? picks[static_cast<int>(r.drand48() * 7)] : static_cast<float>(r.drand48() - 0.5);
    s[i] = r.drand48() < 0.3 ? picks[static_cast<int>(r.drand48() * 6)] : static_cast<float>(r.drand48() - 0.5);
    const double d = r.drand48();
    delta[i] = d < 0.2 ? static_cast<float>(1e-6) : d < 0.3 ? 1.9e-6f : d < 0.4 ? 49.9f : d < 0.5 ? 2.1e-6f
                                                                                  : static_cast<float>(r.drand48());
  }
  for (bool portable : {true, false}) {
    if (!portable && !layered_avx512()) continue;
    for (float lambda : {0.0f, 1e-4f})
      for (bool fixed : {false, true})
        for (int len : {n, 16, 5}) {
          std::vector<float> v1 = value, g1 = g, s1 = s, d1 = delta;
          std::vector<float> v2 = value, g2 = g, s2 = s, d2 = delta;
          for (int i = 0; i < len; ++i) {
            const float step = rprop_step(v1[i], g1[i], s1[i], d1[i], lambda, 50.0f);
            if (!fixed) v1[i] = v1[i] + step;
          }
          rprop_steps(v2.data(), g2.data(), s2.data(), d2.data(), len, lambda, 50.0f, fixed, portable);
          for (int i = 0; i < n; ++i) {
            ASSERT_EQ(bits(v1[i]), bits(v2[i])) << "value " << i;
            ASSERT_EQ(bits(g1[i]), bits(g2[i])) << "slope " << i;
            ASSERT_EQ(bits(s1[i]), bits(s2[i])) << "step " << i;
            ASSERT_EQ(bits(d1[i]), bits(d2[i])) << "update value " << i;
          }
        }
  }
}

// The four batch functions with their fast paths against their plain loops
// (reference), several cycles over shuffled orders, everything compared.
template <class Function, class Options>
void compare_batch(const Network& start, const PatternData& patterns, const Options& options, long seed,
                   int cycles) {
  Network fast_net = start, plain_net = start;
  NetState fast_state = zero_state(start), plain_state = zero_state(start);
  Function plain(options, true), fast(options);
  for (int c = 0; c < cycles; ++c) {
    const std::vector<int> order = shuffled(patterns.count, seed + c);
    const float e_plain = plain.train_cycle(plain_net, plain_state, patterns, order);
    const float e_fast = fast.train_cycle(fast_net, fast_state, patterns, order);
    ASSERT_EQ(bits(e_plain), bits(e_fast)) << "SSE, cycle " << c;
    expect_same(plain_net, plain_state, fast_net, fast_state, "cycle " + std::to_string(c));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(PatternLanes, BatchFunctionsMatchTheirPlainLoops) {
  long seed = 900;
  for (const Shape& shape : shapes()) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Network net = layered_net(shape, seed);
    const PatternData patterns = nets_tests::random_patterns(70, shape.inputs, shape.outputs, seed + 1, 0.0f);
    compare_batch<RpropFunction>(net, patterns, FfRpropOptions{0.1f, 50.0f, 4.0f}, seed, 8);
    compare_batch<RpropFunction>(net, patterns, FfRpropOptions{0.05f, 0.2f, 0.0f}, seed, 8);
    compare_batch<QuickpropFunction>(net, patterns, FfQuickpropOptions{0.2f, 1.75f, 1e-4f, 0.05f}, seed, 8);
    compare_batch<ScgFunction>(net, patterns, ScgOptions{0.0f, 0.1f, 0.0f, 0.0f}, seed, 8);
    compare_batch<BackpropBatch>(net, patterns, BackpropOptions{0.5f, 0.05f}, seed, 8);
    if (HasFatalFailure()) return;
    ++seed;
  }
}

// letters (TIMINGS.md's Rprop program): the fast path and the plain loop
// over 300 cycles in file order, as snns-train runs it.
TEST(PatternLanes, LettersRpropMatchesThePlainLoop) {
  REQUIRE_SHARED();
  const LoadedNet loaded = load_net(test_support::read_file(test_support::shared_path("snns-corpus/letters_untrained.net")),
                                    "letters_untrained.net");
  const PatternData patterns =
      load_patterns(test_support::read_file(test_support::shared_path("snns-corpus/letters.pat")), "letters.pat");
  ASSERT_TRUE(LayeredNet::plan(loaded.net)->pattern_lanes());
  Network fast_net = loaded.net, plain_net = loaded.net;
  NetState fast_state = loaded.net.loaded_state(), plain_state = fast_state;
  RpropFunction plain(FfRpropOptions{0.1f, 50.0f, 4.0f}, true), fast(FfRpropOptions{0.1f, 50.0f, 4.0f});
  std::vector<int> order(static_cast<size_t>(patterns.count));
  for (int i = 0; i < patterns.count; ++i) order[i] = i;
  for (int c = 0; c < 300; ++c) {
    ASSERT_EQ(bits(plain.train_cycle(plain_net, plain_state, patterns, order)),
              bits(fast.train_cycle(fast_net, fast_state, patterns, order)))
        << "cycle " << c;
  }
  expect_same(plain_net, plain_state, fast_net, fast_state, "letters");
}

}  // namespace layered_test
