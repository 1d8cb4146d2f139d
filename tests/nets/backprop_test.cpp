// The backpropagation family against a slow, obvious restatement of SNNS's
// learn_f.c (per-unit link lists, plain loops), on small random feed-forward
// nets; and BackpropWeightDecay's pruning.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "formats/network_file.h"
#include "lib/nets/backprop.h"
#include "lib/nets/files.h"
#include "lib/nets/random.h"
#include "lib/nets/training.h"
#include "random_patterns.h"

// Named: the suite is compiled as a unity build.
namespace backprop_test {

using namespace nets;

// A layered net as a file: `layers` unit counts (inputs first, outputs
// last), every unit fed by the whole previous layer, plus (shortcuts) every
// output by every input; weights and biases from `seed` in [-1, 1).
snns::NetworkFile layered_file(const std::vector<int>& layers, bool shortcuts, long seed) {
  Drand48 r(seed);
  auto value = [&] { return static_cast<float>(r.drand48() * 2 - 1); };
  const char* acts[] = {"Act_Logistic", "Act_TanH", "Act_Identity"};
  snns::NetworkFile file;
  std::vector<int> first{1};
  for (int n : layers) first.push_back(first.back() + n);
  for (size_t layer = 0; layer < layers.size(); ++layer) {
    for (int k = 0; k < layers[layer]; ++k) {
      snns::Unit u;
      const bool input = layer == 0, output = layer + 1 == layers.size();
      u.role = input ? snns::UnitRole::Input : output ? snns::UnitRole::Output : snns::UnitRole::Hidden;
      u.act_func = output ? "Act_Logistic" : acts[(k + layer) % 3];
      u.out_func = "Out_Identity";
      u.bias = value();
      if (!input)
        for (int s = first[layer - 1]; s < first[layer]; ++s) u.links.push_back({s, value()});
      if (output && shortcuts && layers.size() > 2)
        for (int s = first[0]; s < first[1]; ++s) u.links.push_back({s, value()});
      file.units.push_back(u);
    }
  }
  return file;
}

// The reference: a net as per-unit link lists, processed in the order SNNS's
// topological array gives (inputs, hidden, outputs).
struct Ref {
  struct Link {
    int src;
    float w, change = 0.0f, slope = 0.0f;
  };
  struct Unit {
    Kind kind;
    bool special;
    ActFunc f;
    float bias, act = 0, out = 0, error = 0, change = 0, slope = 0;
    std::vector<Link> in;
  };
  std::vector<Unit> units;
  std::vector<int> inputs, hidden, outputs;

  explicit Ref(const Network& net) : inputs(net.inputs), hidden(net.hidden), outputs(net.outputs) {
    for (int u = 0; u < net.unit_count; ++u) {
      Unit unit{net.kind[u], net.special[u] != 0, net.act_func[u], net.bias[u], 0, 0, 0, 0, 0, {}};
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) unit.in.push_back({net.link_src[l], net.weight[l]});
      units.push_back(unit);
    }
  }

  void forward(const float* x) {
    for (size_t k = 0; k < inputs.size(); ++k) units[inputs[k]].act = units[inputs[k]].out = x[k];
    std::vector<int> rest(hidden);
    rest.insert(rest.end(), outputs.begin(), outputs.end());
    for (int u : rest) {
      float sum = 0.0f;
      for (const Link& l : units[u].in) sum = sum + l.w * units[l.src].out;
      units[u].act = units[u].out = activation(units[u].f, sum, units[u].bias);
      units[u].error = 0.0f;
    }
  }

  enum Rule { Plain, Momentum, Decay, Batch };
  struct Params {
    float eta, mu, flat, decay, min_weight, dmax;
  };

