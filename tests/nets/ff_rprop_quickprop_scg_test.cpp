// Rprop, Quickprop and SCG for feed-forward nets against slow, obvious
// transliterations of SNNS's learn_f.c and scaled_conj_grad.c written here:
// units and links as structs with SNNS's value_a/b/c fields, every loop
// spelled out. Random nets with one and two hidden layers, shortcut links
// and a special unit; weights compared bit for bit.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

#include "lib/nets/quickprop.h"
#include "lib/nets/random.h"
#include "lib/nets/rprop.h"
#include "lib/nets/scg.h"
#include "nets/random_patterns.h"

namespace {

using namespace nets;

// --- Random feed-forward nets ----------------------------------------------

struct FfShape {
  int inputs = 4;
  std::vector<int> hidden = {5};
  int outputs = 3;
  bool shortcuts = false;    // every layer also fed by the inputs
  ActFunc hidden_act = ActFunc::Logistic;
  ActFunc output_act = ActFunc::Logistic;
  int special_hidden = -1;   // index among the hidden units made special, or -1
};

// Units numbered inputs, hidden layers, outputs; a unit's links in memory
// order come from the previous layer's units from the last to the first
// (then, with shortcuts, the inputs likewise), as SNNS reverses file order.
Network ff_random_net(const FfShape& shape, long seed) {
  Drand48 r(seed);
  Network net;
  std::vector<std::vector<int>> layers;
  int u = 0;
  auto layer = [&](int n, Kind kind) {
    std::vector<int> ids;
    for (int i = 0; i < n; ++i) {
      ids.push_back(u++);
      net.kind.push_back(kind);
    }
    layers.push_back(ids);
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
  // Units come layer by layer in number order, so each unit's range starts
  // where the previous one's ended (inputs have none).
  net.link_begin.assign(u + 1, 0);
  for (size_t k = 1; k < layers.size(); ++k)
    for (int v : layers[k]) {
      net.link_begin[v] = static_cast<int>(net.link_src.size());
      std::vector<int> sources(layers[k - 1].rbegin(), layers[k - 1].rend());
      if (shape.shortcuts && k > 1) sources.insert(sources.end(), layers[0].rbegin(), layers[0].rend());
      for (int s : sources) {
        net.link_src.push_back(s);
        net.weight.push_back(static_cast<float>(r.drand48() * 2.0 - 1.0));
      }
    }
  net.link_begin[u] = static_cast<int>(net.link_src.size());
  net.inputs = layers.front();
  for (size_t k = 1; k + 1 < layers.size(); ++k) net.hidden.insert(net.hidden.end(), layers[k].begin(), layers[k].end());
  net.outputs = layers.back();
  if (shape.special_hidden >= 0) net.special[net.hidden[shape.special_hidden]] = 1;
  return net;
}

NetState ff_zero_state(const Network& net) {
  return NetState{std::vector<float>(net.unit_count, 0.0f), std::vector<float>(net.unit_count, 0.0f)};
}

// A fixed shuffle, so the tests see that the given order is used.
std::vector<int> ff_order(int count, long seed) {
  std::vector<int> order(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) order[i] = i;
  Drand48 r(seed);
  for (int i = count - 1; i > 0; --i) std::swap(order[i], order[static_cast<int>(r.drand48() * (i + 1))]);
  return order;
}

std::uint32_t ff_bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

void expect_same_parameters(const Network& a, const Network& b, const std::string& what) {
  ASSERT_EQ(a.bias.size(), b.bias.size());
  ASSERT_EQ(a.weight.size(), b.weight.size());
  for (size_t i = 0; i < a.bias.size(); ++i) EXPECT_EQ(ff_bits(a.bias[i]), ff_bits(b.bias[i])) << what << " bias " << i;
  for (size_t i = 0; i < a.weight.size(); ++i)
    EXPECT_EQ(ff_bits(a.weight[i]), ff_bits(b.weight[i])) << what << " weight " << i;
}

// --- SNNS's kernel structures, spelled out -----------------------------------

struct RefLink {
  int to;  // the source unit, as SNNS's link->to
  float weight;
  float value_a = 0, value_b = 0, value_c = 0;
};
struct RefUnit {
  Kind kind;
  bool special;
  ActFunc act_func;
  OutFunc out_func;
  float bias, act = 0, output = 0, aux = 0;
  float value_a = 0, value_b = 0, value_c = 0;
  std::vector<RefLink> links;
};
struct RefNet {
  std::vector<RefUnit> units;
  std::vector<int> inputs, hidden, outputs;

  explicit RefNet(const Network& net) : inputs(net.inputs), hidden(net.hidden), outputs(net.outputs) {
    for (int u = 0; u < net.unit_count; ++u) {
      RefUnit unit{net.kind[u], net.special[u] != 0, net.act_func[u], net.out_func[u], net.bias[u], 0, 0, 0, 0, 0, 0, {}};
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) unit.links.push_back({net.link_src[l], net.weight[l]});
      units.push_back(unit);
    }
  }
  void copy_to(Network& net) const {
    for (int u = 0; u < net.unit_count; ++u) {
      net.bias[u] = units[u].bias;
      for (size_t k = 0; k < units[u].links.size(); ++k) net.weight[net.link_begin[u] + k] = units[u].links[k].weight;
    }
  }

  // propagateNetForward.
  void forward(const float* in) {
    for (size_t k = 0; k < inputs.size(); ++k) {
      RefUnit& i = units[inputs[k]];
      i.act = in[k];
      i.output = output(i.out_func, i.act);
    }
    auto update = [&](int u) {
      RefUnit& unit = units[u];
      unit.aux = 0.0f;
      float sum = 0.0f;
      for (const RefLink& l : unit.links) sum += l.weight * units[l.to].output;
      unit.act = activation(unit.act_func, sum, unit.bias);
      unit.output = output(unit.out_func, unit.act);
    };
    for (int h : hidden) update(h);
    for (int o : outputs) update(o);
  }
  float deriv(const RefUnit& u) const { return derivative(u.act_func, u.act, 0.0f, 0.0f); }  // no function here reads the net input
};

// propagateNetBackwardRprop (offset false, into value_c, no tolerance),
// propagateNetBackwardQuickprop (offset true, value_c, tolerance) and
// propagateNetBackwardBatch (value_a with +error, tolerance).
enum class RefPass { Rprop, Quickprop, Batch };
float ref_backward(RefNet& net, const float* target, RefPass pass, float dmax) {
  float sum_error = 0.0f;
  for (size_t k = net.outputs.size(); k-- > 0;) {
    RefUnit& u = net.units[net.outputs[k]];
    const float devit = target[k] - u.output;
    if (pass != RefPass::Rprop && std::fabs(devit) <= dmax) continue;
    sum_error += devit * devit;
    float error;
    if (pass == RefPass::Quickprop) error = static_cast<float>(devit * (net.deriv(u) + 0.1));
    else error = devit * net.deriv(u);
    if (pass == RefPass::Batch) u.value_a += error;
    else u.value_c += -error;
    for (RefLink& l : u.links) {
      if (pass == RefPass::Batch) l.value_a += error * net.units[l.to].output;
      else l.value_c += -error * net.units[l.to].output;
      net.units[l.to].aux += l.weight * error;
    }
  }
  for (size_t k = net.hidden.size(); k-- > 0;) {
    RefUnit& u = net.units[net.hidden[k]];
    float error;
    if (pass == RefPass::Quickprop) error = static_cast<float>((net.deriv(u) + 0.1) * u.aux);
    else error = net.deriv(u) * u.aux;
    if (pass == RefPass::Batch) u.value_a += error;
    else u.value_c += -error;
    for (RefLink& l : u.links) {
      if (net.units[l.to].kind == Kind::Hidden) net.units[l.to].aux += l.weight * error;
      if (pass == RefPass::Batch) l.value_a += error * net.units[l.to].output;
      else l.value_c += -error * net.units[l.to].output;
    }
  }
  return sum_error;
}

float ref_epoch(RefNet& net, const PatternData& patterns, const std::vector<int>& order, RefPass pass, float dmax) {
  float error = 0.0f;
  for (int p : order) {
    net.forward(patterns.input_of(p));
    error += ref_backward(net, patterns.target_of(p), pass, dmax);
  }
  return error;
}

// LEARN_rprop with initializeRprop and MODI_rprop.
struct RefRprop {
  float update_value, maxeps, wd;
  bool init = true;
  RefRprop(float p1, float p2, float p3) {
    update_value = p1 == 0.0f ? 0.001f : p1;
    maxeps = p2 == 0.0f ? 2.0f : p2;
    if (update_value > maxeps) update_value = maxeps;
    wd = p3 == 0.0f ? 0.0f : static_cast<float>(std::pow(10.0, -static_cast<double>(p3)));
  }
  static void modi(float& v, float& a, float& b, float& c, bool special, float maxeps, float wd) {
    c += wd * v;
    const float direction = b * c;
    if (direction < 0.0f) {
      a = static_cast<float>(a * 1.2);
      if (a > maxeps) a = maxeps;
      b = c < 0.0f ? a : -a;
    } else if (direction > 0.0f) {
      b = 0;
      a = static_cast<float>(a * 0.5);
      if (a < 1e-6) a = static_cast<float>(1e-6);
    } else {
      if (c < 0.0f) b = a;
      else if (c > 0.0f) b = -a;
    }
    if (!special) v += b;
    c = 0.0f;
  }
  float cycle(RefNet& net, const PatternData& patterns, const std::vector<int>& order) {
    if (init)
      for (RefUnit& u : net.units) {
        u.value_a = update_value, u.value_b = 0, u.value_c = 0;
        for (RefLink& l : u.links) l.value_a = update_value, l.value_b = 0, l.value_c = 0;
      }
    init = false;
    const float error = ref_epoch(net, patterns, order, RefPass::Rprop, 0.0f);
    std::vector<int> trained(net.hidden);
    trained.insert(trained.end(), net.outputs.begin(), net.outputs.end());
    for (int id : trained) {
      RefUnit& u = net.units[id];
      modi(u.bias, u.value_a, u.value_b, u.value_c, u.special, maxeps, wd);
      for (RefLink& l : u.links) modi(l.weight, l.value_a, l.value_b, l.value_c, u.special, maxeps, wd);
    }
    return error;
  }
};

// LEARN_quickprop with MODI_quickprop.
struct RefQuickprop {
  float eta, max_factor, decay, dmax;
  static void modi(float& v, float& a, float& b, float& c, float eta, float mu, float shfac, float decay) {
    double deltaw = 0.0;
    if (a > 0.0f) {
      if (c < 0.0f) deltaw += eta * (-c);
      if (c <= shfac * b) deltaw += mu * a;
      else deltaw += c / (b - c) * a;
    } else if (a < 0.0f) {
      if (c > 0.0f) deltaw += eta * (-c);
      if (c >= shfac * b) deltaw += mu * a;
      else deltaw += c / (b - c) * a;
    } else {
      deltaw += eta * (-c);
    }
    v += deltaw;
    a = static_cast<float>(deltaw);
    b = c;
    c = decay * v;
  }
  float cycle(RefNet& net, const PatternData& patterns, const std::vector<int>& order) {
    const float error = ref_epoch(net, patterns, order, RefPass::Quickprop, dmax);
    const float shfac = static_cast<float>(max_factor / (1.0 + max_factor));
    std::vector<int> trained(net.hidden);
    trained.insert(trained.end(), net.outputs.begin(), net.outputs.end());
    for (int id : trained) {
      RefUnit& u = net.units[id];
      if (u.special) {
        u.value_a = u.value_b = u.value_c = 0;
        for (RefLink& l : u.links) l.value_a = l.value_b = l.value_c = 0;
        continue;
      }
      modi(u.bias, u.value_a, u.value_b, u.value_c, eta, max_factor, shfac, decay);
      for (RefLink& l : u.links) modi(l.weight, l.value_a, l.value_b, l.value_c, eta, max_factor, shfac, decay);
    }
    return error;
  }
};

// LEARN_SCG, its static variables as members.
struct RefScg {
  float sigma_1, lambda_1, dmax, tolerance;
  bool start_scg = true;
  int k = 0, restart_scg = 0, stop_scg = 0, success = 0, count_under_tol = 0;
  float delta = 0, norm_of_p_2 = 0, lambda = 0, lambda_bar = 0, current_error = 0, old_error = 0, norm_of_rk = 0;
  std::vector<float*> weights, scg_gradient;
  std::vector<float> old_gradient, p, r, old_weights, step;
  int restarts = 0, rejected = 0;  // for the tests' coverage

