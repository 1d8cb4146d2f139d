#include "lib/nets/layered.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <immintrin.h>
#include <new>

#include "lib/nets/exact_logistic.h"
#include "lib/nets/exact_tanh.h"
#include "lib/nets/layered_batch.h"
#include "lib/nets/vec16.h"

namespace nets {
namespace layered_detail {

using namespace vec16;

}  // namespace layered_detail

struct LayeredNet::Layer {
  using Floats = vec16::Floats;
  int n = 0, np = 0;  // units, padded to the vector width
  int m = 0, mp = 0;  // links per unit, padded
  bool dense = true;             // every unit reads the same sources (each once), in the same order
  bool hidden_sources = false;   // the layer before is hidden: errors go back, memory-order copy kept
  enum class Act { Logistic, TanH, PerUnit } act_kind = Act::PerUnit;
  std::vector<int> units;        // network index by position
  std::vector<int> first_link;   // network link index of each unit's first link
  std::vector<ActFunc> act_func;
  std::vector<int> perm;         // dense: link i's source's position in the layer before
  std::vector<int> src_t;        // m × np, not dense: the source's position in the layer before
  std::vector<int> src_c;        // n × mp, not dense with hidden sources: the same in memory order
  Floats wt, ct;                 // m × np: weight and previous change of link i of unit j at i * np + j
  Floats w, c;                   // n × mp, hidden sources: the same at j * mp + i
  Floats bias, bias_change;
  Floats net, out;               // out = act (Out_Identity); padding 0
  Floats delta, learn, active;   // active: all bits set where the unit learns in this pattern
  Floats err;                    // hidden layers: the error handed back by the next layer
  Floats xg;                     // m × np, not dense: each link's source output
  Floats xp;                     // dense: link i's source output
  // The source outputs the forward pass and the steps read: xp (dense, one
  // per link), else xg or the first layer's row of the pattern in the cache.
  const float* xs = nullptr;
  Floats tanh_in;                // TanH: net + bias
  bool all_active = true;
};

namespace layered_detail {

using Layer = LayeredNet::Layer;

// A layer's net inputs and outputs from the outputs x of the layer before.
// Each lane is one unit's sum over its links in memory order, as SNNS sums.
template <int B>
NETS_INLINE void sum_block(const Layer& ly, int b0, float* s) {
  V acc[B];
  for (int b = 0; b < B; ++b) acc[b] = V{};
  const int np = ly.np;
  if (ly.dense) {
    for (int i = 0; i < ly.m; ++i) {
      const float* wr = ly.wt.data() + i * np + b0 * kWidth;
      const float xi = ly.xs[i];  // a scalar operand acts on every lane
      for (int b = 0; b < B; ++b) acc[b] = acc[b] + load(wr + b * kWidth) * xi;
    }
  } else {
    for (int i = 0; i < ly.m; ++i) {
      const float* wr = ly.wt.data() + i * np + b0 * kWidth;
      const float* xr = ly.xs + i * np + b0 * kWidth;
      for (int b = 0; b < B; ++b) acc[b] = acc[b] + load(wr + b * kWidth) * load(xr + b * kWidth);
    }
  }
  for (int b = 0; b < B; ++b) store(s + (b0 + b) * kWidth, acc[b]);
}

// g[k] = x[src[k]] for k < n (n a multiple of the vector width).
__attribute__((target("avx512f"))) void gather_avx512(const float* x, const int* src, float* g, int n) {
  for (int k = 0; k < n; k += kWidth)
    _mm512_store_ps(g + k, _mm512_i32gather_ps(_mm512_loadu_si512(src + k), x, 4));
}
void gather_portable(const float* x, const int* src, float* g, int n) {
  for (int k = 0; k < n; ++k) g[k] = x[src[k]];
}

// `gathered`: the layer's source outputs for this pattern, gathered before
// (nullptr: gathered here).
template <bool Avx512>
NETS_INLINE void forward_layer(Layer& ly, const float* x, const float* gathered) {
  const int np = ly.np;
  if (ly.dense) {
    for (int i = 0; i < ly.m; ++i) ly.xp[i] = x[ly.perm[i]];
    ly.xs = ly.xp.data();
  } else {
    if (gathered) {
      ly.xs = gathered;
    } else {
      (Avx512 ? gather_avx512 : gather_portable)(x, ly.src_t.data(), ly.xg.data(), ly.m * np);
      ly.xs = ly.xg.data();
    }
  }
  float* s = ly.net.data();
  const int blocks = np / kWidth;
  int b0 = 0;
  for (; b0 + 4 <= blocks; b0 += 4) sum_block<4>(ly, b0, s);
  switch (blocks - b0) {
    case 3: sum_block<3>(ly, b0, s); break;
    case 2: sum_block<2>(ly, b0, s); break;
    case 1: sum_block<1>(ly, b0, s); break;
    default: break;
  }
  float* out = ly.out.data();
  const float* bias = ly.bias.data();
  switch (ly.act_kind) {
    case Layer::Act::Logistic: logistic_exact(s, bias, out, ly.n); break;
    case Layer::Act::TanH:
      for (int j = 0; j < ly.n; ++j) ly.tanh_in[j] = s[j] + bias[j];
      tanh_exact(ly.tanh_in.data(), out, ly.n);
      break;
    case Layer::Act::PerUnit:
      for (int j = 0; j < ly.n; ++j) out[j] = activation(ly.act_func[j], s[j], bias[j]);
      break;
  }
}

// err[src] += w[k][i] * delta[k] for the layer's units k from the last to
// the first (the backward pass's order), with the weights as they are now;
// err is 0 before (only this layer hands errors to the one before).
// Dense layers: B vectors of sums by link position from b0 on, held in
// registers over k, then each put at its source.
template <int B>
NETS_INLINE void hand_back_block(const Layer& ly, float* err, int b0) {
  V e[B];
  for (int b = 0; b < B; ++b) e[b] = V{};
  for (int k = ly.n - 1; k >= 0; --k) {
    if (ly.active[k] == 0.0f) continue;
    const float* wr = ly.w.data() + k * ly.mp + b0 * kWidth;
    const float d = ly.delta[k];
    for (int b = 0; b < B; ++b) e[b] = e[b] + load(wr + b * kWidth) * d;
  }
  alignas(64) float sums[B * kWidth];
  for (int b = 0; b < B; ++b) store(sums + b * kWidth, e[b]);
  const int end = std::min(ly.m, (b0 + B) * kWidth);
  for (int i = b0 * kWidth; i < end; ++i) err[ly.perm[i]] = sums[i - b0 * kWidth];
}

NETS_INLINE void hand_back(const Layer& ly, float* err) {
  if (ly.dense) {
    const int blocks = ly.mp / kWidth;
    int b0 = 0;
    for (; b0 + 4 <= blocks; b0 += 4) hand_back_block<4>(ly, err, b0);
    switch (blocks - b0) {
      case 3: hand_back_block<3>(ly, err, b0); break;
      case 2: hand_back_block<2>(ly, err, b0); break;
      case 1: hand_back_block<1>(ly, err, b0); break;
      default: break;
    }
    return;
  }
  for (int k = ly.n - 1; k >= 0; --k) {
    if (ly.active[k] == 0.0f) continue;
    const float* wr = ly.w.data() + k * ly.mp;
    const int* src = ly.src_c.data() + k * ly.mp;
    for (int i = 0; i < ly.m; ++i) err[src[i]] = err[src[i]] + wr[i] * ly.delta[k];
  }
}

// The online step of the links i * np + b .. + 15 (transposed copy) with
// source outputs xv: one float for every lane (dense) or a vector.
template <bool Momentum, class X>
NETS_INLINE void step_lanes(Layer& ly, float* wr, float* cr, int b, X xv, float mu) {
  const V learn = load(ly.learn.data() + b);
  const V wv = load(wr + b);
  if constexpr (Momentum) {
    const V cv = learn * xv + mu * load(cr + b);
    if (ly.all_active) {
      store(cr + b, cv);
      store(wr + b, wv + cv);
    } else {
      const VMask on = load_mask(ly.active.data() + b);
      store(cr + b, on ? cv : load(cr + b));
      store(wr + b, on ? wv + cv : wv);
    }
  } else {
    const V nw = wv + learn * xv;
    store(wr + b, ly.all_active ? nw : (load_mask(ly.active.data() + b) ? nw : wv));
  }
}

// The online step of every link of the layer, in both copies.
template <bool Momentum>
NETS_INLINE void update_links(Layer& ly, const float* x, float mu) {
  const int np = ly.np;
  for (int i = 0; i < ly.m; ++i) {
    float* wr = ly.wt.data() + i * np;
    float* cr = ly.ct.data() + i * np;
    if (ly.dense) {
      const float xi = ly.xs[i];
      for (int b = 0; b < np; b += kWidth) step_lanes<Momentum>(ly, wr, cr, b, xi, mu);
    } else {
      const float* xr = ly.xs + i * np;
      for (int b = 0; b < np; b += kWidth) step_lanes<Momentum>(ly, wr, cr, b, load(xr + b), mu);
    }
  }
  if (!ly.hidden_sources) return;
  for (int k = 0; k < ly.n; ++k) {
    if (ly.active[k] == 0.0f) continue;
    const float learn = ly.learn[k];
    float* wr = ly.w.data() + k * ly.mp;
    float* cr = ly.c.data() + k * ly.mp;
    if (ly.dense) {
      for (int i = 0; i < ly.mp; i += kWidth) {
        if constexpr (Momentum) {
          const V cv = learn * load(ly.xs + i) + mu * load(cr + i);
          store(cr + i, cv);
          store(wr + i, load(wr + i) + cv);
        } else {
          store(wr + i, load(wr + i) + learn * load(ly.xs + i));
        }
      }
    } else {
      const int* src = ly.src_c.data() + k * ly.mp;
      for (int i = 0; i < ly.m; ++i) {
        if constexpr (Momentum) {
          cr[i] = learn * x[src[i]] + mu * cr[i];
          wr[i] = wr[i] + cr[i];
        } else {
          wr[i] = wr[i] + learn * x[src[i]];
        }
      }
    }
  }
}

// The batch functions' slope sums of the layer's links (transposed) and biases.
template <class X>
NETS_INLINE void slope_lanes(Layer& ly, float* gr, int b, X xv) {
  const V sum = load(gr + b) + load(ly.learn.data() + b) * xv;
  store(gr + b, ly.all_active ? sum : (load_mask(ly.active.data() + b) ? sum : load(gr + b)));
}

NETS_INLINE void add_slopes(Layer& ly, float* gt, float* gb) {
  const int np = ly.np;
  for (int j = 0; j < ly.n; ++j)
    if (ly.active[j] != 0.0f) gb[j] = gb[j] + ly.learn[j];
  for (int i = 0; i < ly.m; ++i) {
    float* gr = gt + i * np;
    if (ly.dense) {
      const float xi = ly.xs[i];
      for (int b = 0; b < np; b += kWidth) slope_lanes(ly, gr, b, xi);
    } else {
      const float* xr = ly.xs + i * np;
      for (int b = 0; b < np; b += kWidth) slope_lanes(ly, gr, b, load(xr + b));
    }
  }
}

struct OnlineArgs {
  const PatternData* patterns;
  const std::vector<int>* order;
  OnlineRule rule;
  const float* gathered;  // the first layer's gathered inputs per pattern, or nullptr
  size_t gathered_row;
};

template <bool Avx512, bool Momentum>
NETS_INLINE float online_impl(std::vector<Layer>& layers, const OnlineArgs& a) {
  const int count = static_cast<int>(layers.size());
  Layer& top = layers.back();
  const OnlineRule& r = a.rule;
  float sse = 0.0f;
  for (int p : *a.order) {
    const float* x = a.patterns->input_of(p);
    for (int L = 0; L < count; ++L) {
      forward_layer<Avx512>(layers[L], L == 0 ? x : layers[L - 1].out.data(),
                            L == 0 && a.gathered ? a.gathered + static_cast<size_t>(p) * a.gathered_row : nullptr);
      if (L + 1 < count) layers[L].err.zero();
    }
    // The outputs from the last to the first; one within dmax of its target learns nothing.
    const float* target = a.patterns->target_of(p);
    float sum = 0.0f;
    top.all_active = true;
    for (int k = top.n - 1; k >= 0; --k) {
      const float devit = target[k] - top.out[k];
      if (std::fabs(devit) <= r.dmax) {
        top.active[k] = 0.0f;
        top.delta[k] = top.learn[k] = 0.0f;
        top.all_active = false;
        continue;
      }
      reinterpret_cast<std::uint32_t&>(top.active[k]) = ~0u;
      sum = sum + devit * devit;
      float factor = derivative(top.act_func[k], top.out[k], top.net[k], top.bias[k]);
      if (Momentum) factor = factor + r.flat_spot;
      top.delta[k] = devit * factor;
    }
    for (int L = count - 1; L >= 0; --L) {
      Layer& ly = layers[L];
      if (L < count - 1) {
        for (int j = 0; j < ly.n; ++j) {
          float factor = derivative(ly.act_func[j], ly.out[j], ly.net[j], ly.bias[j]);
          if (Momentum) factor = factor + r.flat_spot;
          ly.delta[j] = factor * ly.err[j];
        }
      }
      for (int j = 0; j < ly.n; ++j) {
        if (ly.active[j] == 0.0f) continue;
        const float learn = r.eta * ly.delta[j];
        ly.learn[j] = learn;
        if (Momentum) {
          ly.bias_change[j] = learn + r.mu * ly.bias_change[j];
          ly.bias[j] = ly.bias[j] + ly.bias_change[j];
        } else {
          ly.bias[j] = ly.bias[j] + learn;
        }
      }
      const float* src = L == 0 ? x : layers[L - 1].out.data();
      if (ly.hidden_sources) hand_back(ly, layers[L - 1].err.data());
      update_links<Momentum>(ly, src, r.mu);
    }
    sse = sse + sum;
  }
  return sse;
}

struct GradientArgs {
  const PatternData* patterns;
  const std::vector<int>* order;
  GradientRule rule;
  std::vector<Floats>* slopes;  // per layer: m × np link slopes, then np bias slopes
  const float* gathered;
  size_t gathered_row;
};

template <bool Avx512, bool Offset, bool Plus>
NETS_INLINE float gradient_impl(std::vector<Layer>& layers, const GradientArgs& a) {
  const int count = static_cast<int>(layers.size());
  Layer& top = layers.back();
  float error = 0.0f;
  for (int p : *a.order) {
    const float* x = a.patterns->input_of(p);
    for (int L = 0; L < count; ++L) {
      forward_layer<Avx512>(layers[L], L == 0 ? x : layers[L - 1].out.data(),
                            L == 0 && a.gathered ? a.gathered + static_cast<size_t>(p) * a.gathered_row : nullptr);
      if (L + 1 < count) layers[L].err.zero();
    }
    const float* target = a.patterns->target_of(p);
    float e = 0.0f;
    top.all_active = true;
    for (int k = top.n - 1; k >= 0; --k) {
      const float d = target[k] - top.out[k];
      if (std::fabs(d) <= a.rule.dmax) {
        top.active[k] = 0.0f;
        top.delta[k] = top.learn[k] = 0.0f;
        top.all_active = false;
        continue;
      }
      reinterpret_cast<std::uint32_t&>(top.active[k]) = ~0u;
      e = e + d * d;
      const float deriv = derivative(top.act_func[k], top.out[k], top.net[k], top.bias[k]);
      const float delta =
          Offset ? static_cast<float>(d * (static_cast<double>(deriv) + 0.1)) : d * deriv;
      top.delta[k] = delta;
      top.learn[k] = Plus ? delta : -delta;  // what the slopes sum
    }
    for (int L = count - 1; L >= 0; --L) {
      Layer& ly = layers[L];
      if (L < count - 1) {
        for (int j = 0; j < ly.n; ++j) {
          const float deriv = derivative(ly.act_func[j], ly.out[j], ly.net[j], ly.bias[j]);
          const float delta =
              Offset ? static_cast<float>((static_cast<double>(deriv) + 0.1) * ly.err[j]) : deriv * ly.err[j];
          ly.delta[j] = delta;
          ly.learn[j] = Plus ? delta : -delta;
        }
      }
      Floats& g = (*a.slopes)[L];
      add_slopes(ly, g.data(), g.data() + ly.m * ly.np);
      if (ly.hidden_sources) hand_back(ly, layers[L - 1].err.data());
    }
    error = error + e;
  }
  return error;
}

#define NETS_AVX512_TARGET __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw")))

NETS_AVX512_TARGET float online_avx512(std::vector<Layer>& layers, const OnlineArgs& a) {
  return a.rule.momentum ? online_impl<true, true>(layers, a) : online_impl<true, false>(layers, a);
}
float online_portable(std::vector<Layer>& layers, const OnlineArgs& a) {
  return a.rule.momentum ? online_impl<false, true>(layers, a) : online_impl<false, false>(layers, a);
}

template <bool Offset, bool Plus>
NETS_AVX512_TARGET float gradient_avx512(std::vector<Layer>& layers, const GradientArgs& a) {
  return gradient_impl<true, Offset, Plus>(layers, a);
}
template <bool Offset, bool Plus>
float gradient_portable(std::vector<Layer>& layers, const GradientArgs& a) {
  return gradient_impl<false, Offset, Plus>(layers, a);
}

#undef NETS_AVX512_TARGET

// The net's weights (and changes) into the layers' copies, padding zero.
void load_layer(Layer& ly, const Network& net, const float* change, int units) {
  for (int j = 0; j < ly.n; ++j) {
    const int u = ly.units[j];
    ly.bias[j] = net.bias[u];
    ly.bias_change[j] = change ? change[u] : 0.0f;
    for (int i = 0; i < ly.m; ++i) {
      const int l = ly.first_link[j] + i;
      ly.wt[i * ly.np + j] = net.weight[l];
      ly.ct[i * ly.np + j] = change ? change[units + l] : 0.0f;
      if (ly.hidden_sources) {
        ly.w[j * ly.mp + i] = net.weight[l];
        ly.c[j * ly.mp + i] = change ? change[units + l] : 0.0f;
      }
    }
  }
  for (int j = 0; j < ly.np; ++j) reinterpret_cast<std::uint32_t&>(ly.active[j]) = j < ly.n ? ~0u : 0u;
  ly.learn.zero();
  ly.delta.zero();
  ly.out.zero();
  ly.all_active = true;
}

// The last pattern's activations and outputs into `state`.
void store_state(const std::vector<Layer>& layers, const Network& net, NetState& state, const float* input) {
  for (size_t k = 0; k < net.inputs.size(); ++k) {
    const int u = net.inputs[k];
    state.act[u] = state.out[u] = input[k];  // Out_Identity
  }
  for (const Layer& ly : layers)
    for (int j = 0; j < ly.n; ++j) state.act[ly.units[j]] = state.out[ly.units[j]] = ly.out[j];
}

}  // namespace layered_detail

LayeredNet::~LayeredNet() = default;

bool layered_avx512() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  return yes;
}