  // One sub-pattern's backward pass; returns its squared error.
  float backward(const float* target, Rule rule, const Params& p) {
    float e = 0.0f;
    auto learn = [&](int u, float error) {
      Unit& unit = units[u];
      float learn_error = unit.special ? 0.0f : p.eta * error;
      const float mu = unit.special ? 0.0f : p.mu;
      switch (rule) {
        case Plain: unit.bias = unit.bias + learn_error; break;
        case Momentum: unit.change = learn_error + mu * unit.change, unit.bias = unit.bias + unit.change; break;
        case Decay: unit.bias = unit.bias + (learn_error - p.decay * unit.bias); break;
        case Batch: unit.slope = unit.slope + error; break;
      }
      for (size_t i = 0; i < unit.in.size(); ++i) {
        Link& l = unit.in[i];
        if (units[l.src].kind == Kind::Hidden) units[l.src].error = units[l.src].error + l.w * error;
        const float out = units[l.src].out;
        switch (rule) {
          case Plain: l.w = l.w + learn_error * out; break;
          case Momentum: l.change = learn_error * out + mu * l.change, l.w = l.w + l.change; break;
          case Decay:
            l.w = l.w + (learn_error * out - p.decay * l.w);
            if (std::fabs(l.w) < p.min_weight) unit.in.erase(unit.in.begin() + i);  // and skip the next one
            break;
          case Batch: l.slope = l.slope + error * out; break;
        }
      }
    };
    for (int k = static_cast<int>(outputs.size()) - 1; k >= 0; --k) {
      Unit& o = units[outputs[k]];
      const float d = target[k] - o.out;
      if (std::fabs(d) <= p.dmax) continue;
      e = e + d * d;
      float deriv = derivative(o.f, o.act, 0.0f, 0.0f);  // the nets here use no function whose derivative reads the net input
      if (rule == Momentum) deriv = deriv + p.flat;
      learn(outputs[k], d * deriv);
    }
    for (int k = static_cast<int>(hidden.size()) - 1; k >= 0; --k) {
      Unit& h = units[hidden[k]];
      float deriv = derivative(h.f, h.act, 0.0f, 0.0f);
      if (rule == Momentum) deriv = deriv + p.flat;
      learn(hidden[k], deriv * h.error);
    }
    return e;
  }

  void batch_step(float eta, int summed) {
    const float step = eta / static_cast<float>(summed);
    for (Unit& u : units) {
      if (!u.special) {
        u.bias = u.bias + u.slope * step;
        for (Link& l : u.in) l.w = l.w + l.slope * step;
      }
      u.slope = 0.0f;
      for (Link& l : u.in) l.slope = 0.0f;
    }
  }

  // One cycle; chunk 0: one batch step at the end.
  float cycle(const PatternData& pats, const std::vector<int>& order, Rule rule, const Params& p, int chunk = 0) {
    float sse = 0.0f;
    int summed = 0;
    for (int q : order) {
      forward(pats.input_of(q));
      sse = sse + backward(pats.target_of(q), rule, p);
      if (rule == Batch && ++summed == chunk) batch_step(p.eta, summed), summed = 0;
    }
    if (rule == Batch && summed > 0) batch_step(p.eta, summed);
    return sse;
  }

  void expect_same(const Network& net) const {
    ASSERT_EQ(static_cast<int>(units.size()), net.unit_count);
    for (int u = 0; u < net.unit_count; ++u) {
      EXPECT_EQ(units[u].bias, net.bias[u]) << "bias " << u;
      ASSERT_EQ(static_cast<int>(units[u].in.size()), net.link_begin[u + 1] - net.link_begin[u]) << "unit " << u;
      for (size_t i = 0; i < units[u].in.size(); ++i) {
        EXPECT_EQ(units[u].in[i].src, net.link_src[net.link_begin[u] + i]);
        EXPECT_EQ(units[u].in[i].w, net.weight[net.link_begin[u] + i]) << "unit " << u << " link " << i;
      }
    }
  }
};

// A fixed shuffled order per cycle, as PatternOrder would hand it over.
std::vector<int> order_of(int count, int cycle) {
  std::vector<int> order(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) order[i] = (i * 7 + cycle * 3) % count;
  return order;
}

