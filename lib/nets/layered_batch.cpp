#include "lib/nets/layered_batch.h"

#include <algorithm>
#include <cstring>

#include "lib/nets/arith.h"
#include "lib/nets/exact_logistic.h"
#include "lib/nets/exact_tanh.h"

namespace nets {
namespace layered_batch_detail {

using namespace vec16;

constexpr int kChunk = 64;  // lanes (positions of the order) per chunk
constexpr int kChunkVectors = kChunk / kWidth;
// The chunks of one order are kept while they take at most this much.
constexpr size_t kCacheBytes = 32u << 20;

}  // namespace layered_batch_detail

struct PatternLanes::Layer {
  using Floats = vec16::Floats;
  int n = 0, m = 0, mp = 0, sources = 0;  // units, links per unit (padded), units in the layer before
  std::vector<int> units, first_link, perm;
  std::vector<int> link_of;  // per source position: the link that reads it, -1: none
  std::vector<int> read;     // the source positions some link reads
  // Groups of 16 links of one unit for the slope sums: unit, first link.
  struct Block {
    int j, i;
  };
  std::vector<Block> blocks;
  enum class Act { Logistic, TanH, PerUnit } act_kind = Act::PerUnit;
  std::vector<ActFunc> act_func;
  Floats net, out, delta;  // n × kChunk: unit j's lane t at j * kChunk + t
  Floats err;              // hidden layers: the error handed back by the next layer
  Floats active;           // the outputs: all bits set where the output counts
  Floats rows;             // layers after the first: kChunk × mp, lane t's source of link i at t * mp + i
  Floats tanh_in;          // TanH: one unit's net + bias
};

struct PatternLanes::Chunk {
  using Floats = vec16::Floats;
  int t0 = 0, lanes = 0;  // positions t0 .. t0 + lanes - 1 of the order
  Floats input;           // inputs × kChunk
  Floats target;          // outputs × kChunk
  Floats rows;            // the first layer's kChunk × mp
};

namespace layered_batch_detail {

using Layer = PatternLanes::Layer;
using Chunk = PatternLanes::Chunk;

// Units j0 .. j0 + U - 1: net inputs of NV vectors of lanes, each lane its
// links in memory order from 0; x: the layer before, source s's lane t at
// s * kChunk + t.
template <int U, int NV>
NETS_INLINE void sum_units(Layer& ly, const float* w, const float* x, int j0) {
  V acc[U][NV];
  const float* wu[U];
  for (int u = 0; u < U; ++u) {
    wu[u] = w + ly.first_link[j0 + u];
    for (int v = 0; v < NV; ++v) acc[u][v] = V{};
  }
  for (int i = 0; i < ly.m; ++i) {
    const float* xr = x + ly.perm[i] * kChunk;
    V xv[NV];
    for (int v = 0; v < NV; ++v) xv[v] = load(xr + v * kWidth);
    for (int u = 0; u < U; ++u) {
      const float wi = wu[u][i];
      for (int v = 0; v < NV; ++v) acc[u][v] = acc[u][v] + wi * xv[v];
    }
  }
  for (int u = 0; u < U; ++u)
    for (int v = 0; v < NV; ++v) store(ly.net.data() + (j0 + u) * kChunk + v * kWidth, acc[u][v]);
}

template <int U, int NV>
NETS_INLINE void sum_rest(Layer& ly, const float* w, const float* x, int j0, int rest) {
  if constexpr (U > 0) {
    if (rest == U) sum_units<U, NV>(ly, w, x, j0);
    else sum_rest<U - 1, NV>(ly, w, x, j0, rest);
  }
}

// As many units at once as 16 accumulators hold.
template <int NV>
NETS_INLINE void sum_layer(Layer& ly, const float* w, const float* x) {
  constexpr int U = 16 / NV;
  int j0 = 0;
  for (; j0 + U <= ly.n; j0 += U) sum_units<U, NV>(ly, w, x, j0);
  sum_rest<U - 1, NV>(ly, w, x, j0, ly.n - j0);
}

template <bool Avx512>
NETS_INLINE void activate(Layer& ly, const Network& net, int lanes) {
  for (int j = 0; j < ly.n; ++j) {
    const float bias = net.bias[ly.units[j]];
    const float* s = ly.net.data() + j * kChunk;
    float* out = ly.out.data() + j * kChunk;
    switch (ly.act_kind) {
      case Layer::Act::Logistic:
        if (Avx512) logistic_exact_avx512(s, bias, out, lanes);
        else logistic_exact_portable(s, bias, out, lanes);
        break;
      case Layer::Act::TanH:
        for (int t = 0; t < lanes; ++t) ly.tanh_in[t] = s[t] + bias;
        if (Avx512) tanh_exact_avx512(ly.tanh_in.data(), out, lanes);
        else tanh_exact(ly.tanh_in.data(), out, lanes);
        break;
      case Layer::Act::PerUnit:
        for (int t = 0; t < lanes; ++t) out[t] = activation(ly.act_func[j], s[t], bias);
        break;
    }
  }
}

// arith.h's derivative on 16 lanes of unit j (at index idx of its rows).
NETS_INLINE V derivative_lanes(const Layer& ly, const Network& net, int j, V out, int idx) {
  switch (ly.act_kind) {
    case Layer::Act::Logistic: {
      const VD a = __builtin_convertvector(out, VD);
      return __builtin_convertvector(a * (1.0 - a), V);
    }
    case Layer::Act::TanH: return __builtin_convertvector(1.0 - __builtin_convertvector(out * out, VD), V);
    case Layer::Act::PerUnit: break;
  }
  alignas(64) float d[kWidth];
  const float bias = net.bias[ly.units[j]];
  for (int t = 0; t < kWidth; ++t) d[t] = derivative(ly.act_func[j], out[t], ly.net[idx + t], bias);
  return load(d);
}

// The outputs' deltas (0 where an output does not count) and each lane's
// error, the outputs from the last to the first.
template <bool Offset, bool Tol>
NETS_INLINE void output_deltas(Layer& top, const Network& net, const float* target, int nv, float dmax,
                               float* error) {
  V e[kChunkVectors];
  for (int v = 0; v < nv; ++v) e[v] = V{};
  for (int k = top.n - 1; k >= 0; --k) {
    for (int v = 0; v < nv; ++v) {
      const int idx = k * kChunk + v * kWidth;
      const V out = load(top.out.data() + idx);
      const V d = load(target + idx) - out;
      VMask on = {};
      if (Tol) {
        const V size = (V)((VMask)d & 0x7fffffff);  // fabs
        on = ~(size <= dmax);  // not a number: counts
      }
      const V square = d * d;
      e[v] = Tol ? (on ? e[v] + square : e[v]) : e[v] + square;
      const V deriv = derivative_lanes(top, net, k, out, idx);
      V delta = Offset ? __builtin_convertvector(__builtin_convertvector(d, VD) *
                                                     (__builtin_convertvector(deriv, VD) + 0.1),
                                                 V)
                       : d * deriv;
      if (Tol) {
        delta = on ? delta : V{};
        store(top.active.data() + idx, (V)on);
      }
      store(top.delta.data() + idx, delta);
    }
  }
  for (int v = 0; v < nv; ++v) store(error + v * kWidth, e[v]);
}

template <bool Offset>
NETS_INLINE void hidden_deltas(Layer& ly, const Network& net, int nv) {
  for (int j = 0; j < ly.n; ++j)
    for (int v = 0; v < nv; ++v) {
      const int idx = j * kChunk + v * kWidth;
      const V s = load(ly.err.data() + idx);
      const V deriv = derivative_lanes(ly, net, j, load(ly.out.data() + idx), idx);
      const V delta = Offset ? __builtin_convertvector(
                                   (__builtin_convertvector(deriv, VD) + 0.1) * __builtin_convertvector(s, VD), V)
                             : deriv * s;
      store(ly.delta.data() + idx, delta);
    }
}

// The errors of the sources hs[0 .. H-1] of ly: sum over ly's units from the
// last to the first of weight * delta (Masked: only where the unit counts).
template <int H, int NV, bool Masked>
NETS_INLINE void hand_back_units(const Layer& ly, const float* w, float* err, const int* hs) {
  V acc[H][NV];
  int link[H];
  for (int h = 0; h < H; ++h) {
    link[h] = ly.link_of[hs[h]];
    for (int v = 0; v < NV; ++v) acc[h][v] = V{};
  }
  for (int k = ly.n - 1; k >= 0; --k) {
    const float* wk = w + ly.first_link[k];
    V d[NV];
    VMask on[NV];
    for (int v = 0; v < NV; ++v) {
      d[v] = load(ly.delta.data() + k * kChunk + v * kWidth);
      if (Masked) on[v] = load_mask(ly.active.data() + k * kChunk + v * kWidth);
    }
    for (int h = 0; h < H; ++h) {
      const float wh = wk[link[h]];
      for (int v = 0; v < NV; ++v) acc[h][v] = Masked ? (on[v] ? acc[h][v] + wh * d[v] : acc[h][v]) : acc[h][v] + wh * d[v];
    }
  }
  for (int h = 0; h < H; ++h)
    for (int v = 0; v < NV; ++v) store(err + hs[h] * kChunk + v * kWidth, acc[h][v]);
}

template <int H, int NV, bool Masked>
NETS_INLINE void hand_back_rest(const Layer& ly, const float* w, float* err, const int* hs, int rest) {
  if constexpr (H > 0) {
    if (rest == H) hand_back_units<H, NV, Masked>(ly, w, err, hs);
    else hand_back_rest<H - 1, NV, Masked>(ly, w, err, hs, rest);
  }
}

template <int NV, bool Masked>
NETS_INLINE void hand_back(const Layer& ly, const float* w, float* err) {
  constexpr int H = 16 / NV;
  const int count = static_cast<int>(ly.read.size());
  int h0 = 0;
  for (; h0 + H <= count; h0 += H) hand_back_units<H, NV, Masked>(ly, w, err, ly.read.data() + h0);
  hand_back_rest<H - 1, NV, Masked>(ly, w, err, ly.read.data() + h0, count - h0);
}

// G blocks of 16 link slopes each, summed over the chunk's lanes in order.
template <int G, bool Plus, bool Tol>
NETS_INLINE void slope_blocks(const Layer& ly, const float* rows, float* link_slope, const Layer::Block* b,
                              int lanes) {
  V g[G];
  alignas(64) float part[kWidth];  // a block running past its unit's links
  for (int q = 0; q < G; ++q) {
    const float* p = link_slope + ly.first_link[b[q].j] + b[q].i;
    if (b[q].i + kWidth <= ly.m) {
      g[q] = load(p);
    } else {
      std::memset(part, 0, sizeof part);
      std::memcpy(part, p, sizeof(float) * static_cast<size_t>(ly.m - b[q].i));
      g[q] = load(part);
    }
  }
  for (int t = 0; t < lanes; ++t) {
    const float* row = rows + t * ly.mp;
    for (int q = 0; q < G; ++q) {
      const int idx = b[q].j * kChunk + t;
      if (Tol && ly.active[idx] == 0.0f) continue;
      // Rprop and Quickprop sum (-delta) * out: the same as - delta * out
      // except for the sign of a not-a-number, which SNNS's order gives.
      const float d = Plus ? ly.delta[idx] : -ly.delta[idx];
      g[q] = g[q] + d * load(row + b[q].i);
    }
  }
  for (int q = 0; q < G; ++q) {
    float* p = link_slope + ly.first_link[b[q].j] + b[q].i;
    if (b[q].i + kWidth <= ly.m) {
      store(p, g[q]);
    } else {
      store(part, g[q]);
      std::memcpy(p, part, sizeof(float) * static_cast<size_t>(ly.m - b[q].i));
    }
  }
}

template <int G, bool Plus, bool Tol>
NETS_INLINE void slope_rest(const Layer& ly, const float* rows, float* link_slope, const Layer::Block* b, int lanes,
                            int rest) {
  if constexpr (G > 0) {
    if (rest == G) slope_blocks<G, Plus, Tol>(ly, rows, link_slope, b, lanes);
    else slope_rest<G - 1, Plus, Tol>(ly, rows, link_slope, b, lanes, rest);
  }
}

// The bias slopes of units j0 .. j0 + G - 1, each a chain over the lanes
// in order, G chains at once.
template <int G, bool Plus, bool Tol>
NETS_INLINE void bias_slopes(const Layer& ly, float* slope, int j0, int lanes) {
  float g[G];
  for (int q = 0; q < G; ++q) g[q] = slope[ly.units[j0 + q]];
  for (int t = 0; t < lanes; ++t)
    for (int q = 0; q < G; ++q) {
      const int idx = (j0 + q) * kChunk + t;
      if (Tol && ly.active[idx] == 0.0f) continue;
      g[q] = g[q] + (Plus ? ly.delta[idx] : -ly.delta[idx]);
    }
  for (int q = 0; q < G; ++q) slope[ly.units[j0 + q]] = g[q];
}

template <int G, bool Plus, bool Tol>
NETS_INLINE void bias_rest(const Layer& ly, float* slope, int j0, int lanes, int rest) {
  if constexpr (G > 0) {
    if (rest == G) bias_slopes<G, Plus, Tol>(ly, slope, j0, lanes);
    else bias_rest<G - 1, Plus, Tol>(ly, slope, j0, lanes, rest);
  }
}

template <bool Plus, bool Tol>
NETS_INLINE void add_slopes(const Layer& ly, const float* rows, float* slope, int unit_count, int lanes) {
  constexpr int G = 8;
  float* link_slope = slope + unit_count;
  const int count = static_cast<int>(ly.blocks.size());
  int q = 0;
  for (; q + G <= count; q += G) slope_blocks<G, Plus, Tol>(ly, rows, link_slope, ly.blocks.data() + q, lanes);
  slope_rest<G - 1, Plus, Tol>(ly, rows, link_slope, ly.blocks.data() + q, lanes, count - q);
  int j = 0;
  for (; j + G <= ly.n; j += G) bias_slopes<G, Plus, Tol>(ly, slope, j, lanes);
  bias_rest<G - 1, Plus, Tol>(ly, slope, j, lanes, ly.n - j);
}

// Lane t's sources of ly in link order, from the layer before.
NETS_INLINE void source_rows(Layer& ly, const Layer& before, int lanes) {
  for (int t = 0; t < lanes; ++t) {
    float* row = ly.rows.data() + t * ly.mp;
    for (int i = 0; i < ly.m; ++i) row[i] = before.out[ly.perm[i] * kChunk + t];
  }
}

// One chunk: forward, deltas, errors handed back, slopes; returns `error`
// with the chunk's patterns' errors added in order.
template <bool Avx512, bool Offset, bool Plus, bool Tol>
NETS_INLINE float chunk_pass(std::vector<Layer>& layers, const Chunk& c, const Network& net, float dmax, float* slope,
                             float error) {
  const int nv = (c.lanes + kWidth - 1) / kWidth;
  const int count = static_cast<int>(layers.size());
  const float* w = net.weight.data();
  for (int L = 0; L < count; ++L) {
    Layer& ly = layers[L];
    const float* x = L == 0 ? c.input.data() : layers[L - 1].out.data();
    switch (nv) {
      case 1: sum_layer<1>(ly, w, x); break;
      case 2: sum_layer<2>(ly, w, x); break;
      case 3: sum_layer<3>(ly, w, x); break;
      default: sum_layer<4>(ly, w, x); break;
    }
    activate<Avx512>(ly, net, nv * kWidth);
  }
  alignas(64) float e[kChunk];
  output_deltas<Offset, Tol>(layers.back(), net, c.target.data(), nv, dmax, e);
  for (int L = count - 1; L >= 0; --L) {
    Layer& ly = layers[L];
    const bool top = L == count - 1;
    if (!top) hidden_deltas<Offset>(ly, net, nv);
    if (L > 0) {
      float* err = layers[L - 1].err.data();
      if (top && Tol) {
        switch (nv) {
          case 1: hand_back<1, true>(ly, w, err); break;
          case 2: hand_back<2, true>(ly, w, err); break;
          case 3: hand_back<3, true>(ly, w, err); break;
          default: hand_back<4, true>(ly, w, err); break;
        }
      } else {
        switch (nv) {
          case 1: hand_back<1, false>(ly, w, err); break;
          case 2: hand_back<2, false>(ly, w, err); break;
          case 3: hand_back<3, false>(ly, w, err); break;
          default: hand_back<4, false>(ly, w, err); break;
        }
      }
      source_rows(ly, layers[L - 1], c.lanes);
    }
    const float* rows = L == 0 ? c.rows.data() : ly.rows.data();
    if (top) add_slopes<Plus, Tol>(ly, rows, slope, net.unit_count, c.lanes);
    else add_slopes<Plus, false>(ly, rows, slope, net.unit_count, c.lanes);
  }
  for (int t = 0; t < c.lanes; ++t) error = error + e[t];
  return error;
}

#define NETS_AVX512_TARGET __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw")))

template <bool Offset, bool Plus, bool Tol>
NETS_AVX512_TARGET float chunk_avx512(std::vector<Layer>& layers, const Chunk& c, const Network& net, float dmax,
                                      float* slope, float error) {
  return chunk_pass<true, Offset, Plus, Tol>(layers, c, net, dmax, slope, error);
}
template <bool Offset, bool Plus, bool Tol>
float chunk_portable(std::vector<Layer>& layers, const Chunk& c, const Network& net, float dmax, float* slope,
                     float error) {
  return chunk_pass<false, Offset, Plus, Tol>(layers, c, net, dmax, slope, error);
}

#undef NETS_AVX512_TARGET

using ChunkFunction = float (*)(std::vector<Layer>&, const Chunk&, const Network&, float, float*, float);

template <bool Offset, bool Plus, bool Tol>
ChunkFunction chunk_function(bool avx512) {
  return avx512 ? chunk_avx512<Offset, Plus, Tol> : chunk_portable<Offset, Plus, Tol>;
}

ChunkFunction chunk_function(bool avx512, const GradientRule& rule) {
  const bool tol = rule.dmax >= 0.0f;
  if (rule.prime_offset) {
    if (rule.plus) return tol ? chunk_function<true, true, true>(avx512) : chunk_function<true, true, false>(avx512);
    return tol ? chunk_function<true, false, true>(avx512) : chunk_function<true, false, false>(avx512);
  }
  if (rule.plus) return tol ? chunk_function<false, true, true>(avx512) : chunk_function<false, true, false>(avx512);
  return tol ? chunk_function<false, false, true>(avx512) : chunk_function<false, false, false>(avx512);
}

}  // namespace layered_batch_detail

PatternLanes::PatternLanes(const std::vector<Shape>& shapes, bool avx512) : avx512_(avx512) {
  using namespace layered_batch_detail;
  for (size_t L = 0; L < shapes.size(); ++L) {
    const Shape& shape = shapes[L];
    Layer ly;
    ly.units = shape.units;
    ly.first_link = shape.first_link;
    ly.perm = shape.perm;
    ly.act_func = shape.act_func;
    ly.n = static_cast<int>(ly.units.size());
    ly.m = static_cast<int>(ly.perm.size());
    ly.mp = padded(ly.m);
    ly.sources = shape.sources;
    ly.link_of.assign(static_cast<size_t>(ly.sources), -1);
    for (int i = 0; i < ly.m; ++i) ly.link_of[ly.perm[i]] = i;
    for (int h = 0; h < ly.sources; ++h)
      if (ly.link_of[h] >= 0) ly.read.push_back(h);
    for (int j = 0; j < ly.n; ++j)
      for (int i = 0; i < ly.m; i += kWidth) ly.blocks.push_back(Layer::Block{j, i});
    const auto all = [&](ActFunc f) {
      return std::all_of(ly.act_func.begin(), ly.act_func.end(), [f](ActFunc g) { return g == f; });
    };
    ly.act_kind = all(ActFunc::Logistic) ? Layer::Act::Logistic : all(ActFunc::TanH) ? Layer::Act::TanH : Layer::Act::PerUnit;
    for (vec16::Floats* f : {&ly.net, &ly.out, &ly.delta}) f->assign(ly.n * kChunk);
    if (L + 1 < shapes.size()) ly.err.assign(ly.n * kChunk);
    if (L + 1 == shapes.size()) ly.active.assign(ly.n * kChunk);
    if (L > 0) ly.rows.assign(kChunk * ly.mp);
    if (ly.act_kind == Layer::Act::TanH) ly.tanh_in.assign(kChunk);
    layers_.push_back(std::move(ly));
  }
  inputs_ = shapes.front().sources;
}

PatternLanes::~PatternLanes() = default;

void PatternLanes::fill_chunk(Chunk& c, const PatternData& patterns, const std::vector<int>& order, int t0) {
  using namespace layered_batch_detail;
  const Layer& first = layers_.front();
  c.t0 = t0;
  c.lanes = std::min(kChunk, static_cast<int>(order.size()) - t0);
  if (c.input.size() == 0) {
    c.input.assign(patterns.inputs * kChunk);
    c.target.assign(patterns.outputs * kChunk);
    c.rows.assign(kChunk * first.mp);
  }
  c.input.zero();
  c.target.zero();
  for (int t = 0; t < c.lanes; ++t) {
    const float* in = patterns.input_of(order[t0 + t]);
    const float* target = patterns.target_of(order[t0 + t]);
    for (int i = 0; i < patterns.inputs; ++i) c.input[i * kChunk + t] = in[i];
    for (int k = 0; k < patterns.outputs; ++k) c.target[k * kChunk + t] = target[k];
    float* row = c.rows.data() + t * first.mp;
    for (int i = 0; i < first.m; ++i) row[i] = in[first.perm[i]];
  }
}

void PatternLanes::prepare_chunks(const PatternData& patterns, const std::vector<int>& order) {
  using namespace layered_batch_detail;
  const int count = (static_cast<int>(order.size()) + kChunk - 1) / kChunk;
  const size_t bytes = sizeof(float) * static_cast<size_t>(count) * kChunk *
                       static_cast<size_t>(patterns.inputs + patterns.outputs + layers_.front().mp);
  if (bytes > kCacheBytes) {  // filled chunk by chunk
    cached_ = false;
    chunks_.resize(1);
    return;
  }
  // Bit for bit (-0 is not 0 here): the same values give the same chunks.
  const auto same = [](const auto& a, const auto& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(a[0]) * a.size()) == 0;
  };
  if (cached_ && same(order, cached_order_) && same(patterns.input, cached_input_) &&
      same(patterns.target, cached_target_))
    return;
  chunks_.resize(static_cast<size_t>(count));
  for (int c = 0; c < count; ++c) fill_chunk(chunks_[c], patterns, order, c * kChunk);
  cached_ = true;
  cached_order_ = order;
  cached_input_ = patterns.input;
  cached_target_ = patterns.target;
}