  RefScg(float p1, float p2, float p3, float p4) : dmax(p3) {
    sigma_1 = p1 == 0.0f ? static_cast<float>(1E-4) : p1;
    lambda_1 = p2 == 0.0f ? static_cast<float>(1E-6) : p2;
    tolerance = p4 == 0.0f ? static_cast<float>(1E-8) : p4;
  }
  static float product(const std::vector<float>& x, const std::vector<float>& y) {
    float sum = 0;
    for (size_t i = 0; i < x.size(); ++i) sum += x[i] * y[i];
    return sum;
  }
  float compute_gradient(RefNet& net, const PatternData& patterns, const std::vector<int>& order) {
    for (RefUnit& u : net.units) {
      u.value_a = 0;
      for (RefLink& l : u.links) l.value_a = 0;
    }
    const float error = ref_epoch(net, patterns, order, RefPass::Batch, dmax);
    for (float* g : scg_gradient) *g = static_cast<float>(-2.0 * *g);
    return error;
  }
  float cycle(RefNet& net, const PatternData& patterns, const std::vector<int>& order) {
    if (start_scg) {
      weights.clear();
      scg_gradient.clear();
      for (RefUnit& u : net.units)
        if (u.kind != Kind::Input && !u.special) {
          scg_gradient.push_back(&u.value_a);
          weights.push_back(&u.bias);
          for (RefLink& l : u.links) {
            scg_gradient.push_back(&l.value_a);
            weights.push_back(&l.weight);
          }
        }
      for (auto* v : {&old_gradient, &p, &r, &old_weights, &step}) v->assign(weights.size(), 0.0f);
    }
    const size_t n = weights.size();
    if (start_scg || restart_scg) {
      lambda = lambda_1, lambda_bar = 0.0, success = 1, k = 1, restart_scg = 0, count_under_tol = 0;
    }
    if (start_scg) {
      current_error = compute_gradient(net, patterns, order);
      for (size_t i = 0; i < n; i++) {
        p[i] = -*scg_gradient[i];
        r[i] = p[i];
      }
      norm_of_rk = std::sqrt(static_cast<double>(product(r, r)));
      start_scg = false;
      stop_scg = 0;
    }
    if (stop_scg) return current_error;
    if (success) {
      norm_of_p_2 = product(p, p);
      if (norm_of_p_2 <= tolerance * tolerance) {
        stop_scg = 1;
        k++;
        return current_error;
      }
      const float sigma = sigma_1 / std::sqrt(static_cast<double>(norm_of_p_2));
      for (size_t i = 0; i < n; i++) old_gradient[i] = *scg_gradient[i], old_weights[i] = *weights[i];
      old_error = current_error;
      for (size_t i = 0; i < n; i++) *weights[i] += sigma * p[i];
      current_error = compute_gradient(net, patterns, order);
      for (size_t i = 0; i < n; i++) step[i] = (*scg_gradient[i] - old_gradient[i]) / sigma;
      delta = product(p, step);
    }
    delta += (lambda - lambda_bar) * norm_of_p_2;
    if (delta <= 0) {
      lambda_bar = 2.0 * (lambda - delta / norm_of_p_2);
      delta = -delta + lambda * norm_of_p_2;
      lambda = lambda_bar;
    }
    const float mu = product(p, r);
    const float alpha = mu / delta;
    for (size_t i = 0; i < n; i++) *weights[i] = old_weights[i] + alpha * p[i];
    current_error = compute_gradient(net, patterns, order);
    const float grand_delta = 2.0 * delta * (old_error - current_error) / (mu * mu);
    int under_tolerance;
    if (grand_delta >= 0) {
      float r_sum = 0.0;
      // C's fabs takes and returns double.
      under_tolerance = 2.0 * std::fabs(static_cast<double>(old_error - current_error)) <=
                        tolerance * (std::fabs(static_cast<double>(old_error)) +
                                     std::fabs(static_cast<double>(current_error)) + 1E-10);
      norm_of_rk = std::sqrt(static_cast<double>(product(r, r)));
      for (size_t i = 0; i < n; i++) {
        const float tmp = -1.0 * *scg_gradient[i];
        r_sum += tmp * r[i];
        r[i] = tmp;
      }
      lambda_bar = 0;
      success = 1;
      if (static_cast<size_t>(k) >= n) {
        restart_scg = 1;
        ++restarts;
        for (size_t i = 0; i < n; i++) p[i] = r[i];
      } else {
        const float beta = (product(r, r) - r_sum) / mu;
        for (size_t i = 0; i < n; i++) p[i] = r[i] + beta * p[i];
        restart_scg = 0;
      }
      if (grand_delta >= 0.75) lambda = lambda / 4.0;
    } else {
      under_tolerance = 0;
      ++rejected;
      for (size_t i = 0; i < n; i++) *weights[i] = old_weights[i];
      current_error = old_error;
      lambda_bar = lambda;
      success = 0;
    }
    if (grand_delta < 0.25) lambda = lambda + delta * (1 - grand_delta) / norm_of_p_2;
    if (lambda > FLT_MAX) lambda = FLT_MAX;
    if (under_tolerance) count_under_tol++;
    else count_under_tol = 0;
    stop_scg = (count_under_tol > 2) || (norm_of_rk <= tolerance);
    if (stop_scg) count_under_tol = 0;
    k++;
    return current_error;
  }
};

// --- The workloads ------------------------------------------------------------

struct FfCase {
  const char* name;
  FfShape shape;
};

std::vector<FfCase> ff_cases() {
  std::vector<FfCase> cases(4);
  cases[0].name = "one hidden layer";
  cases[1].name = "two TanH hidden layers, Identity outputs";
  cases[1].shape.inputs = 5;
  cases[1].shape.hidden = {4, 3};
  cases[1].shape.outputs = 2;
  cases[1].shape.hidden_act = ActFunc::TanH;
  cases[1].shape.output_act = ActFunc::Identity;
  cases[2].name = "shortcut links, a special hidden unit";
  cases[2].shape.inputs = 6;
  cases[2].shape.hidden = {5};
  cases[2].shape.outputs = 2;
  cases[2].shape.shortcuts = true;
  cases[2].shape.special_hidden = 1;
  cases[3].name = "two hidden layers with shortcuts";
  cases[3].shape.hidden = {3, 3};
  cases[3].shape.shortcuts = true;
  return cases;
}

TEST(FfRprop, MatchesSnnsLoopsBitForBit) {
  for (const FfCase& c : ff_cases())
    for (float decay : {0.0f, 3.0f}) {
      Network net = ff_random_net(c.shape, 11);
      RefNet ref(net);
      const PatternData patterns = nets_tests::random_patterns(9, c.shape.inputs, c.shape.outputs, 5, 0.0f);
      RpropFunction fn(FfRpropOptions::from_snns({0.05f, 5.0f, decay}));
      RefRprop reference(0.05f, 5.0f, decay);
      NetState state = ff_zero_state(net);
      for (int cycle = 0; cycle < 8; ++cycle) {
        const std::vector<int> order = ff_order(patterns.count, 100 + cycle);
        const float e = fn.train_cycle(net, state, patterns, order);
        const float expected = reference.cycle(ref, patterns, order);
        EXPECT_EQ(ff_bits(e), ff_bits(expected)) << c.name << " cycle " << cycle;
      }
      Network expected = net;
      ref.copy_to(expected);
      expect_same_parameters(net, expected, std::string(c.name) + (decay ? " with decay" : ""));
      // Training moved the parameters (a special unit's stayed).
      const Network start = ff_random_net(c.shape, 11);
      EXPECT_NE(start.weight, net.weight) << c.name;
      if (c.shape.special_hidden >= 0) {
        const int s = net.hidden[c.shape.special_hidden];
        EXPECT_EQ(net.bias[s], start.bias[s]);
        EXPECT_EQ(net.weight[net.link_begin[s]], start.weight[start.link_begin[s]]);
      }
    }
}

TEST(FfQuickprop, MatchesSnnsLoopsBitForBit) {
  for (const FfCase& c : ff_cases()) {
    Network net = ff_random_net(c.shape, 12);
    RefNet ref(net);
    const PatternData patterns = nets_tests::random_patterns(10, c.shape.inputs, c.shape.outputs, 6, 0.0f);
    QuickpropFunction fn(FfQuickpropOptions::from_snns({0.2f, 1.75f, 1e-4f, 0.05f}));
    RefQuickprop reference{0.2f, 1.75f, 1e-4f, 0.05f};
    NetState state = ff_zero_state(net);
    for (int cycle = 0; cycle < 8; ++cycle) {
      const std::vector<int> order = ff_order(patterns.count, 200 + cycle);
      const float e = fn.train_cycle(net, state, patterns, order);
      EXPECT_EQ(ff_bits(e), ff_bits(reference.cycle(ref, patterns, order))) << c.name << " cycle " << cycle;
    }
    Network expected = net;
    ref.copy_to(expected);
    expect_same_parameters(net, expected, c.name);
    EXPECT_NE(ff_random_net(c.shape, 12).weight, net.weight) << c.name;
  }
}

TEST(FfScg, MatchesSnnsLoopsBitForBit) {
  int restarts = 0, rejected = 0;
  for (const FfCase& c : ff_cases())
    for (float dmax : {0.0f, 0.1f}) {
      Network net = ff_random_net(c.shape, 13);
      RefNet ref(net);
      const PatternData patterns = nets_tests::random_patterns(8, c.shape.inputs, c.shape.outputs, 7, 0.0f);
      ScgFunction fn(ScgOptions::from_snns({0.0f, 0.0f, dmax, 0.0f}));
      RefScg reference(0.0f, 0.0f, dmax, 0.0f);
      NetState state = ff_zero_state(net);
      // Enough iterations for restarts (k reaches the vector's size) and
      // rejected steps.
      for (int cycle = 0; cycle < 60; ++cycle) {
        const std::vector<int> order = ff_order(patterns.count, 300 + cycle);
        const float e = fn.train_cycle(net, state, patterns, order);
        EXPECT_EQ(ff_bits(e), ff_bits(reference.cycle(ref, patterns, order))) << c.name << " cycle " << cycle;
        EXPECT_EQ(fn.converged(), reference.stop_scg != 0) << c.name << " cycle " << cycle;
      }
      Network expected = net;
      ref.copy_to(expected);
      expect_same_parameters(net, expected, c.name);
      restarts += reference.restarts;
      rejected += reference.rejected;
    }
  EXPECT_GT(restarts, 0);
  EXPECT_GT(rejected, 0);
}

// SCG's criterion: once met, trainNet() returns the same error and changes
// nothing, as LEARN_SCG does.
TEST(FfScg, StopsAtItsCriterionAndThenChangesNothing) {
  FfShape shape;
  shape.inputs = 2;
  shape.hidden = {2};
  shape.outputs = 1;
  Network net = ff_random_net(shape, 21);
  const PatternData patterns = nets_tests::random_patterns(4, 2, 1, 9, 0.0f);
  std::vector<int> order = {0, 1, 2, 3};
  // A coarse tolerance makes the criterion come within a few hundred steps.
  ScgFunction fn(ScgOptions::from_snns({0.0f, 0.0f, 0.0f, 1e-3f}));
  RefNet ref(net);
  RefScg reference(0.0f, 0.0f, 0.0f, 1e-3f);
  NetState state = ff_zero_state(net);
  int cycles = 0;
  float last = 0;
  while (!fn.converged() && cycles < 2000) {
    last = fn.train_cycle(net, state, patterns, order);
    EXPECT_EQ(ff_bits(last), ff_bits(reference.cycle(ref, patterns, order)));
    ++cycles;
  }
  ASSERT_TRUE(fn.converged()) << "no stop in 2000 cycles";
  EXPECT_TRUE(reference.stop_scg);
  const Network stopped = net;
  const NetState stopped_state = state;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ff_bits(fn.train_cycle(net, state, patterns, order)), ff_bits(last));
  EXPECT_EQ(net.weight, stopped.weight);
  EXPECT_EQ(net.bias, stopped.bias);
  EXPECT_EQ(state.act, stopped_state.act);
  // initNet() starts SCG again (near the minimum it may stop again soon).
  fn.network_initialised();
  reference.start_scg = true;
  EXPECT_FALSE(fn.converged());
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(ff_bits(fn.train_cycle(net, state, patterns, order)), ff_bits(reference.cycle(ref, patterns, order)));
    EXPECT_EQ(fn.converged(), reference.stop_scg != 0);
  }
}

