#include "lib/nets/backprop.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "lib/nets/ff_gradient.h"
#include "lib/nets/training.h"

namespace nets {
// Named, not anonymous: the library is compiled as a unity build.
namespace backprop_detail {

// What SNNS's check and sort refuse before any of these functions runs, and
// what would make us read past the patterns.
void check(const char* function, const Network& net, const PatternData& patterns, const std::vector<int>& order) {
  auto fail = [&](const std::string& what) { throw std::runtime_error(std::string(function) + ": " + what); };
  if (!net.contexts.empty()) fail("the net has context units (a partial-recurrent net: use the JE_ functions)");
  if (patterns.inputs != static_cast<int>(net.inputs.size()) || patterns.outputs != static_cast<int>(net.outputs.size()))
    fail("the patterns have " + std::to_string(patterns.inputs) + " inputs and " + std::to_string(patterns.outputs) +
         " outputs, the net " + std::to_string(net.inputs.size()) + " and " + std::to_string(net.outputs.size()));
  for (int p : order)
    if (p < 0 || p >= patterns.count) fail("sub-pattern " + std::to_string(p) + " does not exist");
}

// The derivative each backward pass multiplies by; BackpropMomentum adds its
// flat spot term to it (a float sum).
inline float slope_factor(const Network& net, const NetState& st, int u, const std::optional<float>& flat_spot) {
  const float d = unit_derivative(net, st, u);
  return flat_spot ? d + *flat_spot : d;
}

// One unit's share of an online backward pass, with error signal `error`:
// first the error handed back to the hidden units it reads (through each
// link's weight before the link changes), then the link's change. SNNS
// also hands error to input units, where it is never read. `step` changes
// the bias and returns the learning error, then changes each link and says
// whether to prune it.
template <class Step>
void learn_unit(Network& net, const NetState& st, float* err, int u, float error, Step& step) {
  const float learn = step.bias(net, u, error);
  int end = net.link_begin[u + 1];
  for (int l = net.link_begin[u]; l < end; ++l) {
    const int src = net.link_src[l];
    if (net.kind[src] == Kind::Hidden) err[src] = err[src] + net.weight[l] * error;
    if (step.link(net, l, learn, st.out[src])) {
      // SNNS's loop continues from the link after the deleted one, and so
      // skips that link for this sub-pattern: ++l does the same here.
      net.remove_link(l);
      --end;
    }
  }
}

// The backward pass of Std_Backpropagation, BackpropMomentum and
// BackpropWeightDecay for one sub-pattern (SNNS's propagateNetBackward2 and
// its relatives): outputs in reverse topological order, then hidden units
// in reverse topological order. Returns the sub-pattern's squared error.
template <class Step>
float online_backward(Network& net, const NetState& st, const float* target, float dmax,
                      const std::optional<float>& flat_spot, float* err, Step& step) {
  float sum = 0.0f;
  for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
    const int o = net.outputs[k];
    const float devit = target[k] - st.out[o];
    if (std::fabs(devit) <= dmax) continue;
    sum = sum + devit * devit;
    learn_unit(net, st, err, o, devit * slope_factor(net, st, o, flat_spot), step);
  }
  for (auto it = net.hidden.rbegin(); it != net.hidden.rend(); ++it) {
    const int h = *it;
    learn_unit(net, st, err, h, slope_factor(net, st, h, flat_spot) * err[h], step);
  }
  return sum;
}

template <class Step>
float online_cycle(Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                   float dmax, const std::optional<float>& flat_spot, std::vector<float>& err, Step& step) {
  err.assign(static_cast<size_t>(net.unit_count), 0.0f);
  float sse = 0.0f;
  for (int p : order) {
    forward(net, state, patterns.input_of(p));
    // SNNS's forward pass clears the error of every hidden (and output) unit.
    for (int h : net.hidden) err[h] = 0.0f;
    sse = sse + online_backward(net, state, patterns.target_of(p), dmax, flat_spot, err.data(), step);
  }
  return sse;
}

// Std_Backpropagation: a special unit learns nothing (its learning error is 0).
struct PlainStep {
  float eta;
  float bias(Network& net, int u, float error) const {
    const float learn = net.special[u] ? 0.0f : eta * error;
    net.bias[u] = net.bias[u] + learn;
    return learn;
  }
  bool link(Network& net, int l, float learn, float out) const {
    net.weight[l] = net.weight[l] + learn * out;
    return false;
  }
};

// BackpropMomentum: change = learning error * out + mu * previous change;
// a special unit gets learning error and mu 0.
struct MomentumStep {
  float eta, mu;
  float* change;  // bias u -> u, link l -> units + l
  int units;
  float mu_now = 0.0f;
  float bias(Network& net, int u, float error) {
    float learn = eta * error;
    mu_now = mu;
    if (net.special[u]) learn = 0.0f, mu_now = 0.0f;
    change[u] = learn + mu_now * change[u];
    net.bias[u] = net.bias[u] + change[u];
    return learn;
  }
  bool link(Network& net, int l, float learn, float out) {
    float& c = change[units + l];
    c = learn * out + mu_now * c;
    net.weight[l] = net.weight[l] + c;
    return false;
  }
};

// BackpropWeightDecay: the decay applies to special units too (only their
// learning error is 0); a link below the minimum weight is pruned.
struct DecayStep {
  float eta, decay, min_weight;
  float bias(Network& net, int u, float error) const {
    const float learn = net.special[u] ? 0.0f : eta * error;
    net.bias[u] = net.bias[u] + (learn - decay * net.bias[u]);
    return learn;
  }
  bool link(Network& net, int l, float learn, float out) const {
    net.weight[l] = net.weight[l] + (learn * out - decay * net.weight[l]);
    return std::fabs(net.weight[l]) < min_weight;
  }
};

// SNNS's pr_checkDeadUnits, run after every BackpropWeightDecay call (its
// input and hidden pruning switches are on by default). Every special mark
// is cleared; then, until nothing changes: counting only links between
// units not marked special, an input unit without outgoing links is marked
// special, and a hidden unit without incoming or outgoing links is removed
// (without incoming ones, its output times each outgoing weight is first
// added to the successor's bias). Output units are never marked (the check
// SNNS has for them sits where outputs never reach). Returns whether a unit
// was removed.
bool check_dead_units(Network& net, NetState& state) {
  std::fill(net.special.begin(), net.special.end(), 0);
  bool removed_any = false;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> outgoing(net.unit_count, 0), incoming(net.unit_count, 0);
    for (int u = 0; u < net.unit_count; ++u) {
      if (net.special[u]) continue;
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l)
        if (!net.special[net.link_src[l]]) ++outgoing[net.link_src[l]], ++incoming[u];
    }
    for (int u = 0; u < net.unit_count; ++u) {
      if (net.special[u]) continue;
      if (net.kind[u] == Kind::Input && outgoing[u] == 0) {
        net.special[u] = 1;
        changed = true;
      } else if (net.kind[u] == Kind::Hidden && (outgoing[u] == 0 || incoming[u] == 0)) {
        if (incoming[u] == 0) {
          // The unit's activation from its remaining links (from special
          // units only, if any) and its bias.
          const float act = activation(net.act_func[u], net_input(net, state.out, u), net.bias[u]);
          for (int v = 0; v < net.unit_count; ++v)
            for (int l = net.link_begin[v]; l < net.link_begin[v + 1]; ++l)
              if (net.link_src[l] == u) net.bias[v] = net.bias[v] + act * net.weight[l];
        }
        net.remove_unit(u);
        state.act.erase(state.act.begin() + u);
        state.out.erase(state.out.begin() + u);
        outgoing.erase(outgoing.begin() + u);
        incoming.erase(incoming.begin() + u);
        // SNNS compacts its unit array at once, inside its loop over the
        // units: the unit that moves into this place is not checked in this
        // pass (++u skips it as well).
        changed = removed_any = true;
      }
    }
  }
  return removed_any;
}