float PatternLanes::gradient(const Network& net, NetState& state, const PatternData& patterns,
                             const std::vector<int>& order, const GradientRule& rule, float* slope) {
  using namespace layered_batch_detail;
  if (order.empty()) return 0.0f;
  prepare_chunks(patterns, order);
  const ChunkFunction pass = chunk_function(avx512_, rule);
  float error = 0.0f;
  const int count = (static_cast<int>(order.size()) + kChunk - 1) / kChunk;
  for (int c = 0; c < count; ++c) {
    Chunk& chunk = cached_ ? chunks_[c] : chunks_[0];
    if (!cached_) fill_chunk(chunk, patterns, order, c * kChunk);
    error = pass(layers_, chunk, net, rule.dmax, slope, error);
  }
  // The last pattern's activations (Out_Identity: out = act).
  const int last = (static_cast<int>(order.size()) - 1) % kChunk;
  const float* input = patterns.input_of(order.back());
  for (int k = 0; k < inputs_; ++k) state.act[net.inputs[k]] = state.out[net.inputs[k]] = input[k];
  for (const Layer& ly : layers_)
    for (int j = 0; j < ly.n; ++j) state.act[ly.units[j]] = state.out[ly.units[j]] = ly.out[j * kChunk + last];
  return error;
}

}  // namespace nets
