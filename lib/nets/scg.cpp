#include "lib/nets/scg.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "lib/nets/ff_gradient.h"

namespace nets {
namespace {

// SNNS's product_of_xt_by_y: a float sum in index order.
float scg_dot(const std::vector<float>& x, const std::vector<float>& y) {
  float sum = 0.0f;
  for (size_t i = 0; i < x.size(); ++i) sum = sum + x[i] * y[i];
  return sum;
}

// sqrt of a float sum: the root in double, rounded when stored.
float scg_norm(const std::vector<float>& x) { return static_cast<float>(std::sqrt(static_cast<double>(scg_dot(x, x)))); }

}  // namespace

ScgOptions ScgOptions::from_snns(const std::vector<float>& params) {
  const std::vector<float> p = ff_parameters("SCG", params, 4);
  return ScgOptions{p[0], p[1], p[2], p[3]};
}

// compute_gradient: BackpropBatch's pass summed into value_a (cleared first
// on every unit and link), then scaled by -2.0 (exact) into the gradient.
float ScgFunction::gradient(Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order) {
  std::fill(value_a_.begin(), value_a_.end(), 0.0f);
  FfGradientRule rule;
  rule.dmax = options_.dmax;
  rule.plus = true;
  const float error = ff_gradient(layered_, reference_, net, state, patterns, order, rule, value_a_.data(), acc_);
  for (size_t i = 0; i < index_.size(); ++i)
    gradient_[i] = static_cast<float>(-2.0 * static_cast<double>(value_a_[static_cast<size_t>(index_[i])]));
  return error;
}

float ScgFunction::train_cycle(Network& net, NetState& state, const PatternData& patterns,
                               const std::vector<int>& order) {
  check_feed_forward(net, patterns, "SCG");
  // The defaults are double constants, rounded to the float parameters.
  const float sigma1 = options_.sigma1 == 0.0f ? static_cast<float>(1e-4) : options_.sigma1;
  const float lambda1 = options_.lambda1 == 0.0f ? static_cast<float>(1e-6) : options_.lambda1;
  const float tolerance = options_.tolerance == 0.0f ? static_cast<float>(1e-8) : options_.tolerance;
  const bool start = net_modified_ || init_flags_;
  if (start || value_a_.size() != static_cast<size_t>(net.parameter_count())) {
    index_.clear();
    for (int u = 0; u < net.unit_count; ++u) {
      if (net.kind[u] == Kind::Input || net.special[u]) continue;
      index_.push_back(u);
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) index_.push_back(net.unit_count + l);
    }
    const size_t n = index_.size();
    for (auto* v : {&gradient_, &old_gradient_, &p_, &r_, &old_weights_, &step_}) v->assign(n, 0.0f);
    value_a_.assign(static_cast<size_t>(net.parameter_count()), 0.0f);
  }
  // SCG clears "net modified" itself, the kernel the other two flags.
  net_modified_ = init_flags_ = false;
  auto param = [&](size_t i) -> float& {
    const int j = index_[i];
    return j < net.unit_count ? net.bias[j] : net.weight[j - net.unit_count];
  };
  const size_t n = index_.size();

  if (start || restart_) {
    lambda_ = lambda1;
    lambda_bar_ = 0.0f;
    success_ = true;
    k_ = 1;
    restart_ = false;
    count_under_tolerance_ = 0;
  }
  if (start) {
    current_error_ = gradient(net, state, patterns, order);
    for (size_t i = 0; i < n; ++i) p_[i] = r_[i] = -gradient_[i];
    norm_of_rk_ = scg_norm(r_);
    stopped_ = false;
  }
  if (stopped_) return current_error_;