std::unique_ptr<LayeredNet> LayeredNet::plan(const Network& net, std::string* why, bool portable) {
  using namespace layered_detail;
  auto refuse = [&](const std::string& reason) -> std::unique_ptr<LayeredNet> {
    if (why) *why = reason;
    return nullptr;
  };
  if (!net.contexts.empty()) return refuse("context units");
  for (int u = 0; u < net.unit_count; ++u) {
    if (net.special[u]) return refuse("special (si/so) units");
    if (net.out_func[u] != OutFunc::Identity) return refuse("an output function other than Out_Identity");
    if (net_kind(net.act_func[u]) != NetKind::Sum) return refuse("an activation function whose net input is not the weighted sum");
  }
  for (int u : net.inputs)
    if (net.link_begin[u + 1] != net.link_begin[u]) return refuse("input units with links");
  // Layer numbers: inputs 0, every other unit one more than all its sources.
  std::vector<int> layer_of(static_cast<size_t>(net.unit_count), -1), position(static_cast<size_t>(net.unit_count), -1);
  for (size_t k = 0; k < net.inputs.size(); ++k) layer_of[net.inputs[k]] = 0, position[net.inputs[k]] = static_cast<int>(k);
  std::vector<std::vector<int>> members(1, net.inputs);
  auto place = [&](int u) -> bool {
    int layer = 1;
    const int begin = net.link_begin[u], end = net.link_begin[u + 1];
    if (end > begin) {
      const int first = layer_of[net.link_src[begin]];
      if (first < 0) return false;
      for (int l = begin; l < end; ++l)
        if (layer_of[net.link_src[l]] != first) return false;
      layer = first + 1;
    }
    if (layer < static_cast<int>(members.size()) - 1) return false;  // the lists hold the layers in turn
    if (layer == static_cast<int>(members.size())) members.emplace_back();
    layer_of[u] = layer;
    position[u] = static_cast<int>(members[layer].size());
    members[layer].push_back(u);
    return true;
  };
  for (int u : net.hidden)
    if (!place(u)) return refuse("links that skip a layer, or hidden units not in layer order");
  const int hidden_layers = static_cast<int>(members.size()) - 1;
  if (net.outputs.empty()) return refuse("no output units");
  for (int u : net.outputs) {
    if (!place(u)) return refuse("an output reading another output, or links that skip a layer");
    if (layer_of[u] != hidden_layers + 1) return refuse("outputs in different layers (shortcut links)");
  }
  std::unique_ptr<LayeredNet> plan(new LayeredNet);
  plan->avx512_ = !portable && layered_avx512();
  plan->link_begin_ = net.link_begin;
  plan->link_src_ = net.link_src;
  plan->act_func_ = net.act_func;
  plan->out_func_ = net.out_func;
  plan->special_ = net.special;
  for (size_t L = 1; L < members.size(); ++L) {
    Layer ly;
    ly.units = members[L];
    ly.n = static_cast<int>(ly.units.size());
    ly.np = padded(ly.n);
    const int u0 = ly.units[0];
    ly.m = net.link_begin[u0 + 1] - net.link_begin[u0];
    ly.mp = padded(ly.m);
    ly.hidden_sources = L > 1;
    for (int u : ly.units) {
      const int begin = net.link_begin[u];
      if (net.link_begin[u + 1] - begin != ly.m) return refuse("units of one layer with different numbers of links");
      ly.first_link.push_back(begin);
      ly.act_func.push_back(net.act_func[u]);
      for (int i = 0; i < ly.m && ly.dense; ++i)
        if (net.link_src[begin + i] != net.link_src[ly.first_link[0] + i]) ly.dense = false;
    }
    if (ly.dense) {  // and no source twice
      std::vector<char> seen(members[L - 1].size(), 0);
      for (int i = 0; i < ly.m; ++i) {
        const int pos = position[net.link_src[ly.first_link[0] + i]];
        if (seen[pos]) ly.dense = false;
        seen[pos] = 1;
        ly.perm.push_back(pos);
      }
      if (ly.dense) ly.xp.assign(ly.m);
    }
    const bool all_logistic = std::all_of(ly.act_func.begin(), ly.act_func.end(), [](ActFunc f) { return f == ActFunc::Logistic; });
    const bool all_tanh = std::all_of(ly.act_func.begin(), ly.act_func.end(), [](ActFunc f) { return f == ActFunc::TanH; });
    ly.act_kind = all_logistic ? Layer::Act::Logistic : all_tanh ? Layer::Act::TanH : Layer::Act::PerUnit;
    if (!ly.dense) {
      ly.src_t.assign(static_cast<size_t>(ly.m * ly.np), 0);
      if (ly.hidden_sources) ly.src_c.assign(static_cast<size_t>(ly.n * ly.mp), 0);
      for (int j = 0; j < ly.n; ++j)
        for (int i = 0; i < ly.m; ++i) {
          const int pos = position[net.link_src[ly.first_link[j] + i]];
          ly.src_t[i * ly.np + j] = pos;
          if (ly.hidden_sources) ly.src_c[j * ly.mp + i] = pos;
        }
      ly.xg.assign(ly.m * ly.np);
    }
    ly.wt.assign(ly.m * ly.np);
    ly.ct.assign(ly.m * ly.np);
    if (ly.hidden_sources) {
      ly.w.assign(ly.n * ly.mp);
      ly.c.assign(ly.n * ly.mp);
    }
    for (Floats* f : {&ly.bias, &ly.bias_change, &ly.net, &ly.out, &ly.delta, &ly.learn, &ly.active, &ly.err})
      f->assign(ly.n);
    if (ly.act_kind == Layer::Act::TanH) ly.tanh_in.assign(ly.n);
    plan->layers_.push_back(std::move(ly));
  }
  if (std::all_of(plan->layers_.begin(), plan->layers_.end(), [](const Layer& ly) { return ly.dense; })) {
    std::vector<PatternLanes::Shape> shapes;
    for (size_t L = 0; L < plan->layers_.size(); ++L) {
      const Layer& ly = plan->layers_[L];
      shapes.push_back(PatternLanes::Shape{ly.units, ly.first_link, ly.perm, static_cast<int>(members[L].size()),
                                           ly.act_func});
    }
    plan->lanes_ = std::make_unique<PatternLanes>(shapes, plan->avx512_);
  }
  return plan;
}

