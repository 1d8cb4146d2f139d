#include "lib/nets/ff_gradient.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "lib/nets/training.h"

namespace nets {
namespace {

// The error signal of an output with deviation d, and of a hidden unit with
// summed back-propagated signal s.
template <bool Offset>
inline float ff_output_signal(float d, float deriv) {
  if constexpr (Offset) return static_cast<float>(d * (static_cast<double>(deriv) + 0.1));
  else return d * deriv;
}
template <bool Offset>
inline float ff_hidden_signal(float deriv, float s) {
  if constexpr (Offset) return static_cast<float>((static_cast<double>(deriv) + 0.1) * s);
  else return deriv * s;
}

template <bool Offset, bool Plus>
float ff_gradient_pass(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                       float dmax, float* slope, float* acc) {
  const int* begin = net.link_begin.data();
  const int* src = net.link_src.data();
  const float* w = net.weight.data();
  const Kind* kind = net.kind.data();
  const float* out = state.out.data();
  float* gl = slope + net.unit_count;
  const int n_out = static_cast<int>(net.outputs.size());
  const int n_hid = static_cast<int>(net.hidden.size());
  float error = 0.0f;
  for (int p : order) {
    forward(net, state, patterns.input_of(p));
    // SNNS clears the summed signal of hidden units in the forward pass.
    for (int h : net.hidden) acc[h] = 0.0f;
    const float* target = patterns.target_of(p);
    float e = 0.0f;
    for (int k = n_out - 1; k >= 0; --k) {
      const int o = net.outputs[k];
      const float d = target[k] - out[o];
      if (std::fabs(d) <= dmax) continue;
      e = e + d * d;
      const float delta = ff_output_signal<Offset>(d, unit_derivative(net, state, o));
      const float sd = Plus ? delta : -delta;
      slope[o] = slope[o] + sd;
      // Every source gets the signal in SNNS; only hidden ones read it.
      for (int l = begin[o]; l < begin[o + 1]; ++l) {
        const int s = src[l];
        gl[l] = gl[l] + sd * out[s];
        acc[s] = acc[s] + w[l] * delta;
      }
    }
    for (int k = n_hid - 1; k >= 0; --k) {
      const int h = net.hidden[k];
      const float delta = ff_hidden_signal<Offset>(unit_derivative(net, state, h), acc[h]);
      const float sd = Plus ? delta : -delta;
      slope[h] = slope[h] + sd;
      for (int l = begin[h]; l < begin[h + 1]; ++l) {
        const int s = src[l];
        if (kind[s] == Kind::Hidden) acc[s] = acc[s] + w[l] * delta;
        gl[l] = gl[l] + sd * out[s];
      }
    }
    error = error + e;
  }
  return error;
}

}  // namespace

void check_feed_forward(const Network& net, const PatternData& patterns, const char* function) {
  if (!net.contexts.empty())
    throw std::runtime_error(std::string(function) + " trains feed-forward nets only; this net has " +
                             std::to_string(net.contexts.size()) + " context units (use the JE_ functions)");
  if (patterns.inputs != static_cast<int>(net.inputs.size()) || patterns.outputs != static_cast<int>(net.outputs.size()))
    throw std::runtime_error(std::string(function) + ": the patterns have " + std::to_string(patterns.inputs) +
                             " inputs and " + std::to_string(patterns.outputs) + " outputs, the net " +
                             std::to_string(net.inputs.size()) + " and " + std::to_string(net.outputs.size()));
}

std::vector<float> ff_parameters(const char* function, const std::vector<float>& params, size_t count) {
  if (params.size() > count)
    throw std::runtime_error(std::string(function) + " takes at most " + std::to_string(count) + " parameters, got " +
                             std::to_string(params.size()));
  std::vector<float> p(params);
  p.resize(count, 0.0f);
  return p;
}

float ff_gradient(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                  const FfGradientRule& rule, float* slope, std::vector<float>& acc) {
  acc.assign(static_cast<size_t>(net.unit_count), 0.0f);
  if (rule.prime_offset)
    return rule.plus ? ff_gradient_pass<true, true>(net, state, patterns, order, rule.dmax, slope, acc.data())
                     : ff_gradient_pass<true, false>(net, state, patterns, order, rule.dmax, slope, acc.data());
  return rule.plus ? ff_gradient_pass<false, true>(net, state, patterns, order, rule.dmax, slope, acc.data())
                   : ff_gradient_pass<false, false>(net, state, patterns, order, rule.dmax, slope, acc.data());
}

float ff_gradient(std::unique_ptr<LayeredNet>& plan, bool reference, const Network& net, NetState& state,
                  const PatternData& patterns, const std::vector<int>& order, const FfGradientRule& rule,
                  float* slope, std::vector<float>& acc) {
  if (!reference && (!plan || !plan->fits(net))) plan = LayeredNet::plan(net);
  if (reference || !plan) return ff_gradient(net, state, patterns, order, rule, slope, acc);
  return plan->gradient(net, state, patterns, order, GradientRule{rule.dmax, rule.prime_offset, rule.plus}, slope);
}

float ff_test_error(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                    float dmax) {
  float error = 0.0f;
  const int n_out = static_cast<int>(net.outputs.size());
  for (int p : order) {
    forward(net, state, patterns.input_of(p));
    const float* target = patterns.target_of(p);
    float e = 0.0f;
    for (int k = n_out - 1; k >= 0; --k) {
      const float d = target[k] - state.out[net.outputs[k]];
      if (std::fabs(d) <= dmax) continue;
      e = e + d * d;
    }
    error = error + e;
  }
  return error;
}

}  // namespace nets
