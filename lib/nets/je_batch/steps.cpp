#include "lib/nets/je_batch/steps.h"

#include <algorithm>

#include "lib/nets/arith.h"

namespace nets::je_batch {
namespace {

float quickprop_delta_hidden(float deriv, float acc) {
  return static_cast<float>((static_cast<double>(deriv) + 0.1) * acc);
}

// Output units' out_t and deriv rows, and their last activations. The units
// of a block side by side from the slope rows, each sum in its links' memory
// order; from_rows blocks across patterns from their sources' rows.
void output_sums(const BatchPlan& plan, const Kernels& kernels, const Cycle& c, BatchWorkspace& w,
                 float* s, int begin, int end) {
  const Network& net = c.net;
  const size_t n = static_cast<size_t>(w.n), hidden = net.hidden.size();
  for (size_t bi = 0; bi < plan.slope_blocks.size(); ++bi) {
    const SlopeBlock& b = plan.slope_blocks[bi];
    if (!b.has_output) continue;
    const SlopeWeights& bw = w.weights.slope[bi];
    const size_t r_count = b.units.size(), j_count = b.sources.size();
    if (!w.source_rows[bi].empty()) {
      // Across patterns: each unit's sum in its links' order, 16 patterns at a time.
      for (size_t r = 0; r < r_count; ++r) {
        const int o = b.units[r];
        if (net.kind[o] != Kind::Output) continue;
        float* out = w.out_t.data() + o * n;
        float* deriv = w.deriv.data() + o * n;
        kernels.weighted_rows(w.source_rows[bi].data(), bw.unit_w.data() + r * j_count, static_cast<int>(j_count),
                              out, begin, end);
        const float bias = bw.bias[r];
        if (end == w.n)
          w.last_output_act[plan.trained_index[o] - hidden] = activation(net.act_func[o], out[n - 1], bias);
        if (b.identity_plus_bias) {
          for (int p = begin; p < end; ++p) out[p] = out[p] + bias, deriv[p] = 1.0f;
          continue;
        }
        for (int p = begin; p < end; ++p) {
          const float x = out[p];
          const float a = activation(net.act_func[o], x, bias);
          out[p] = output(net.out_func[o], a);
          deriv[p] = derivative(net.act_func[o], a, x, bias);
        }
      }
      continue;
    }
    for (int p = begin; p < end; ++p) {
      const float* x = w.slope_rows[bi] + static_cast<size_t>(p) * w.row_stride[bi];
      if (b.lanes == 4) {
        row_sums<4>(bw.padded.data(), b.column.data(), j_count, x, s);
      } else if (b.lanes == 8) {
        row_sums<8>(bw.padded.data(), b.column.data(), j_count, x, s);
      } else if (b.lanes == 12) {
        row_sums<12>(bw.padded.data(), b.column.data(), j_count, x, s);
      } else if (b.lanes == 16) {
        row_sums<16>(bw.padded.data(), b.column.data(), j_count, x, s);
      } else {
        std::fill(s, s + r_count, 0.0f);
        for (size_t j = 0; j < j_count; ++j)
          for (size_t r = 0; r < r_count; ++r) s[r] = s[r] + bw.w[j * r_count + r] * x[b.column[j]];
      }
      if (b.identity_plus_bias) {
        for (size_t r = 0; r < r_count; ++r) {
          const int o = b.units[r];
          const float a = s[r] + bw.bias[r];
          w.out_t[o * n + p] = a;
          w.deriv[o * n + p] = 1.0f;
        }
        if (p == w.n - 1)
          for (size_t r = 0; r < r_count; ++r)
            w.last_output_act[plan.trained_index[b.units[r]] - hidden] = s[r] + bw.bias[r];
        continue;
      }
      for (size_t r = 0; r < r_count; ++r) {
        const int o = b.units[r];
        if (net.kind[o] != Kind::Output) continue;
        const float a = activation(net.act_func[o], s[r], net.bias[o]);
        w.out_t[o * n + p] = output(net.out_func[o], a);
        w.deriv[o * n + p] = derivative(net.act_func[o], a, s[r], net.bias[o]);
        if (p == w.n - 1) w.last_output_act[plan.trained_index[o] - hidden] = a;
      }
    }
  }
}

// Errors and the outputs' error signals, last output first. Returns whether
// some output of some pattern lies within the tolerance.
bool output_errors(const Kernels& kernels, const Cycle& c, BatchWorkspace& w, int begin, int end) {
  const Network& net = c.net;
  const size_t n = static_cast<size_t>(w.n);
  std::fill(w.e.begin() + begin, w.e.begin() + end, 0.0f);
  bool any_skip = false;
  for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
    const int o = net.outputs[k];
    const float* target = c.patterns.target.data() + k;
    const size_t t_stride = static_cast<size_t>(c.patterns.outputs);
    any_skip = kernels.output_errors(target, t_stride, w.out_t.data() + o * n, w.deriv.data() + o * n, w.e.data(),
                                     w.delta.data() + o * n, w.skip.data() + k * n, c.quickprop, c.dmax, begin,
                                     end) ||
               any_skip;
  }
  return any_skip;
}

// The hidden units' error signals: from the outputs, then hidden unit to hidden unit, last first.
void back_propagate(const BatchPlan& plan, const Kernels& kernels, const Cycle& c, BatchWorkspace& w, bool any_skip,
                    int begin, int end) {
  const Network& net = c.net;
  const size_t n = static_cast<size_t>(w.n);
  if (!any_skip) {
    for (size_t i = 0; i < net.hidden.size(); ++i)
      kernels.weighted_rows(w.back_rows[i].data(), w.weights.back[i].data(), static_cast<int>(w.weights.back[i].size()),
                            w.acc.data() + net.hidden[i] * n, begin, end);
  } else {
    for (int h : net.hidden) std::fill(w.acc.begin() + h * n + begin, w.acc.begin() + h * n + end, 0.0f);
    for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
      const int o = net.outputs[k];
      const float* delta = w.delta.data() + o * n;
      const unsigned char* skip = w.skip.data() + k * n;
      for (int l = net.link_begin[o]; l < net.link_begin[o + 1]; ++l) {
        const int src = net.link_src[l];
        if (net.kind[src] != Kind::Hidden) continue;
        const float weight = net.weight[l];
        float* acc = w.acc.data() + src * n;
        for (int p = begin; p < end; ++p) acc[p] = skip[p] ? acc[p] : acc[p] + weight * delta[p];
      }
    }
  }
  // The sweep left TanH blocks' activations in deriv.
  for (const HiddenBlock& b : plan.hidden_blocks) {
    if (!b.uniform_tanh) continue;
    for (int u : b.units) {
      float* d = w.deriv.data() + u * n;
      for (int p = begin; p < end; ++p) d[p] = tanh_derivative(d[p]);
    }
  }
  for (auto it = net.hidden.rbegin(); it != net.hidden.rend(); ++it) {
    const int h = *it;
    const float* deriv = w.deriv.data() + h * n;
    const float* acc = w.acc.data() + h * n;
    float* delta = w.delta.data() + h * n;
    if (c.quickprop) {
      for (int p = begin; p < end; ++p) delta[p] = quickprop_delta_hidden(deriv[p], acc[p]);
    } else {
      for (int p = begin; p < end; ++p) delta[p] = deriv[p] * acc[p];
    }
    for (int l = net.link_begin[h]; l < net.link_begin[h + 1]; ++l) {
      const int src = net.link_src[l];
      if (net.kind[src] != Kind::Hidden) continue;
      const float weight = net.weight[l];
      float* to = w.acc.data() + src * n;
      for (int p = begin; p < end; ++p) to[p] = to[p] + weight * delta[p];
    }
  }
}