void LayeredNet::use_unit_lanes() { lanes_.reset(); }

size_t LayeredNet::gathered_row() const { return static_cast<size_t>(layers_[0].m) * layers_[0].np; }

const float* LayeredNet::gathered_inputs(const PatternData& patterns) {
  const Layer& first = layers_[0];
  const size_t size = gathered_row() * static_cast<size_t>(patterns.count);
  // Up to 16 MB; a larger set is gathered pattern by pattern.
  if (first.dense || size > (16u << 20) / sizeof(float)) return nullptr;
  // The same patterns as before, value for value: the cache holds.
  if (cached_input_.size() == patterns.input.size() && !gathered_.empty() &&
      std::memcmp(cached_input_.data(), patterns.input.data(), sizeof(float) * cached_input_.size()) == 0)
    return gathered_.data();
  cached_input_ = patterns.input;
  gathered_.resize(size);
  for (int p = 0; p < patterns.count; ++p)
    layered_detail::gather_portable(patterns.input_of(p), first.src_t.data(), gathered_.data() + p * gathered_row(),
                                    static_cast<int>(gathered_row()));
  return gathered_.data();
}

std::string LayeredNet::summary() const {
  std::string text = std::to_string(link_begin_.size() - 1 - [this] {
    size_t units = 0;
    for (const Layer& ly : layers_) units += static_cast<size_t>(ly.n);
    return units;
  }()) + " inputs";
  for (const Layer& ly : layers_)
    text += " -> " + std::to_string(ly.n) + " (" + std::to_string(ly.m) + " links each, " +
            (ly.dense ? "dense" : "gathered") + ")";
  return text;
}

