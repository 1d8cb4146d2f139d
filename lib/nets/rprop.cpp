#include "lib/nets/rprop.h"

#include <algorithm>
#include <cmath>

#include "lib/nets/ff_gradient.h"
#include "lib/nets/training.h"
#include "lib/nets/vec16.h"

namespace nets {
namespace rprop_detail {

using namespace vec16;

// Below this float, and only below it, a float is below the double 1e-6:
// rprop_step's double comparison as a float one.
inline float below_1e6() {
  const float f = static_cast<float>(1e-6);
  return static_cast<double>(f) < 1e-6 ? std::nextafter(f, 1.0f) : f;
}

// training.h's rprop_step on 16 parameters, every rounding the same: the
// growth product in double, rounded to float once; the shrink product
// float(double(d) * 0.5) is one rounding of d / 2, as d * 0.5f is; the
// branches as selects of lanes (a lane whose q is not a number goes where
// the scalar form's comparisons send it).
NETS_INLINE void rprop_lanes(float* value, float* g, float* s, float* delta, float lambda, float delta_max,
                             float tiny, bool fixed) {
  const V w = load(value), sv = load(s), dv = load(delta);
  const V gv = load(g) + lambda * w;
  const V q = sv * gv;
  const VMask shrink = q > 0.0f, grow = q < 0.0f;
  V up = __builtin_convertvector(__builtin_convertvector(dv, VD) * 1.2, V);
  up = up > delta_max ? V{} + delta_max : up;  // (0 + delta_max is delta_max: it is never -0)
  V down = dv * 0.5f;
  down = down < tiny ? V{} + static_cast<float>(1e-6) : down;
  const V same_sign = gv < 0.0f ? dv : (gv > 0.0f ? -dv : sv);  // q == 0: a zero slope repeats the step
  const V step = grow ? (gv < 0.0f ? up : -up) : (shrink ? V{} : same_sign);
  store(delta, grow ? up : (shrink ? down : dv));
  store(s, step);
  store(g, V{});
  if (!fixed) store(value, w + step);
}

NETS_INLINE void rprop_run(float* value, float* g, float* s, float* delta, int n, float lambda, float delta_max,
                           bool fixed) {
  const float tiny = below_1e6();
  int i = 0;
  for (; i + kWidth <= n; i += kWidth) rprop_lanes(value + i, g + i, s + i, delta + i, lambda, delta_max, tiny, fixed);
  for (; i < n; ++i) {
    const float step = rprop_step(value[i], g[i], s[i], delta[i], lambda, delta_max);
    if (!fixed) value[i] = value[i] + step;
  }
}

__attribute__((target("avx512f,avx512dq,avx512vl,avx512bw"))) void rprop_avx512(float* value, float* g, float* s,
                                                                          float* delta, int n, float lambda,
                                                                          float delta_max, bool fixed) {
  rprop_run(value, g, s, delta, n, lambda, delta_max, fixed);
}
void rprop_portable(float* value, float* g, float* s, float* delta, int n, float lambda, float delta_max, bool fixed) {
  rprop_run(value, g, s, delta, n, lambda, delta_max, fixed);
}

}  // namespace rprop_detail

void rprop_steps(float* value, float* g, float* s, float* delta, int n, float lambda, float delta_max, bool fixed,
                 bool portable) {
  if (!portable && layered_avx512()) rprop_detail::rprop_avx512(value, g, s, delta, n, lambda, delta_max, fixed);
  else rprop_detail::rprop_portable(value, g, s, delta, n, lambda, delta_max, fixed);
}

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
  const float error =
      ff_gradient(layered_, reference_, net, state, patterns, order, FfGradientRule{}, slope_.data(), acc_);
  // MODI_rprop: hidden units, then outputs; a special unit's state moves on
  // but its bias and weights stay.
  if (reference_) {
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
  } else {
    // Each parameter's step reads only its own state, so the order is free:
    // runs of parameters side by side go as vectors.
    struct Run {
      int begin, end;
      bool fixed;
    };
    std::vector<Run> biases, links;
    auto add = [](std::vector<Run>& runs, int begin, int end, bool fixed) {
      if (!runs.empty() && runs.back().end == begin && runs.back().fixed == fixed) runs.back().end = end;
      else if (end > begin) runs.push_back(Run{begin, end, fixed});
    };
    for (const std::vector<int>* units : {&net.hidden, &net.outputs})
      for (int u : *units) {
        add(biases, u, u + 1, net.special[u] != 0);
        add(links, net.link_begin[u], net.link_begin[u + 1], net.special[u] != 0);
      }
    for (const Run& r : biases)
      rprop_steps(net.bias.data() + r.begin, slope_.data() + r.begin, step_.data() + r.begin,
                  update_.data() + r.begin, r.end - r.begin, lambda, delta_max, r.fixed);
    const size_t units = static_cast<size_t>(net.unit_count);
    for (const Run& r : links)
      rprop_steps(net.weight.data() + r.begin, slope_.data() + units + r.begin, step_.data() + units + r.begin,
                  update_.data() + units + r.begin, r.end - r.begin, lambda, delta_max, r.fixed);
  }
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
