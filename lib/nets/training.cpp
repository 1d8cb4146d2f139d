#include "lib/nets/training.h"

#include <cmath>
#include <stdexcept>

#include "lib/nets/je_batch/gradient.h"

namespace nets {

Errors Errors::of(float sse, int patterns, int output_units) {
  Errors e;
  // batchman keeps the three as floats (the quotients are float divisions).
  e.sse = sse;
  e.mse = sse / static_cast<float>(patterns);
  e.ssepu = sse / static_cast<float>(output_units);
  return e;
}

const char* LearnSpec::name() const {
  switch (options.index()) {
    case 0: return "JE_Rprop";
    case 1: return "JE_BP";
    case 2: return "JE_BP_Momentum";
    default: return "JE_Quickprop";
  }
}

LearnSpec LearnSpec::from_snns(const std::string& name, const std::vector<float>& params) {
  auto take = [&](size_t count) {
    if (params.size() > count)
      throw std::runtime_error(name + " takes at most " + std::to_string(count) + " parameters, got " +
                               std::to_string(params.size()));
    std::vector<float> p(params);
    p.resize(count, 0.0f);
    return p;
  };
  LearnSpec spec;
  if (name == "JE_Rprop") {
    auto p = take(4);
    spec.options = RpropOptions{p[0], p[1], p[2], p[3]};
  } else if (name == "JE_BP") {
    auto p = take(3);
    spec.options = BpOptions{p[0], p[1], p[2]};
  } else if (name == "JE_BP_Momentum") {
    auto p = take(5);
    spec.options = MomentumOptions{p[0], p[1], p[2], p[3], p[4]};
  } else if (name == "JE_Quickprop") {
    auto p = take(5);
    spec.options = QuickpropOptions{p[0], p[1], p[2], p[3], p[4]};
  } else {
    throw std::runtime_error("learning function not supported: " + name +
                             " (JE_Rprop, JE_BP, JE_BP_Momentum, JE_Quickprop are)");
  }
  return spec;
}

float LearnSpec::teacher_forcing() const {
  float p = std::visit([](const auto& o) { return o.teacher_forcing; }, options);
  return p < 0.0f ? 0.0f : (p > 1.0f ? 1.0f : p);
}

float LearnSpec::test_tolerance() const {
  if (auto* o = std::get_if<BpOptions>(&options)) return o->dmax;
  if (auto* o = std::get_if<MomentumOptions>(&options)) return o->dmax;
  if (auto* o = std::get_if<QuickpropOptions>(&options)) return o->dmax;
  return -1.0f;
}

void check_rprop_block_size(const RpropOptions& options, int pattern_count) {
  const int block = static_cast<int>(options.decay_exponent);
  if (block >= pattern_count || block <= -1)
    throw std::runtime_error("JE_Rprop parameter 3 (" + std::to_string(options.decay_exponent) +
                             ") is also used as a block size and must be at least 0 and below the number of "
                             "patterns (" + std::to_string(pattern_count) + "); SNNS would crash with it");
}

float quickprop_step(float value, float& g, float& p, float& s, const QuickpropOptions& o, float shfac) {
  double t = 0.0;
  if (s > 0.0f) {
    if (g < 0.0f) t += o.eta * (-g);
    if (g <= shfac * p) t += o.mu * s;
    else t += (g / (p - g)) * s;
  } else if (s < 0.0f) {
    if (g > 0.0f) t += o.eta * (-g);
    if (g >= shfac * p) t += o.mu * s;
    else t += (g / (p - g)) * s;
  } else {
    t += o.eta * (-g);
  }
  value = static_cast<float>(static_cast<double>(value) + t);
  s = static_cast<float>(t);
  p = g;
  g = o.decay * value;
  return value;
}

void forward(const Network& net, NetState& state, const float* input) {
  for (size_t k = 0; k < net.inputs.size(); ++k) {
    int u = net.inputs[k];
    state.act[u] = input[k];
    state.out[u] = output(net.out_func[u], input[k]);
  }
  for (int u : net.hidden) update_unit(net, state, u);
  for (int u : net.outputs) update_unit(net, state, u);
}

void update_contexts(const Network& net, NetState& state, const float* target, float teacher, float* saved) {
  for (size_t k = 0; k < net.outputs.size(); ++k) {
    int o = net.outputs[k];
    saved[k] = state.out[o];
    state.out[o] = teacher_mix(teacher, target[k], state.out[o]);
  }
  for (int c : net.contexts) update_unit(net, state, c);
  for (size_t k = 0; k < net.outputs.size(); ++k) state.out[net.outputs[k]] = saved[k];
}

JeTrainer::JeTrainer(LearnSpec spec, bool fast) : spec_(std::move(spec)), fast_(fast) {}
JeTrainer::JeTrainer(JeTrainer&&) noexcept = default;
JeTrainer& JeTrainer::operator=(JeTrainer&&) noexcept = default;
JeTrainer::~JeTrainer() = default;

JeTrainer JeTrainer::reference(LearnSpec spec) {
  JeTrainer t(std::move(spec));
  t.reference_ = true;
  return t;
}

JeTrainer JeTrainer::limited(LearnSpec spec, bool fast, je_batch::Path limit) {
  JeTrainer t(std::move(spec), fast);
  t.limit_ = limit;
  return t;
}

void JeTrainer::check(const Network&, const PatternData& patterns) const {
  if (auto* o = std::get_if<RpropOptions>(&spec_.options)) check_rprop_block_size(*o, patterns.count);
}

void JeTrainer::prepare(const Network& net, const PatternData& patterns) {
  const size_t n = static_cast<size_t>(net.parameter_count());
  if (slope_.size() != n) {
    // SNNS creates units and links with all learning state 0.
    slope_.assign(n, 0.0f);
    previous_change_.assign(n, 0.0f);
    update_value_.assign(n, 0.0f);
    previous_slope_.assign(n, 0.0f);
  }
  acc_.assign(net.unit_count, 0.0f);
  saved_.assign(net.outputs.size(), 0.0f);
  if (auto* o = std::get_if<RpropOptions>(&spec_.options)) check_rprop_block_size(*o, patterns.count);
}

float JeTrainer::train_cycle(Network& net, NetState& state, const PatternData& patterns) {
  prepare(net, patterns);
  float e = std::visit(
      [&](const auto& o) {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, RpropOptions>) return cycle_rprop(net, state, patterns, o);
        else if constexpr (std::is_same_v<T, BpOptions>) return cycle_bp(net, state, patterns, o);
        else if constexpr (std::is_same_v<T, MomentumOptions>) return cycle_momentum(net, state, patterns, o);
        else return cycle_quickprop(net, state, patterns, o);
      },
      spec_.options);
  needs_init_ = false;
  return e;
}