// testNet() before the first trainNet(): the kernel clears the init flags;
// Rprop then never initialises its update values (all 0: no learning, as
// with JE_Rprop), SCG starts anyway (TEST_SCG keeps "net modified").
TEST(FfFlags, TestBeforeTrainingDisablesRpropOnly) {
  FfShape shape;
  const PatternData patterns = nets_tests::random_patterns(6, 4, 3, 4, 0.0f);
  const std::vector<int> order = ff_order(6, 1);
  const Network start = ff_random_net(shape, 31);
  {
    Network net = start;
    NetState state = ff_zero_state(net);
    RpropFunction fn(FfRpropOptions::from_snns({0.1f, 50.0f}));
    const float tested = fn.test(net, state, patterns, order);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(ff_bits(fn.train_cycle(net, state, patterns, order)), ff_bits(tested));
    EXPECT_EQ(net.weight, start.weight);
    fn.network_initialised();
    fn.train_cycle(net, state, patterns, order);
    EXPECT_NE(net.weight, start.weight);
  }
  {
    Network net = start;
    NetState state = ff_zero_state(net);
    ScgFunction fn(ScgOptions::from_snns({0, 0, 0, 0}));
    fn.test(net, state, patterns, order);
    fn.train_cycle(net, state, patterns, order);
    EXPECT_NE(net.weight, start.weight);
  }
}