struct Shape {
  std::vector<int> layers;
  bool shortcuts;
};
const Shape kShapes[] = {{{3, 4, 2}, false}, {{4, 5, 3, 2}, false}, {{3, 4, 2}, true}, {{5, 3, 4, 3}, true}};

void compare(Ref::Rule rule, const Ref::Params& p, std::unique_ptr<LearningFunction> (*factory)(), int chunk = 0) {
  long seed = 1;
  for (const Shape& shape : kShapes) {
    Network net = Network::from_file(layered_file(shape.layers, shape.shortcuts, seed), "random");
    NetState state = net.loaded_state();
    Ref ref(net);
    PatternData pats = nets_tests::random_patterns(7, shape.layers.front(), shape.layers.back(), seed + 100, 0.0f);
    auto lf = factory();
    for (int c = 0; c < 5; ++c) {
      const auto order = order_of(pats.count, c);
      const float ours = lf->train_cycle(net, state, pats, order);
      EXPECT_EQ(ours, ref.cycle(pats, order, rule, p, chunk)) << "shape " << seed << " cycle " << c;
    }
    ref.expect_same(net);
    ++seed;
  }
}

TEST(Backprop, StdMatchesReference) {
  compare(Ref::Plain, {0.7f, 0, 0, 0, 0, 0.05f}, [] { return make_backprop({0.7f, 0.05f}); });
}

TEST(Backprop, MomentumMatchesReference) {
  compare(Ref::Momentum, {0.4f, 0.6f, 0.1f, 0, 0, 0.0f}, [] { return make_backprop_momentum({0.4f, 0.6f, 0.1f, 0.0f}); });
}

TEST(Backprop, WeightDecayMatchesReference) {
  compare(Ref::Decay, {0.3f, 0, 0, 0.01f, 0.0f, 0.1f}, [] { return make_backprop_weight_decay({0.3f, 0.01f, 0.0f, 0.1f}); });
}

TEST(Backprop, BatchMatchesReference) {
  compare(Ref::Batch, {0.9f, 0, 0, 0, 0, 0.02f}, [] { return make_backprop_batch({0.9f, 0.02f}); });
}

TEST(Backprop, ChunkMatchesReference) {
  compare(Ref::Batch, {0.9f, 0, 0, 0, 0, 0.0f}, [] { return make_backprop_chunk({0.9f, 0.0f, 3.0f}); }, 3);
}

// Chunk size 1 (and sizes below 1, as (int) p3 makes them) is online batch.
TEST(Backprop, ChunkSizeBelowOneUpdatesEverySubPattern) {
  EXPECT_EQ(BackpropChunk::chunk_size(0.0f), 1);
  EXPECT_EQ(BackpropChunk::chunk_size(-3.0f), 1);
  EXPECT_EQ(BackpropChunk::chunk_size(2.9f), 2);
  EXPECT_EQ(BackpropChunk::chunk_size(1e10f), 1);
  EXPECT_EQ(BackpropChunk::chunk_size(std::nanf("")), 1);
  compare(Ref::Batch, {0.9f, 0, 0, 0, 0, 0.0f}, [] { return make_backprop_chunk({0.9f, 0.0f, 0.5f}); }, 1);
}

// The momentum terms start from 0 again after initNet().
TEST(Backprop, MomentumRestartsAfterInit) {
  Network net = Network::from_file(layered_file({3, 4, 2}, false, 5), "random");
  PatternData pats = nets_tests::random_patterns(4, 3, 2, 9, 0.0f);
  const auto order = order_of(pats.count, 0);
  auto run = [&](bool init_between) {
    Network n = net;
    NetState s = n.loaded_state();
    auto lf = make_backprop_momentum({0.5f, 0.9f, 0.0f, 0.0f});
    lf->train_cycle(n, s, pats, order);
    n = net;
    s = n.loaded_state();
    if (init_between) lf->network_initialised();
    lf->train_cycle(n, s, pats, order);
    return n.weight;
  };
  Network fresh = net;
  NetState s = fresh.loaded_state();
  make_backprop_momentum({0.5f, 0.9f, 0.0f, 0.0f})->train_cycle(fresh, s, pats, order);
  EXPECT_EQ(run(true), fresh.weight);
  EXPECT_NE(run(false), fresh.weight);
}

