#include "lib/nets/rprop.h"

#include <algorithm>
#include <cmath>

#include "lib/nets/ff_gradient.h"
#include "lib/nets/training.h"

namespace nets {

FfRpropOptions FfRpropOptions::from_snns(const std::vector<float>& params) {
  const std::vector<float> p = ff_parameters("Rprop", params, 3);
  return FfRpropOptions{p[0], p[1], p[2]};
}

float RpropFunction::train_cycle(Network& net, NetState& state, const PatternData& patterns,
                                 const std::vector<int>& order) {
  check_feed_forward(net, patterns, "Rprop");
  const size_t n = static_cast<size_t>(net.parameter_count());
  if (slope_.size() != n) {
    slope_.assign(n, 0.0f);
    step_.assign(n, 0.0f);
    update_.assign(n, 0.0f);
  }
  const float delta_max = options_.delta_max == 0.0f ? 2.0f : options_.delta_max;
  float delta0 = options_.delta0 == 0.0f ? 0.001f : options_.delta0;
  if (delta0 > delta_max) delta0 = delta_max;
  // pow in double, rounded to float once.
  const float lambda = options_.decay_exponent == 0.0f
                           ? 0.0f
                           : static_cast<float>(std::pow(10.0, -static_cast<double>(options_.decay_exponent)));
  if (needs_init_) {
    std::fill(update_.begin(), update_.end(), delta0);
    std::fill(step_.begin(), step_.end(), 0.0f);
    std::fill(slope_.begin(), slope_.end(), 0.0f);
  }
  if (!reference_ && (!layered_ || !layered_->fits(net))) layered_ = LayeredNet::plan(net);
  const float error = layered_ && !reference_
                          ? layered_->gradient(net, state, patterns, order, GradientRule{}, slope_.data())
                          : ff_gradient(net, state, patterns, order, FfGradientRule{}, slope_.data(), acc_);
  // MODI_rprop: hidden units, then outputs; a special unit's state moves on
  // but its bias and weights stay.
  auto update_unit_params = [&](int u) {
    const bool fixed = net.special[u] != 0;
    float s = rprop_step(net.bias[u], slope_[u], step_[u], update_[u], lambda, delta_max);
    if (!fixed) net.bias[u] = net.bias[u] + s;
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
      const size_t i = static_cast<size_t>(net.unit_count + l);
      s = rprop_step(net.weight[l], slope_[i], step_[i], update_[i], lambda, delta_max);
      if (!fixed) net.weight[l] = net.weight[l] + s;
    }
  };
  for (int u : net.hidden) update_unit_params(u);
  for (int u : net.outputs) update_unit_params(u);
  needs_init_ = false;
  return error;
}

float RpropFunction::test(const Network& net, NetState& state, const PatternData& patterns,
                          const std::vector<int>& order) {
  check_feed_forward(net, patterns, "Rprop");
  const float error = ff_test_error(net, state, patterns, order, -1.0f);
  needs_init_ = false;
  return error;
}

std::unique_ptr<LearningFunction> make_rprop(const std::vector<float>& params) {
  return std::make_unique<RpropFunction>(FfRpropOptions::from_snns(params));
}

}  // namespace nets