// The test functions: TEST_rprop counts every output, Quickprop's
// (TEST_backpropMomentum) skips those within p4, SCG's (TEST_backprop)
// within p2 as given. Neither changes weights.
TEST(FfTest, ErrorsWithEachFunctionsTolerance) {
  FfShape shape;
  const Network net = ff_random_net(shape, 41);
  const PatternData patterns = nets_tests::random_patterns(7, 4, 3, 8, 0.0f);
  const std::vector<int> order = ff_order(7, 2);
  auto error_within = [&](float dmax) {
    RefNet ref(net);
    float sum = 0;
    for (int p : order) {
      ref.forward(patterns.input_of(p));
      float e = 0;
      for (size_t k = net.outputs.size(); k-- > 0;) {
        const float d = patterns.target_of(p)[k] - ref.units[net.outputs[k]].output;
        if (std::fabs(d) > dmax) e += d * d;
      }
      sum += e;
    }
    return sum;
  };
  NetState state = ff_zero_state(net);
  RpropFunction rprop(FfRpropOptions::from_snns({0.1f, 50.0f, 4.0f}));
  EXPECT_EQ(ff_bits(rprop.test(net, state, patterns, order)), ff_bits(error_within(-1.0f)));
  QuickpropFunction quickprop(FfQuickpropOptions::from_snns({0.1f, 2.0f, 0.0f, 0.3f}));
  EXPECT_EQ(ff_bits(quickprop.test(net, state, patterns, order)), ff_bits(error_within(0.3f)));
  ScgFunction scg(ScgOptions::from_snns({0.0f, 0.25f, 0.0f, 0.0f}));
  EXPECT_EQ(ff_bits(scg.test(net, state, patterns, order)), ff_bits(error_within(0.25f)));
  EXPECT_NE(error_within(0.3f), error_within(-1.0f));
}