// BackpropBatch/BackpropChunk's backward pass (propagateNetBackwardBatch):
// the error signals as in online_backward, summed into `slope` (bias u -> u,
// link l -> units + l) with the weights unchanged; special units sum too
// (the step skips them).
float batch_backward(const Network& net, const NetState& st, const float* target, float dmax, float* err,
                     float* slope) {
  float* link_slope = slope + net.unit_count;
  auto sum_unit = [&](int u, float error) {
    slope[u] = slope[u] + error;
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
      const int src = net.link_src[l];
      if (net.kind[src] == Kind::Hidden) err[src] = err[src] + net.weight[l] * error;
      link_slope[l] = link_slope[l] + error * st.out[src];
    }
  };
  float sum = 0.0f;
  for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
    const int o = net.outputs[k];
    const float devit = target[k] - st.out[o];
    if (std::fabs(devit) <= dmax) continue;
    sum = sum + devit * devit;
    sum_unit(o, devit * unit_derivative(net, st, o));
  }
  for (auto it = net.hidden.rbegin(); it != net.hidden.rend(); ++it)
    sum_unit(*it, unit_derivative(net, st, *it) * err[*it]);
  return sum;
}

std::vector<float> take(const char* function, const std::vector<float>& params, size_t count) {
  if (params.size() > count)
    throw std::runtime_error(std::string(function) + " takes at most " + std::to_string(count) + " parameters, got " +
                             std::to_string(params.size()));
  std::vector<float> p(params);
  p.resize(count, 0.0f);
  return p;
}

}  // namespace backprop_detail

