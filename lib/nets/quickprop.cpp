#include "lib/nets/quickprop.h"

#include <algorithm>

#include "lib/nets/ff_gradient.h"
#include "lib/nets/training.h"

namespace nets {

FfQuickpropOptions FfQuickpropOptions::from_snns(const std::vector<float>& params) {
  const std::vector<float> p = ff_parameters("Quickprop", params, 4);
  return FfQuickpropOptions{p[0], p[1], p[2], p[3]};
}

float QuickpropFunction::train_cycle(Network& net, NetState& state, const PatternData& patterns,
                                     const std::vector<int>& order) {
  check_feed_forward(net, patterns, "Quickprop");
  const size_t n = static_cast<size_t>(net.parameter_count());
  if (slope_.size() != n) {
    slope_.assign(n, 0.0f);
    previous_slope_.assign(n, 0.0f);
    previous_step_.assign(n, 0.0f);
  }
  if (needs_init_) {
    std::fill(slope_.begin(), slope_.end(), 0.0f);
    std::fill(previous_slope_.begin(), previous_slope_.end(), 0.0f);
    std::fill(previous_step_.begin(), previous_step_.end(), 0.0f);
  }
  FfGradientRule rule;
  rule.dmax = options_.dmax;
  rule.prime_offset = true;
  const float error = ff_gradient(layered_, reference_, net, state, patterns, order, rule, slope_.data(), acc_);
  // The step is JE_Quickprop's (teacher forcing plays no part in it).
  const QuickpropOptions step{options_.eta, options_.mu, options_.decay, options_.dmax, 0.0f};
  const float shfac = static_cast<float>(static_cast<double>(options_.mu) / (1.0 + static_cast<double>(options_.mu)));
  // MODI_quickprop: hidden units, then outputs; a special unit's state is
  // zeroed and its bias and weights stay.
  auto update_unit_params = [&](int u) {
    if (net.special[u]) {
      slope_[u] = previous_slope_[u] = previous_step_[u] = 0.0f;
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
        const size_t i = static_cast<size_t>(net.unit_count + l);
        slope_[i] = previous_slope_[i] = previous_step_[i] = 0.0f;
      }
      return;
    }
    net.bias[u] = quickprop_step(net.bias[u], slope_[u], previous_slope_[u], previous_step_[u], step, shfac);
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
      const size_t i = static_cast<size_t>(net.unit_count + l);
      net.weight[l] = quickprop_step(net.weight[l], slope_[i], previous_slope_[i], previous_step_[i], step, shfac);
    }
  };
  for (int u : net.hidden) update_unit_params(u);
  for (int u : net.outputs) update_unit_params(u);
  needs_init_ = false;
  return error;
}

float QuickpropFunction::test(const Network& net, NetState& state, const PatternData& patterns,
                              const std::vector<int>& order) {
  check_feed_forward(net, patterns, "Quickprop");
  const float error = ff_test_error(net, state, patterns, order, options_.dmax);
  needs_init_ = false;
  return error;
}

std::unique_ptr<LearningFunction> make_quickprop(const std::vector<float>& params) {
  return std::make_unique<QuickpropFunction>(FfQuickpropOptions::from_snns(params));
}

}  // namespace nets
