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
#include "lib/nets/layered.h"
#include "lib/nets/random.h"
#include "nets/random_patterns.h"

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
        for (size_t i = 0; i < plain.size(); ++i) ASSERT_EQ(bits(plain[i]), bits(fast[i])) << "slope " << i;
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

}  // namespace layered_test