namespace bpd = backprop_detail;

float backprop_test_error(const Network& net, NetState& state, const PatternData& patterns,
                          const std::vector<int>& order, float dmax) {
  float sse = 0.0f;
  for (int p : order) {
    forward(net, state, patterns.input_of(p));
    const float* target = patterns.target_of(p);
    float sum = 0.0f;
    for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
      const float devit = target[k] - state.out[net.outputs[k]];
      if (std::fabs(devit) <= dmax) continue;
      sum = sum + devit * devit;
    }
    sse = sse + sum;
  }
  return sse;
}

LayeredNet* layered_plan(std::unique_ptr<LayeredNet>& plan, const Network& net, bool reference) {
  if (reference) return nullptr;
  if (!plan || !plan->fits(net)) plan = LayeredNet::plan(net);
  return plan.get();
}

float Backprop::train_cycle(Network& net, NetState& state, const PatternData& patterns,
                            const std::vector<int>& order) {
  bpd::check(name(), net, patterns, order);
  if (LayeredNet* fast = layered_plan(layered_, net, reference_))
    return fast->online_cycle(net, state, patterns, order, OnlineRule{options_.eta, options_.dmax}, nullptr);
  bpd::PlainStep step{options_.eta};
  return bpd::online_cycle(net, state, patterns, order, options_.dmax, std::nullopt, error_, step);
}

float Backprop::test(const Network& net, NetState& state, const PatternData& patterns,
                     const std::vector<int>& order) {
  bpd::check(name(), net, patterns, order);
  return backprop_test_error(net, state, patterns, order, options_.dmax);
}

float BackpropMomentum::train_cycle(Network& net, NetState& state, const PatternData& patterns,
                                    const std::vector<int>& order) {
  bpd::check(name(), net, patterns, order);
  // SNNS keeps the changes on the units and links; units and links are
  // created with them 0, and the initialisation zeroes them again.
  if (needs_init_ || previous_change_.size() != static_cast<size_t>(net.parameter_count()))
    previous_change_.assign(static_cast<size_t>(net.parameter_count()), 0.0f);
  float sse;
  if (LayeredNet* fast = layered_plan(layered_, net, reference_)) {
    const OnlineRule rule{options_.eta, options_.dmax, true, options_.mu, options_.flat_spot};
    sse = fast->online_cycle(net, state, patterns, order, rule, previous_change_.data());
  } else {
    bpd::MomentumStep step{options_.eta, options_.mu, previous_change_.data(), net.unit_count};
    sse = bpd::online_cycle(net, state, patterns, order, options_.dmax, options_.flat_spot, error_, step);
  }
  needs_init_ = false;
  return sse;
}

float BackpropMomentum::test(const Network& net, NetState& state, const PatternData& patterns,
                             const std::vector<int>& order) {
  bpd::check(name(), net, patterns, order);
  const float sse = backprop_test_error(net, state, patterns, order, options_.dmax);
  needs_init_ = false;  // SNNS clears its flags after a test call too
  return sse;
}

float BackpropWeightDecay::train_cycle(Network& net, NetState& state, const PatternData& patterns,
                                       const std::vector<int>& order) {
  bpd::check(name(), net, patterns, order);
  bpd::DecayStep step{options_.eta, options_.decay, options_.min_weight};
  const int links = net.link_count();
  const float sse = bpd::online_cycle(net, state, patterns, order, options_.dmax, std::nullopt, error_, step);
  const bool removed = bpd::check_dead_units(net, state);
  if (removed || net.link_count() != links) net.sort_hidden();
  return sse;
}