// Sections 5.3/5.4: per pattern forward, slopes into slope_, context update.
float JeTrainer::gradient(const Network& net, NetState& state, const PatternData& patterns, bool quickprop,
                        float dmax, float teacher) {
  if (!reference_ && BatchGradient::applies(net)) {
    if (!batch_)
      batch_ = limit_ ? std::make_unique<BatchGradient>(fast_, *limit_) : std::make_unique<BatchGradient>(fast_);
    return batch_->run(net, state, patterns, quickprop, dmax, slope_);
  }
  reset_contexts(net, state);
  float* g = slope_.data();
  float* gl = slope_.data() + net.unit_count;
  float* acc = acc_.data();
  float error = 0.0f;
  for (int p = 0; p < patterns.count; ++p) {
    forward(net, state, patterns.input_of(p));
    const float* target = patterns.target_of(p);
    float e = 0.0f;
    for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
      const int o = net.outputs[k];
      const float d = target[k] - state.out[o];
      if (std::fabs(d) <= dmax) continue;
      e = e + d * d;
      const float deriv = unit_derivative(net, state, o);
      const float delta = quickprop ? static_cast<float>(d * (static_cast<double>(deriv) + 0.1)) : d * deriv;
      g[o] = g[o] + (-delta);
      for (int l = net.link_begin[o]; l < net.link_begin[o + 1]; ++l) {
        const int src = net.link_src[l];
        gl[l] = gl[l] + (-delta) * state.out[src];
        if (net.kind[src] == Kind::Hidden) acc[src] = acc[src] + net.weight[l] * delta;
      }
    }
    for (auto it = net.hidden.rbegin(); it != net.hidden.rend(); ++it) {
      const int h = *it;
      const float deriv = unit_derivative(net, state, h);
      const float delta = quickprop ? static_cast<float>((static_cast<double>(deriv) + 0.1) * acc[h]) : deriv * acc[h];
      g[h] = g[h] + (-delta);
      for (int l = net.link_begin[h]; l < net.link_begin[h + 1]; ++l) {
        const int src = net.link_src[l];
        if (net.kind[src] == Kind::Hidden) acc[src] = acc[src] + net.weight[l] * delta;
        gl[l] = gl[l] + (-delta) * state.out[src];
      }
    }
    error = error + e;
    // acc of hidden and output units is zeroed by the next forward pass in
    // SNNS; the values left in inputs and contexts are never read.
    for (int h : net.hidden) acc[h] = 0.0f;
    for (int o : net.outputs) acc[o] = 0.0f;
    update_contexts(net, state, target, teacher, saved_.data());
  }
  return error;
}