  if (success_) {
    // Second-order information: the gradient at w + sigma p.
    norm_of_p_2_ = scg_dot(p_, p_);
    if (norm_of_p_2_ <= tolerance * tolerance) {
      stopped_ = true;
      ++k_;
      return current_error_;
    }
    const float sigma = static_cast<float>(static_cast<double>(sigma1) / std::sqrt(static_cast<double>(norm_of_p_2_)));
    for (size_t i = 0; i < n; ++i) {
      old_gradient_[i] = gradient_[i];
      old_weights_[i] = param(i);
    }
    old_error_ = current_error_;
    for (size_t i = 0; i < n; ++i) param(i) = param(i) + sigma * p_[i];
    current_error_ = gradient(net, state, patterns, order);
    for (size_t i = 0; i < n; ++i) step_[i] = (gradient_[i] - old_gradient_[i]) / sigma;
    delta_ = scg_dot(p_, step_);
  }
  // Scale delta; make the Hessian positive definite where it is not.
  delta_ = delta_ + (lambda_ - lambda_bar_) * norm_of_p_2_;
  if (delta_ <= 0.0f) {
    lambda_bar_ = static_cast<float>(2.0 * static_cast<double>(lambda_ - delta_ / norm_of_p_2_));
    delta_ = -delta_ + lambda_ * norm_of_p_2_;
    lambda_ = lambda_bar_;
  }
  const float mu = scg_dot(p_, r_);
  const float alpha = mu / delta_;
  for (size_t i = 0; i < n; ++i) param(i) = old_weights_[i] + alpha * p_[i];
  current_error_ = gradient(net, state, patterns, order);

  // The comparison parameter: the difference of two floats, the rest double.
  const float grand_delta = static_cast<float>(2.0 * static_cast<double>(delta_) *
                                               static_cast<double>(old_error_ - current_error_) /
                                               static_cast<double>(mu * mu));
  bool under_tolerance = false;
  if (grand_delta >= 0.0f) {
    // The step succeeds; SCG stays at w + alpha p.
    under_tolerance = 2.0 * std::fabs(static_cast<double>(old_error_ - current_error_)) <=
                      static_cast<double>(tolerance) * (std::fabs(static_cast<double>(old_error_)) +
                                                        std::fabs(static_cast<double>(current_error_)) + 1e-10);
    norm_of_rk_ = scg_norm(r_);  // |r(k)|, before r moves on
    float r_sum = 0.0f;
    for (size_t i = 0; i < n; ++i) {
      const float next = -gradient_[i];
      r_sum = r_sum + next * r_[i];
      r_[i] = next;
    }
    lambda_bar_ = 0.0f;
    success_ = true;
    if (static_cast<size_t>(k_) >= n) {
      restart_ = true;
      p_ = r_;
    } else {
      const float beta = (scg_dot(r_, r_) - r_sum) / mu;
      for (size_t i = 0; i < n; ++i) p_[i] = r_[i] + beta * p_[i];
      restart_ = false;
    }
    if (grand_delta >= 0.75f) lambda_ = static_cast<float>(static_cast<double>(lambda_) / 4.0);
  } else {
    // No reduction: back to w(k), whose error stands.
    for (size_t i = 0; i < n; ++i) param(i) = old_weights_[i];
    current_error_ = old_error_;
    lambda_bar_ = lambda_;
    success_ = false;
  }
  if (grand_delta < 0.25f) lambda_ = lambda_ + delta_ * (1.0f - grand_delta) / norm_of_p_2_;
  if (lambda_ > FLT_MAX) lambda_ = FLT_MAX;

  count_under_tolerance_ = under_tolerance ? count_under_tolerance_ + 1 : 0;
  stopped_ = count_under_tolerance_ > 2 || norm_of_rk_ <= tolerance;
  if (stopped_) count_under_tolerance_ = 0;
  ++k_;
  return current_error_;
}

float ScgFunction::test(const Network& net, NetState& state, const PatternData& patterns,
                        const std::vector<int>& order) {
  check_feed_forward(net, patterns, "SCG");
  const float error = ff_test_error(net, state, patterns, order, options_.lambda1);
  init_flags_ = false;
  return error;
}

std::unique_ptr<LearningFunction> make_scg(const std::vector<float>& params) {
  return std::make_unique<ScgFunction>(ScgOptions::from_snns(params));
}

}  // namespace nets