float BackpropWeightDecay::test(const Network& net, NetState& state, const PatternData& patterns,
                                const std::vector<int>& order) {
  bpd::check(name(), net, patterns, order);
  // SNNS's table pairs it with BackpropMomentum's test function, whose
  // fourth parameter is the tolerance here too.
  return backprop_test_error(net, state, patterns, order, options_.dmax);
}

void ChunkedBackprop::step(Network& net, int summed) {
  // eta / count is a float division (the count converted to float).
  const float eta = eta_ / static_cast<float>(summed);
  const float* link_slope = slope_.data() + net.unit_count;
  for (int u = 0; u < net.unit_count; ++u) {
    if (net.special[u]) continue;
    net.bias[u] = net.bias[u] + slope_[u] * eta;
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) net.weight[l] = net.weight[l] + link_slope[l] * eta;
  }
  std::fill(slope_.begin(), slope_.end(), 0.0f);
}

float ChunkedBackprop::train_cycle(Network& net, NetState& state, const PatternData& patterns,
                                   const std::vector<int>& order) {
  bpd::check(name(), net, patterns, order);
  slope_.assign(static_cast<size_t>(net.parameter_count()), 0.0f);
  error_.assign(static_cast<size_t>(net.unit_count), 0.0f);
  if (chunk_ == 0 && !reference_) {  // one step after the cycle: ff_gradient's sums (+delta * out)
    const float sse = ff_gradient(layered_, false, net, state, patterns, order, FfGradientRule{dmax_, false, true},
                                  slope_.data(), error_);
    if (!order.empty()) step(net, static_cast<int>(order.size()));
    return sse;
  }
  float sse = 0.0f;
  int summed = 0;
  for (int p : order) {
    forward(net, state, patterns.input_of(p));
    for (int h : net.hidden) error_[h] = 0.0f;
    sse = sse + bpd::batch_backward(net, state, patterns.target_of(p), dmax_, error_.data(), slope_.data());
    if (++summed == chunk_) {
      step(net, summed);
      summed = 0;
    }
  }
  if (summed > 0) step(net, summed);
  return sse;
}

float ChunkedBackprop::test(const Network& net, NetState& state, const PatternData& patterns,
                            const std::vector<int>& order) {
  bpd::check(name(), net, patterns, order);
  return backprop_test_error(net, state, patterns, order, dmax_);
}

int BackpropChunk::chunk_size(float p3) {
  // cvttss2si gives INT_MIN for NaN and values outside int's range.
  const int size = (p3 >= -2147483648.0f && p3 < 2147483648.0f) ? static_cast<int>(p3) : INT_MIN;
  return size < 1 ? 1 : size;
}

std::unique_ptr<LearningFunction> make_backprop(const std::vector<float>& params) {
  auto p = bpd::take("Std_Backpropagation", params, 2);
  return std::make_unique<Backprop>(BackpropOptions{p[0], p[1]});
}

std::unique_ptr<LearningFunction> make_backprop_momentum(const std::vector<float>& params) {
  auto p = bpd::take("BackpropMomentum", params, 4);
  return std::make_unique<BackpropMomentum>(BackpropMomentumOptions{p[0], p[1], p[2], p[3]});
}

std::unique_ptr<LearningFunction> make_backprop_weight_decay(const std::vector<float>& params) {
  auto p = bpd::take("BackpropWeightDecay", params, 4);
  return std::make_unique<BackpropWeightDecay>(BackpropWeightDecayOptions{p[0], p[1], p[2], p[3]});
}

std::unique_ptr<LearningFunction> make_backprop_batch(const std::vector<float>& params) {
  auto p = bpd::take("BackpropBatch", params, 2);
  return std::make_unique<BackpropBatch>(BackpropOptions{p[0], p[1]});
}

std::unique_ptr<LearningFunction> make_backprop_chunk(const std::vector<float>& params) {
  auto p = bpd::take("BackpropChunk", params, 3);
  return std::make_unique<BackpropChunk>(BackpropChunkOptions{p[0], p[1], p[2]});
}

}  // namespace nets