TEST(FfOptions, PositionalParametersAndBadInput) {
  const FfRpropOptions r = FfRpropOptions::from_snns({0.1f, 50.0f});
  EXPECT_EQ(r.delta0, 0.1f);
  EXPECT_EQ(r.delta_max, 50.0f);
  EXPECT_EQ(r.decay_exponent, 0.0f);
  const FfQuickpropOptions q = FfQuickpropOptions::from_snns({0.1f, 2.0f, 0.0001f, 0.1f});
  EXPECT_EQ(q.decay, 0.0001f);
  EXPECT_EQ(q.dmax, 0.1f);
  const ScgOptions s = ScgOptions::from_snns({});
  EXPECT_EQ(s.tolerance, 0.0f);
  try {
    make_rprop({1, 2, 3, 4});
    FAIL() << "no error for 4 Rprop parameters";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "Rprop takes at most 3 parameters, got 4");
  }
  EXPECT_THROW(make_quickprop({1, 2, 3, 4, 5}), std::runtime_error);
  EXPECT_THROW(make_scg({1, 2, 3, 4, 5}), std::runtime_error);

  FfShape shape;
  Network net = ff_random_net(shape, 51);
  NetState state = ff_zero_state(net);
  const PatternData wrong = nets_tests::random_patterns(3, 5, 3, 1, 0.0f);
  auto fn = make_scg({});
  try {
    fn->train_cycle(net, state, wrong, {0, 1, 2});
    FAIL() << "no error for patterns of the wrong size";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "SCG: the patterns have 5 inputs and 3 outputs, the net 4 and 3");
  }
  net.contexts.push_back(0);
  const PatternData right = nets_tests::random_patterns(3, 4, 3, 1, 0.0f);
  EXPECT_THROW(make_rprop({})->train_cycle(net, state, right, {0, 1, 2}), std::runtime_error);
}

}  // namespace