bool LayeredNet::fits(const Network& net) const {
  return net.link_begin == link_begin_ && net.link_src == link_src_ && net.act_func == act_func_ &&
         net.out_func == out_func_ && net.special == special_ && net.contexts.empty();
}

float LayeredNet::online_cycle(Network& net, NetState& state, const PatternData& patterns,
                               const std::vector<int>& order, const OnlineRule& rule, float* change) {
  using namespace layered_detail;
  const float* changes = rule.momentum ? change : nullptr;
  for (Layer& ly : layers_) load_layer(ly, net, changes, net.unit_count);
  const OnlineArgs args{&patterns, &order, rule, gathered_inputs(patterns), gathered_row()};
  const float sse = avx512_ ? online_avx512(layers_, args) : online_portable(layers_, args);
  for (Layer& ly : layers_) {
    for (int j = 0; j < ly.n; ++j) {
      const int u = ly.units[j];
      net.bias[u] = ly.bias[j];
      if (changes) change[u] = ly.bias_change[j];
      for (int i = 0; i < ly.m; ++i) {
        const int l = ly.first_link[j] + i;
        net.weight[l] = ly.wt[i * ly.np + j];
        if (changes) change[net.unit_count + l] = ly.ct[i * ly.np + j];
      }
    }
  }
  if (!order.empty()) store_state(layers_, net, state, patterns.input_of(order.back()));
  return sse;
}