TEST(Backprop, TestFunctionsUseTheirTolerance) {
  Network net = Network::from_file(layered_file({3, 4, 2}, false, 2), "random");
  PatternData pats = nets_tests::random_patterns(6, 3, 2, 4, 0.0f);
  const auto order = order_of(pats.count, 1);
  NetState s = net.loaded_state();
  const float all = backprop_test_error(net, s, pats, order, -1.0f);
  EXPECT_GT(all, backprop_test_error(net, s, pats, order, 0.3f));
  // Each function's own tolerance: p2, or p4 for momentum and weight decay.
  EXPECT_EQ(make_backprop({1.0f, 0.3f})->test(net, s, pats, order), backprop_test_error(net, s, pats, order, 0.3f));
  EXPECT_EQ(make_backprop_batch({1.0f, 0.3f})->test(net, s, pats, order), backprop_test_error(net, s, pats, order, 0.3f));
  EXPECT_EQ(make_backprop_chunk({1.0f, 0.3f, 2})->test(net, s, pats, order),
            backprop_test_error(net, s, pats, order, 0.3f));
  EXPECT_EQ(make_backprop_momentum({1.0f, 0.5f, 0.1f, 0.3f})->test(net, s, pats, order),
            backprop_test_error(net, s, pats, order, 0.3f));
  EXPECT_EQ(make_backprop_weight_decay({1.0f, 0.5f, 0.1f, 0.3f})->test(net, s, pats, order),
            backprop_test_error(net, s, pats, order, 0.3f));
  EXPECT_EQ(make_backprop({})->test(net, s, pats, order), backprop_test_error(net, s, pats, order, 0.0f));
}

TEST(Backprop, RefusesBadInput) {
  EXPECT_THROW(make_backprop({1, 2, 3}), std::runtime_error);
  EXPECT_THROW(make_backprop_momentum({1, 2, 3, 4, 5}), std::runtime_error);
  Network net = Network::from_file(layered_file({3, 4, 2}, false, 2), "random");
  NetState s = net.loaded_state();
  PatternData wrong = nets_tests::random_patterns(3, 2, 2, 4, 0.0f);
  EXPECT_THROW(make_backprop({1.0f})->train_cycle(net, s, wrong, {0, 1, 2}), std::runtime_error);
  PatternData pats = nets_tests::random_patterns(3, 3, 2, 4, 0.0f);
  EXPECT_THROW(make_backprop({1.0f})->train_cycle(net, s, pats, {0, 3}), std::runtime_error);
}

// Pruning: the file of a 2-2-1 net whose links into the hidden unit 3 are
// (from 1) tiny, (from 2) tiny, and the rest large.
snns::NetworkFile prunable_file(float w13, float w23) {
  snns::NetworkFile file = layered_file({2, 2, 1}, false, 3);
  file.units[2].links = {{1, w13}, {2, w23}};
  file.units[3].links = {{1, 0.8f}, {2, -0.9f}};
  file.units[4].links = {{3, 0.7f}, {4, -0.6f}};
  return file;
}

std::string unit_lines(const std::string& net_text) {
  const size_t at = net_text.find("unit definition section");
  return net_text.substr(at);
}