float JeTrainer::cycle_rprop(Network& net, NetState& state, const PatternData& patterns, const RpropOptions& o) {
  const float delta_max = o.delta_max == 0.0f ? 2.0f : o.delta_max;
  float delta0 = o.delta0 == 0.0f ? 0.001f : o.delta0;
  if (delta0 > delta_max) delta0 = delta_max;
  const float lambda =
      o.decay_exponent == 0.0f ? 0.0f : static_cast<float>(std::pow(10.0, -static_cast<double>(o.decay_exponent)));
  if (needs_init_) {
    std::fill(update_value_.begin(), update_value_.end(), delta0);
    std::fill(previous_change_.begin(), previous_change_.end(), 0.0f);
    std::fill(slope_.begin(), slope_.end(), 0.0f);
  }
  const float error = gradient(net, state, patterns, false, -1.0f, spec_.teacher_forcing());
  auto update_unit_params = [&](int u) {
    const bool fixed = net.special[u] != 0;
    float step = rprop_step(net.bias[u], slope_[u], previous_change_[u], update_value_[u], lambda, delta_max);
    if (!fixed) net.bias[u] = net.bias[u] + step;
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
      const size_t i = static_cast<size_t>(net.unit_count + l);
      step = rprop_step(net.weight[l], slope_[i], previous_change_[i], update_value_[i], lambda, delta_max);
      if (!fixed) net.weight[l] = net.weight[l] + step;
    }
  };
  for (int u : net.hidden) update_unit_params(u);
  for (int u : net.outputs) update_unit_params(u);
  return error;
}

float JeTrainer::cycle_quickprop(Network& net, NetState& state, const PatternData& patterns,
                               const QuickpropOptions& o) {
  if (needs_init_) {
    std::fill(slope_.begin(), slope_.end(), 0.0f);
    std::fill(previous_slope_.begin(), previous_slope_.end(), 0.0f);
    std::fill(previous_change_.begin(), previous_change_.end(), 0.0f);
  }
  const float error = gradient(net, state, patterns, true, o.dmax, spec_.teacher_forcing());
  const float shfac = static_cast<float>(static_cast<double>(o.mu) / (1.0 + static_cast<double>(o.mu)));
  auto update_unit_params = [&](int u) {
    if (net.special[u]) {
      slope_[u] = previous_slope_[u] = previous_change_[u] = 0.0f;
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
        const size_t i = static_cast<size_t>(net.unit_count + l);
        slope_[i] = previous_slope_[i] = previous_change_[i] = 0.0f;
      }
      return;
    }
    net.bias[u] = quickprop_step(net.bias[u], slope_[u], previous_slope_[u], previous_change_[u], o, shfac);
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
      const size_t i = static_cast<size_t>(net.unit_count + l);
      net.weight[l] = quickprop_step(net.weight[l], slope_[i], previous_slope_[i], previous_change_[i], o, shfac);
    }
  };
  for (int u : net.hidden) update_unit_params(u);
  for (int u : net.outputs) update_unit_params(u);
  return error;
}