float LayeredNet::gradient(const Network& net, NetState& state, const PatternData& patterns,
                           const std::vector<int>& order, const GradientRule& rule, float* slope) {
  using namespace layered_detail;
  if (lanes_) return lanes_->gradient(net, state, patterns, order, rule, slope);
  std::vector<Floats> slopes(layers_.size());
  for (size_t L = 0; L < layers_.size(); ++L) {
    Layer& ly = layers_[L];
    load_layer(ly, net, nullptr, net.unit_count);
    slopes[L].assign(ly.m * ly.np + ly.np);
    float* g = slopes[L].data();
    for (int j = 0; j < ly.n; ++j) {
      g[ly.m * ly.np + j] = slope[ly.units[j]];
      for (int i = 0; i < ly.m; ++i) g[i * ly.np + j] = slope[net.unit_count + ly.first_link[j] + i];
    }
  }
  const GradientArgs args{&patterns, &order, rule, &slopes, gathered_inputs(patterns), gathered_row()};
  float error;
  if (avx512_) {
    error = rule.prime_offset ? (rule.plus ? gradient_avx512<true, true>(layers_, args)
                                           : gradient_avx512<true, false>(layers_, args))
                              : (rule.plus ? gradient_avx512<false, true>(layers_, args)
                                           : gradient_avx512<false, false>(layers_, args));
  } else {
    error = rule.prime_offset ? (rule.plus ? gradient_portable<true, true>(layers_, args)
                                           : gradient_portable<true, false>(layers_, args))
                              : (rule.plus ? gradient_portable<false, true>(layers_, args)
                                           : gradient_portable<false, false>(layers_, args));
  }
  for (size_t L = 0; L < layers_.size(); ++L) {
    const Layer& ly = layers_[L];
    const float* g = slopes[L].data();
    for (int j = 0; j < ly.n; ++j) {
      slope[ly.units[j]] = g[ly.m * ly.np + j];
      for (int i = 0; i < ly.m; ++i) slope[net.unit_count + ly.first_link[j] + i] = g[i * ly.np + j];
    }
  }
  if (!order.empty()) store_state(layers_, net, state, patterns.input_of(order.back()));
  return error;
}

}  // namespace nets