TEST(BackpropPruning, LinkBelowMinimumWeightDisappearsAndTheNetStillTrains) {
  LoadedNet loaded;
  loaded.file = prunable_file(0.001f, 0.5f);
  loaded.net = Network::from_file(loaded.file, "prunable");
  Network net = loaded.net;
  NetState state = net.loaded_state();
  PatternData pats = nets_tests::random_patterns(1, 2, 1, 1, 0.0f);
  Ref ref(net);
  auto lf = make_backprop_weight_decay({0.1f, 0.01f, 0.01f, 0.0f});
  const Ref::Params p{0.1f, 0, 0, 0.01f, 0.01f, 0.0f};
  EXPECT_EQ(lf->train_cycle(net, state, pats, {0}), ref.cycle(pats, {0}, Ref::Decay, p));
  ASSERT_EQ(net.link_count(), 5);
  ref.expect_same(net);
  const std::string text = net_text(loaded, net, state);
  EXPECT_NE(text.find("no. of connections : 5"), std::string::npos) << text;
  // The saved file loads and trains on, as the reference does.
  LoadedNet reloaded = load_net(text, "pruned");
  EXPECT_EQ(reloaded.net.link_count(), 5);
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(lf->train_cycle(net, state, pats, {0}), ref.cycle(pats, {0}, Ref::Decay, p));
  ref.expect_same(net);
}

// SNNS's loop goes on from the link after a pruned one: that link is not
// updated (nor checked) for this sub-pattern.
TEST(BackpropPruning, TheLinkAfterAPrunedOneIsSkipped) {
  Network net = Network::from_file(prunable_file(0.001f, 0.002f), "prunable");
  NetState state = net.loaded_state();
  PatternData pats = nets_tests::random_patterns(2, 2, 1, 1, 0.0f);
  auto lf = make_backprop_weight_decay({0.1f, 0.01f, 0.01f, 0.0f});
  lf->train_cycle(net, state, pats, {0});
  // Unit 3 lost the link from 1; the one from 2 is untouched, below the minimum.
  ASSERT_EQ(net.link_begin[3] - net.link_begin[2], 1);
  EXPECT_EQ(net.link_src[net.link_begin[2]], 1);
  EXPECT_EQ(net.weight[net.link_begin[2]], 0.002f);
}

// A hidden unit left without incoming links goes; its output times each
// outgoing weight moves into the successor's bias, and the file loses it.
TEST(BackpropPruning, HiddenUnitWithoutInputsIsRemoved) {
  LoadedNet loaded;
  loaded.file = prunable_file(0.001f, 0.002f);
  loaded.net = Network::from_file(loaded.file, "prunable");
  Network net = loaded.net;
  NetState state = net.loaded_state();
  PatternData pats = nets_tests::random_patterns(2, 2, 1, 1, 0.0f);
  auto lf = make_backprop_weight_decay({0.1f, 0.01f, 0.01f, 0.0f});
  lf->train_cycle(net, state, pats, {0});  // prunes 1->3, skips 2->3
  ASSERT_EQ(net.unit_count, 5);
  Network before = net;
  lf->train_cycle(net, state, pats, {1});  // prunes 2->3: unit 3 has no inputs
  ASSERT_EQ(net.unit_count, 4);
  EXPECT_EQ(net.hidden, std::vector<int>{2});
  EXPECT_EQ(net.outputs, std::vector<int>{3});
  // Recompute the output's bias from the state before the second cycle: one
  // decay step on the output unit, then unit 3's share.
  Ref ref(before);
  ref.cycle(pats, {1}, Ref::Decay, {0.1f, 0, 0, 0.01f, 0.01f, 0.0f});
  const float act3 = activation(before.act_func[2], 0.0f, ref.units[2].bias);
  EXPECT_EQ(net.bias[3], ref.units[4].bias + act3 * ref.units[4].in[0].w);
  const std::string text = net_text(loaded, net, state);
  EXPECT_NE(text.find("no. of units : 4"), std::string::npos) << text;
  LoadedNet reloaded = load_net(text, "pruned");
  EXPECT_EQ(reloaded.net.unit_count, 4);
  EXPECT_EQ(reloaded.net.link_count(), 3);
}

}  // namespace backprop_test