// Online backpropagation (ELMAN.md §6.1) and its momentum variant (§6.2)
// share the pattern loop; `momentum` selects the variant.
namespace {

struct OnlineRule {
  float eta, mu, flat_spot, dmax;
  bool momentum;
};

float online_cycle(Network& net, NetState& state, const PatternData& patterns, const OnlineRule& r,
                   float teacher, std::vector<float>& m_all, std::vector<float>& acc_v, std::vector<float>& saved) {
  reset_contexts(net, state);
  float* acc = acc_v.data();
  float* mb = m_all.data();
  float* ml = m_all.data() + net.unit_count;
  float error = 0.0f;
  // Applies the rule to unit u with error signal delta. SNNS also passes error
  // to input and context units, where it is never read.
  auto learn = [&](int u, float delta) {
    float g = r.eta * delta;
    float m = r.mu;
    if (net.special[u]) g = 0.0f, m = 0.0f;
    if (r.momentum) {
      mb[u] = g + m * mb[u];
      net.bias[u] = net.bias[u] + mb[u];
    } else {
      net.bias[u] = net.bias[u] + g;
    }
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
      const int src = net.link_src[l];
      if (net.kind[src] == Kind::Hidden) acc[src] = acc[src] + net.weight[l] * delta;
      if (r.momentum) {
        ml[l] = (g * state.out[src]) + (m * ml[l]);
        net.weight[l] = net.weight[l] + ml[l];
      } else {
        net.weight[l] = net.weight[l] + g * state.out[src];
      }
    }
  };
  for (int p = 0; p < patterns.count; ++p) {
    forward(net, state, patterns.input_of(p));
    const float* target = patterns.target_of(p);
    float e = 0.0f;
    for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
      const int o = net.outputs[k];
      const float d = target[k] - state.out[o];
      if (std::fabs(d) <= r.dmax) continue;
      e = e + d * d;
      float deriv = unit_derivative(net, state, o);
      if (r.momentum) deriv = deriv + r.flat_spot;
      learn(o, d * deriv);
    }
    for (auto it = net.hidden.rbegin(); it != net.hidden.rend(); ++it) {
      const int h = *it;
      float deriv = unit_derivative(net, state, h);
      if (r.momentum) deriv = deriv + r.flat_spot;
      learn(h, r.momentum ? acc[h] * deriv : deriv * acc[h]);
    }
    error = error + e;
    for (int h : net.hidden) acc[h] = 0.0f;
    for (int o : net.outputs) acc[o] = 0.0f;
    update_contexts(net, state, target, teacher, saved.data());
  }
  return error;
}

}  // namespace

float JeTrainer::cycle_bp(Network& net, NetState& state, const PatternData& patterns, const BpOptions& o) {
  return online_cycle(net, state, patterns, {o.eta, 0.0f, 0.0f, o.dmax, false}, spec_.teacher_forcing(), previous_change_, acc_,
                      saved_);
}

float JeTrainer::cycle_momentum(Network& net, NetState& state, const PatternData& patterns,
                              const MomentumOptions& o) {
  if (needs_init_) std::fill(previous_change_.begin(), previous_change_.end(), 0.0f);
  return online_cycle(net, state, patterns, {o.eta, o.mu, o.flat_spot, o.dmax, true}, spec_.teacher_forcing(), previous_change_,
                      acc_, saved_);
}

float JeTrainer::test(const Network& net, NetState& state, const PatternData& patterns) {
  prepare(net, patterns);
  const float dmax = spec_.test_tolerance();
  reset_contexts(net, state);
  float error = 0.0f;
  for (int p = 0; p < patterns.count; ++p) {
    forward(net, state, patterns.input_of(p));
    const float* target = patterns.target_of(p);
    float e = 0.0f;
    for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
      const float d = target[k] - state.out[net.outputs[k]];
      if (std::fabs(d) <= dmax) continue;
      e = e + d * d;
    }
    error = error + e;
    update_contexts(net, state, target, 0.0f, saved_.data());
  }
  needs_init_ = false;
  return error;
}

}  // namespace nets