// The slope sums, each in pattern order; with a tolerance pattern after
// pattern, leaving out the outputs inside it.
void slope_sums(const BatchPlan& plan, const Kernels& kernels, const Cycle& c, BatchWorkspace& w, bool any_skip,
                int begin, int end) {
  const Network& net = c.net;
  const size_t n = static_cast<size_t>(w.n);
  float* tile = w.tiles.data();
  for (size_t bi = 0; bi < plan.slope_blocks.size(); ++bi) {
    const SlopeBlock& b = plan.slope_blocks[bi];
    const size_t r_count = b.units.size();
    if (!any_skip) {
      kernels.slopes(tile, static_cast<int>(r_count), b.stride, w.delta_rows[bi].data(), 1, w.slope_rows[bi],
                     w.row_stride[bi], begin, end);
      tile += r_count * b.stride;
      continue;
    }
    for (int p = begin; p < end; ++p) {
      const float* x = w.slope_rows[bi] + static_cast<size_t>(p) * w.row_stride[bi];
      for (size_t r = 0; r < r_count; ++r) {
        const int u = b.units[r];
        const int k = net.kind[u] == Kind::Output ? plan.trained_index[u] - static_cast<int>(net.hidden.size()) : -1;
        if (k >= 0 && w.skip[k * n + p]) continue;
        const float nd = -w.delta[u * n + p];
        float* t = tile + r * b.stride;
        for (int j = 0; j < b.stride; ++j) t[j] = t[j] + nd * x[j];  // x[bias_column] = 1
      }
    }
    tile += r_count * b.stride;
  }
}

}  // namespace

void across_patterns(const BatchPlan& plan, const Kernels& kernels, const Cycle& c, BatchWorkspace& w,
                     float* finish_sums, int begin, int end) {
  output_sums(plan, kernels, c, w, finish_sums, begin, end);
  const bool any_skip = output_errors(kernels, c, w, begin, end);
  back_propagate(plan, kernels, c, w, any_skip, begin, end);
  slope_sums(plan, kernels, c, w, any_skip, begin, end);
  float error = w.error;
  for (int p = begin; p < end; ++p) error = error + w.e[p];
  w.error = error;
}

void leave_outputs(const Cycle& c, const BatchWorkspace& w, NetState& state) {
  const size_t n = static_cast<size_t>(w.n);
  for (size_t k = 0; k < c.net.outputs.size(); ++k) {
    const int o = c.net.outputs[k];
    state.act[o] = w.last_output_act[k];
    state.out[o] = w.out_t[o * n + n - 1];
  }
}

}  // namespace nets::je_batch
