#include "lib/elman/batch_gradient.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <immintrin.h>
#include <thread>

#include "lib/elman/exact_tanh.h"

// GCC 12's AVX-512 intrinsics take an undefined vector as the unused merge
// source, and warn about it once inlined under a target attribute.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace elman {
namespace {

constexpr int kChunk = 64;  // patterns the second thread takes at a time

bool same_sources(const ElmanNetwork& net, int a, int b) {
  const int na = net.link_begin[a + 1] - net.link_begin[a];
  if (na != net.link_begin[b + 1] - net.link_begin[b]) return false;
  for (int j = 0; j < na; ++j)
    if (net.link_src[net.link_begin[a] + j] != net.link_src[net.link_begin[b] + j]) return false;
  return true;
}

// The register kernels' copy of a block's weights: L lanes per position.
template <typename Block>
void pad_links(Block& b) {
  const size_t r_count = b.units.size(), j_count = b.w_link.size() / std::max<size_t>(r_count, 1);
  b.lanes = r_count <= 16 ? static_cast<int>((r_count + 3) / 4 * 4) : 0;
  b.padded_link.clear();
  if (!b.lanes) return;
  b.padded_link.assign(static_cast<size_t>(b.lanes) * j_count, -1);
  for (size_t r = 0; r < r_count; ++r)
    for (size_t j = 0; j < j_count; ++j) b.padded_link[j * b.lanes + r] = b.w_link[j * r_count + r];
}

// Consecutive units of `order` with identical source lists form one block.
// (Units with one source list cannot feed each other: that would be a loop.)
template <typename Block>
std::vector<Block> blocks_of(const ElmanNetwork& net, const std::vector<int>& order) {
  std::vector<Block> blocks;
  for (int u : order) {
    if (blocks.empty() || !same_sources(net, blocks.back().units[0], u)) {
      Block b;
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) b.sources.push_back(net.link_src[l]);
      blocks.push_back(b);
    }
    blocks.back().units.push_back(u);
  }
  for (Block& b : blocks) {
    const size_t r_count = b.units.size(), j_count = b.sources.size();
    b.column.resize(j_count);
    for (size_t j = 0; j < j_count; ++j) b.column[j] = static_cast<int>(j);
    b.bias_column = static_cast<int>(j_count);
    for (int u : b.units) b.has_output = b.has_output || net.kind[u] == Kind::Output;
    b.uniform_tanh = true;
    b.identity_plus_bias = true;
    for (int u : b.units)
      b.identity_plus_bias = b.identity_plus_bias && net.kind[u] == Kind::Output &&
                             net.act_func[u] == ActFunc::IdentityPlusBias && net.out_func[u] == OutFunc::Identity;
    for (int u : b.units)
      b.uniform_tanh = b.uniform_tanh && net.act_func[u] == ActFunc::TanH && net.out_func[u] == OutFunc::Identity;
    b.w_link.resize(r_count * j_count);
    for (size_t r = 0; r < r_count; ++r)
      for (size_t j = 0; j < j_count; ++j) b.w_link[j * r_count + r] = net.link_begin[b.units[r]] + static_cast<int>(j);
    pad_links(b);
  }
  return blocks;
}

// The sums of a block of at most L units, kept in registers, from sources
// laid out in one row; lanes beyond the block's units carry zero weights and
// come out 0. All L lanes are written.
using Float4 = float __attribute__((vector_size(16)));
using Float8 = float __attribute__((vector_size(32)));
using Float16 = float __attribute__((vector_size(64)));

// L/4 vectors of four lanes: plain IEEE float lanes, each s = s + w * x.
template <int L, typename Block>
void row_sums(const Block& b, const float* x, float* result) {
  constexpr int V = L / 4;
  Float4 s[V] = {};
  const float* w = b.padded.data();
  for (size_t j = 0; j < b.sources.size(); ++j) {
    const float v = x[b.column[j]];
    for (int i = 0; i < V; ++i) {
      Float4 wi;
      std::memcpy(&wi, w + 4 * i, sizeof wi);
      s[i] = s[i] + wi * v;
    }
    w += L;
  }
  std::memcpy(result, s, sizeof s);
}

// The same, gathering the sources from the units' outputs.
template <int L, typename Block>
void block_sums(const Block& b, const float* out, float* result) {
  constexpr int V = L / 4;
  Float4 s[V] = {};
  const float* w = b.padded.data();
  for (int src : b.sources) {
    const float v = out[src];
    for (int i = 0; i < V; ++i) {
      Float4 wi;
      std::memcpy(&wi, w + 4 * i, sizeof wi);
      s[i] = s[i] + wi * v;
    }
    w += L;
  }
  std::memcpy(result, s, sizeof s);
}

// Column j takes source `source`: extends the last run if both continue it.
void add_to_runs(std::vector<ColumnRun>& runs, int column, int source) {
  if (!runs.empty()) {
    ColumnRun& r = runs.back();
    if (r.column + r.length == column) {
      if (r.length == 1 && (source == r.source + 1 || source == r.source - 1)) r.step = source - r.source;
      if (source == r.source + r.step * r.length) {
        ++r.length;
        return;
      }
    }
  }
  runs.push_back({column, source, 1, 1});
}

void copy_runs(const std::vector<ColumnRun>& runs, const float* from, float* row) {
  for (const ColumnRun& r : runs) {
    const float* f = from + r.source;
    float* t = row + r.column;
    if (r.step == 1) {
      for (int i = 0; i < r.length; ++i) t[i] = f[i];
    } else {
      for (int i = 0; i < r.length; ++i) t[i] = f[-i];
    }
  }
}

float quickprop_delta_hidden(float deriv, float acc) {
  return static_cast<float>((static_cast<double>(deriv) + 0.1) * acc);
}

// Exact slope sums of one block over patterns begin..end, each in pattern
// order: t[r][j] = t[r][j] + (-delta_r[p]) * x[p][j]. The accumulators of
// RB units × JV vectors of sources stay in registers for the whole chunk.
// The vectors are plain IEEE float lanes (no FMA), so the vector width does
// not change a single rounding.
template <typename V, int RB, int JV>
inline __attribute__((always_inline)) void slope_tile(float* t, int stride, const float* const* delta, int delta_stride,
                                                      const float* x, int x_stride, int begin, int end) {
  constexpr int W = sizeof(V) / sizeof(float);
  V acc[RB][JV];
  for (int r = 0; r < RB; ++r)
    for (int v = 0; v < JV; ++v) std::memcpy(&acc[r][v], t + r * stride + v * W, sizeof(V));
  const float* row = x + static_cast<size_t>(begin) * x_stride;
  for (int p = begin; p < end; ++p, row += x_stride) {
    V xs[JV];
    for (int v = 0; v < JV; ++v) std::memcpy(&xs[v], row + v * W, sizeof(V));
    for (int r = 0; r < RB; ++r) {
      // m - (+0) is m in every lane, -0 included: a plain broadcast.
      const V nd = -delta[r][static_cast<size_t>(p) * delta_stride] - V{};
      for (int v = 0; v < JV; ++v) acc[r][v] = acc[r][v] + nd * xs[v];
    }
  }
  for (int r = 0; r < RB; ++r)
    for (int v = 0; v < JV; ++v) std::memcpy(t + r * stride + v * W, &acc[r][v], sizeof(V));
}

template <typename V, int RB>
inline __attribute__((always_inline)) void slope_rows(float* t, int stride, const float* const* delta, int delta_stride,
                                                      const float* x, int x_stride, int begin, int end) {
  constexpr int W = sizeof(V) / sizeof(float);
  int j = 0;
  for (; j + 2 * W <= stride; j += 2 * W)
    slope_tile<V, RB, 2>(t + j, stride, delta, delta_stride, x + j, x_stride, begin, end);
  if constexpr (W == 16) {
    // stride is a multiple of 8 only
    if (j + W <= stride) slope_tile<V, RB, 1>(t + j, stride, delta, delta_stride, x + j, x_stride, begin, end), j += W;
    if (j < stride) slope_tile<Float8, RB, 1>(t + j, stride, delta, delta_stride, x + j, x_stride, begin, end);
  } else {
    if (j < stride) slope_tile<V, RB, 1>(t + j, stride, delta, delta_stride, x + j, x_stride, begin, end);
  }
}

// stride: a multiple of 8.
template <typename V>
inline __attribute__((always_inline)) void slope_block(float* t, int units, int stride, const float* const* delta,
                                                       int delta_stride, const float* x, int x_stride, int begin,
                                                       int end) {
  int r = 0;
  for (; r + 4 <= units; r += 4)
    slope_rows<V, 4>(t + r * stride, stride, delta + r, delta_stride, x, x_stride, begin, end);
  switch (units - r) {
    case 3: slope_rows<V, 3>(t + r * stride, stride, delta + r, delta_stride, x, x_stride, begin, end); break;
    case 2: slope_rows<V, 2>(t + r * stride, stride, delta + r, delta_stride, x, x_stride, begin, end); break;
    case 1: slope_rows<V, 1>(t + r * stride, stride, delta + r, delta_stride, x, x_stride, begin, end); break;
    default: break;
  }
}

void slope_block_sse(float* t, int units, int stride, const float* const* delta, int delta_stride, const float* x,
                     int x_stride, int begin, int end) {
  slope_block<Float4>(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

// AVX2 only widens the lanes; chosen at run time where the CPU has it.
__attribute__((target("avx2"))) void slope_block_avx2(float* t, int units, int stride, const float* const* delta,
                                                      int delta_stride, const float* x, int x_stride, int begin,
                                                      int end) {
  slope_block<Float8>(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

// out[p] = (((0 + w[0] rows[0][p]) + w[1] rows[1][p]) + ...) for p in begin..end:
// a sum in the order of the rows, kept in a register, vectorised across patterns.
template <typename V>
inline __attribute__((always_inline)) void weighted_rows(const float* const* rows, const float* w, int m, float* out,
                                                         int begin, int end) {
  constexpr int W = sizeof(V) / sizeof(float);
  int p = begin;
  for (; p + W <= end; p += W) {
    V a = {};
    for (int i = 0; i < m; ++i) {
      V r;
      std::memcpy(&r, rows[i] + p, sizeof r);
      a = a + w[i] * r;
    }
    std::memcpy(out + p, &a, sizeof a);
  }
  for (; p < end; ++p) {
    float a = 0.0f;
    for (int i = 0; i < m; ++i) a = a + w[i] * rows[i][p];
    out[p] = a;
  }
}

void weighted_rows_sse(const float* const* rows, const float* w, int m, float* out, int begin, int end) {
  weighted_rows<Float4>(rows, w, m, out, begin, end);
}

__attribute__((target("avx2"))) void weighted_rows_avx2(const float* const* rows, const float* w, int m, float* out,
                                                        int begin, int end) {
  weighted_rows<Float8>(rows, w, m, out, begin, end);
}

__attribute__((target("avx512f"))) void weighted_rows_avx512(const float* const* rows, const float* w, int m,
                                                              float* out, int begin, int end) {
  weighted_rows<Float16>(rows, w, m, out, begin, end);
}

void exact_weighted_rows(const float* const* rows, const float* w, int m, float* out, int begin, int end) {
  static const bool avx512 = __builtin_cpu_supports("avx512f"), avx2 = __builtin_cpu_supports("avx2");
  if (avx512) weighted_rows_avx512(rows, w, m, out, begin, end);
  else if (avx2) weighted_rows_avx2(rows, w, m, out, begin, end);
  else weighted_rows_sse(rows, w, m, out, begin, end);
}

__attribute__((target("avx512f"))) void slope_block_avx512(float* t, int units, int stride, const float* const* delta,
                                                           int delta_stride, const float* x, int x_stride, int begin,
                                                           int end) {
  slope_block<Float16>(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

// Fast mode: the same kernels with fused multiply-adds (one rounding per
// term instead of two, half the operations).
__attribute__((target("avx512f,fma"), optimize("fp-contract=fast"))) void fused_slopes(
    float* t, int units, int stride, const float* const* delta, int delta_stride, const float* x, int x_stride,
    int begin, int end) {
  slope_block<Float16>(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

__attribute__((target("avx512f,fma"), optimize("fp-contract=fast"))) void fused_weighted_rows(
    const float* const* rows, const float* w, int m, float* out, int begin, int end) {
  weighted_rows<Float16>(rows, w, m, out, begin, end);
}

void exact_slopes(float* t, int units, int stride, const float* const* delta, int delta_stride, const float* x,
                  int x_stride, int begin, int end) {
  static const bool avx512 = __builtin_cpu_supports("avx512f"), avx2 = __builtin_cpu_supports("avx2");
  if (avx512) slope_block_avx512(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
  else if (avx2) slope_block_avx2(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
  else slope_block_sse(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

// One output's errors over patterns begin..end: d = target - out; where
// |d| > dmax, e[p] = e[p] + d d; delta = d deriv (Quickprop: d (deriv + 0.1)
// in double). Returns whether some pattern lies within the tolerance.
// Branch-free (a skipped pattern's delta is never read).
bool output_errors_portable(const float* target, size_t t_stride, const float* out, const float* deriv, float* e,
                            float* delta, unsigned char* skip, bool quickprop, float dmax, int begin, int end) {
  bool any = false;
  for (int p = begin; p < end; ++p) {
    const float d = target[p * t_stride] - out[p];
    const bool in_tolerance = std::fabs(d) <= dmax;
    skip[p] = in_tolerance;
    any = any | in_tolerance;
    const float sum = e[p] + d * d;
    e[p] = in_tolerance ? e[p] : sum;
    delta[p] = quickprop ? static_cast<float>(d * (static_cast<double>(deriv[p]) + 0.1)) : d * deriv[p];
  }
  return any;
}

// The same 16 patterns at a time, the targets gathered (without Quickprop).
__attribute__((target("avx512f"))) bool output_errors_avx512(const float* target, size_t t_stride, const float* out,
                                                              const float* deriv, float* e, float* delta,
                                                              unsigned char* skip, float dmax, int begin, int end) {
  const __m512i offsets = _mm512_mullo_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                                             _mm512_set1_epi32(static_cast<int>(t_stride)));
  const __m512 limit = _mm512_set1_ps(dmax);
  __mmask16 any = 0;
  int p = begin;
  for (; p + 16 <= end; p += 16) {
    const __m512 t = _mm512_i32gather_ps(offsets, target + static_cast<size_t>(p) * t_stride, 4);
    const __m512 d = _mm512_sub_ps(t, _mm512_loadu_ps(out + p));
    const __mmask16 in_tolerance = _mm512_cmp_ps_mask(_mm512_abs_ps(d), limit, _CMP_LE_OQ);
    any |= in_tolerance;
    _mm_storeu_si128(reinterpret_cast<__m128i*>(skip + p),
                     _mm512_cvtepi32_epi8(_mm512_maskz_set1_epi32(in_tolerance, 1)));
    const __m512 sum = _mm512_loadu_ps(e + p);
    _mm512_storeu_ps(e + p, _mm512_mask_add_ps(sum, static_cast<__mmask16>(~in_tolerance), sum, _mm512_mul_ps(d, d)));
    _mm512_storeu_ps(delta + p, _mm512_mul_ps(d, _mm512_loadu_ps(deriv + p)));
  }
  const bool rest = output_errors_portable(target, t_stride, out, deriv, e, delta, skip, false, dmax, p, end);
  return any != 0 || rest;
}

bool output_errors(const float* target, size_t t_stride, const float* out, const float* deriv, float* e, float* delta,
                   unsigned char* skip, bool quickprop, float dmax, int begin, int end) {
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (avx512 && !quickprop)
    return output_errors_avx512(target, t_stride, out, deriv, e, delta, skip, dmax, begin, end);
  return output_errors_portable(target, t_stride, out, deriv, e, delta, skip, quickprop, dmax, begin, end);
}

}  // namespace

BatchGradient::~BatchGradient() {
  if (!worker_.joinable()) return;
  stop_ = true;
  jobs_.publish(cycle_ + 1);
  worker_.join();
}

void BatchGradient::work() {
  for (std::uint64_t cycle = 1;; ++cycle) {
    jobs_.wait_for(cycle);
    if (stop_) return;
    const Job job = job_;
    for (int begin = 0; begin < n_; begin += kChunk) {
      const int end = std::min(n_, begin + kChunk);
      swept_.wait_for((cycle << 32) + static_cast<std::uint64_t>(end));
      finish(*job.net, *job.patterns, job.quickprop, job.dmax, begin, end);
    }
    done_.publish(cycle);
  }
}

bool BatchGradient::applies(const ElmanNetwork& net) {
  for (int c : net.contexts)
    for (int l = net.link_begin[c]; l < net.link_begin[c + 1]; ++l)
      if (net.kind[net.link_src[l]] == Kind::Output) return false;
  return true;
}

void BatchGradient::build(const ElmanNetwork& net) {
  hidden_blocks_ = blocks_of<Block>(net, net.hidden);
  trained_ = net.hidden;
  trained_.insert(trained_.end(), net.outputs.begin(), net.outputs.end());
  slope_blocks_ = blocks_of<Block>(net, trained_);
  trained_index_.assign(net.unit_count, -1);
  for (size_t i = 0; i < trained_.size(); ++i) trained_index_[trained_[i]] = static_cast<int>(i);
  identity_contexts_ = true;
  for (int c : net.contexts)
    identity_contexts_ =
        identity_contexts_ && net.act_func[c] == ActFunc::Identity && net.out_func[c] == OutFunc::Identity;
  std::vector<int> input_index(net.unit_count, -1);
  for (size_t k = 0; k < net.inputs.size(); ++k) input_index[net.inputs[k]] = static_cast<int>(k);
  small_contexts_.clear();
  if (identity_contexts_) {
    bool small = true;
    for (int c : net.contexts) {
      const int links = net.link_begin[c + 1] - net.link_begin[c];
      small = small && (links == 1 || links == 2);
    }
    if (small)
      for (int c : net.contexts) {
        const int l = net.link_begin[c];
        SmallContext sc{c, net.link_begin[c + 1] - l, {net.link_src[l], net.link_src[l]}, {l, -1}, {0.0f, 0.0f}};
        if (sc.links == 2) sc.src[1] = net.link_src[l + 1], sc.link[1] = l + 1;
        small_contexts_.push_back(sc);
      }
  }
  for (Block& b : slope_blocks_) {
    b.input_columns.clear();
    b.unit_columns.clear();
    for (size_t j = 0; j < b.sources.size(); ++j) {
      const int src = b.sources[j], k = input_index[src];
      if (k >= 0) add_to_runs(b.input_columns, static_cast<int>(j), k);
      else b.unit_columns.emplace_back(static_cast<int>(j), src);
    }
  }
  in_out_.resize(net.inputs.size());
  inputs_identity_ = true;
  for (int u : net.inputs) inputs_identity_ = inputs_identity_ && net.out_func[u] == OutFunc::Identity;
  // Each hidden unit's error from the outputs: one link per (output, hidden)
  // pair, taken last output first as the per-pattern loop does.
  back_.assign(net.hidden.size(), {});
  std::vector<int> hidden_index(net.unit_count, -1);
  for (size_t i = 0; i < net.hidden.size(); ++i) hidden_index[net.hidden[i]] = static_cast<int>(i);
  for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
    const int o = net.outputs[k];
    for (int l = net.link_begin[o]; l < net.link_begin[o + 1]; ++l)
      if (hidden_index[net.link_src[l]] >= 0) {
        Back& back = back_[hidden_index[net.link_src[l]]];
        back.links.push_back(l);
        back.outputs.push_back(o);
      }
  }
  use_recurrence_ = !portable_ && recurrence_supported() && build_recurrence(net, input_index);
  fused_ = fast_ && use_recurrence_;
  // Fast mode's kernel takes the input part out by itself; elsewhere it is one matrix product.
  if (fast_ && !use_recurrence_) split_inputs(net);
  // A hidden block whose units and sources are those of a slope block sums
  // from that block's rows (first in both lists: hidden units come first).
  inputs_in_state_ = false;
  for (size_t i = 0; i < hidden_blocks_.size(); ++i) {
    Block& b = hidden_blocks_[i];
    const bool same = !fast_ && b.lanes && i < slope_blocks_.size() && slope_blocks_[i].units == b.units &&
                      slope_blocks_[i].sources == b.sources;
    b.row_block = same ? static_cast<int>(i) : -1;
    if (same) slope_blocks_[i].hidden_row = true;
    if (!same)
      for (int src : b.sources) inputs_in_state_ = inputs_in_state_ || input_index[src] >= 0;
  }
  for (int c : net.contexts)
    for (int l = net.link_begin[c]; l < net.link_begin[c + 1]; ++l)
      inputs_in_state_ = inputs_in_state_ || input_index[net.link_src[l]] >= 0;
  // The register kernels write all of a block's padded lanes (up to 16).
  size_t widest = 16;
  for (const Block& b : hidden_blocks_) widest = std::max(widest, b.units.size());
  sums_.resize(widest);
  widest = 16;
  for (const Block& b : slope_blocks_) widest = std::max(widest, b.units.size());
  finish_sums_.resize(widest);
}

// Whether the net has recurrence.h's shape; if so, fills recurrence_ and record_lane_.
bool BatchGradient::build_recurrence(const ElmanNetwork& net, const std::vector<int>& input_index) {
  if (hidden_blocks_.size() != 1 || !inputs_identity_) return false;
  const Block& b = hidden_blocks_[0];
  const int units = static_cast<int>(b.units.size()), contexts = static_cast<int>(net.contexts.size());
  // Lane 15 of the outputs and of the contexts carries the bias's 1.
  if (units > kBiasLane || !b.uniform_tanh || contexts > kBiasLane ||
      small_contexts_.size() != net.contexts.size())
    return false;
  record_lane_.assign(net.unit_count, -1);
  for (int r = 0; r < units; ++r) record_lane_[b.units[r]] = r;
  for (int m = 0; m < contexts; ++m) record_lane_[net.contexts[m]] = kRecurrenceLanes + m;
  Recurrence& k = recurrence_;
  k = Recurrence{};
  std::vector<int> weight_link;  // k.weight's links, -1 for zero
  k.fast = fast_;
  k.hidden = units;
  for (size_t j = 0; j < b.sources.size(); ++j) {
    const int src = b.sources[j], lane = record_lane_[src];
    if (input_index[src] >= 0) {
      k.source.push_back(input_index[src]);
    } else if (lane >= kRecurrenceLanes) {
      k.source.push_back(-1 - (lane - kRecurrenceLanes));
    } else {
      return false;
    }
    for (int r = 0; r < kRecurrenceLanes; ++r) weight_link.push_back(r < units ? b.w_link[j * units + r] : -1);
  }
  if (fast_) {
    // Fast mode sums in any order: the contexts' positions first.
    std::vector<int> source, link;
    for (int pass = 0; pass < 2; ++pass)
      for (size_t j = 0; j < k.source.size(); ++j)
        if ((k.source[j] < 0) == (pass == 0)) {
          source.push_back(k.source[j]);
          link.insert(link.end(), weight_link.begin() + 16 * j, weight_link.begin() + 16 * (j + 1));
          k.leading_contexts += pass == 0;
        }
    k.source = std::move(source);
    weight_link = std::move(link);
  }
  for (int m = 0; m < contexts; ++m) {
    const SmallContext& c = small_contexts_[m];
    // A context reading another context would see that one's new value: not this kernel's order.
    for (int i = 0; i < c.links; ++i)
      if (record_lane_[c.src[i]] < 0 || (record_lane_[c.src[i]] >= kRecurrenceLanes && c.src[i] != c.unit))
        return false;
    k.from0[m] = record_lane_[c.src[0]];
    if (c.links == 2) {
      k.from1[m] = record_lane_[c.src[1]];
      k.two_links |= 1u << m;
    }
  }
  k.direct_contexts = true;
  for (int m = 0; m < contexts; ++m)
    k.direct_contexts = k.direct_contexts && k.from0[m] == m &&
                        (!(k.two_links >> m & 1) || k.from1[m] == kRecurrenceLanes + m);
  // Fast mode's folded terms: per context position, one per link of its context.
  fast_terms_.clear();
  for (int j = 0; fast_ && j < k.leading_contexts; ++j) {
    const int m = -1 - k.source[j];
    for (int link = 0; link < (k.two_links >> m & 1 ? 2 : 1); ++link) {
      const int lane = link == 0 ? k.from0[m] : k.from1[m];
      const bool from_h = lane < kRecurrenceLanes;
      fast_terms_.push_back({j, m, link, from_h, from_h ? lane : lane - kRecurrenceLanes});
    }
  }
  // The other steps read the outputs of inputs, of the block and of contexts only.
  for (const Block& s : slope_blocks_)
    for (int src : s.sources)
      if (input_index[src] < 0 && record_lane_[src] < 0) return false;
  // Slope rows are windows of the records: from the block's lanes (bias
  // lane 15) or from the contexts' (bias lane 31) to the last lane a source needs.
  const int inputs = static_cast<int>(net.inputs.size());
  for (Block& s : slope_blocks_) {
    bool hidden = false, context = false, input = false;
    for (int src : s.sources) {
      input = input || input_index[src] >= 0;
      hidden = hidden || (input_index[src] < 0 && record_lane_[src] < kRecurrenceLanes);
      context = context || record_lane_[src] >= kRecurrenceLanes;
    }
    s.window = hidden ? 0 : kRecurrenceLanes;
    const int window_end = input ? delta_lane(inputs) : hidden && !context ? kRecurrenceLanes : 2 * kRecurrenceLanes;
    s.stride = window_end - s.window;
    for (size_t j = 0; j < s.sources.size(); ++j) {
      const int src = s.sources[j];
      const int lane = input_index[src] >= 0 ? 2 * kRecurrenceLanes + input_index[src] : record_lane_[src];
      s.column[j] = lane - s.window;
    }
    s.bias_column = kBiasLane;
    s.from_rows = hidden && !context && !input;
  }
  recurrence_weight_link_ = std::move(weight_link);
  // The backward step: one output block of Act_IdentityPlusBias units, all
  // the outputs in order, summing from the block's units only.
  const Block* out = slope_blocks_.size() == 2 ? &slope_blocks_[1] : nullptr;
  backward_capable_ = fast_ && out && slope_blocks_[0].units == b.units && out->units == net.outputs &&
                      out->from_rows && out->identity_plus_bias && net.outputs.size() <= kRecurrenceLanes;
  out_weight_link_.clear();
  back_weight_link_.clear();
  if (backward_capable_) {
    const size_t outputs = net.outputs.size(), positions = out->sources.size();
    k.outputs = static_cast<int>(outputs);
    out_weight_link_.assign(kRecurrenceLanes * kRecurrenceLanes, -1);
    back_weight_link_.assign(outputs * kRecurrenceLanes, -1);
    for (size_t j = 0; j < positions; ++j)
      for (size_t o = 0; o < outputs; ++o) {
        const int lane = record_lane_[out->sources[j]], link = out->w_link[j * outputs + o];
        out_weight_link_[lane * kRecurrenceLanes + o] = link;
        back_weight_link_[o * kRecurrenceLanes + lane] = link;
      }
  }
  return true;
}

// The block's activations, from chunk begin..end of the kernel's records
// into their deriv_ rows (as the sweep leaves them).
void BatchGradient::unpack_records(int begin, int end) {
  transpose_lanes(records_.data(), record_stride_, static_cast<int>(activation_rows_.size()), activation_rows_.data(),
                  begin, end);
}

// Fast mode: the input units' part of each hidden sum depends on the
// pattern only, so it becomes one matrix product before the sweep, and the
// sweep keeps only the other sources.
void BatchGradient::split_inputs(const ElmanNetwork& net) {
  std::vector<int> input_index(net.unit_count, -1);
  for (size_t k = 0; k < net.inputs.size(); ++k) input_index[net.inputs[k]] = static_cast<int>(k);
  for (Block& b : hidden_blocks_) {
    const size_t r_count = b.units.size();
    Block rest;
    rest.units = b.units;
    rest.uniform_tanh = b.uniform_tanh;
    for (size_t j = 0; j < b.sources.size(); ++j) {
      const bool is_input = input_index[b.sources[j]] >= 0;
      if (is_input) rest.static_inputs.push_back(input_index[b.sources[j]]);
      else rest.sources.push_back(b.sources[j]);
      std::vector<int>& to = is_input ? rest.w_static_link : rest.w_link;
      to.insert(to.end(), b.w_link.begin() + static_cast<long>(j * r_count),
                b.w_link.begin() + static_cast<long>((j + 1) * r_count));
    }
    pad_links(rest);
    b = std::move(rest);
  }
}

// Every weight and bias the engine keeps a copy of, from the net.
void BatchGradient::load_weights(const ElmanNetwork& net) {
  const auto fill = [&](std::vector<float>& to, const std::vector<int>& links) {
    to.resize(links.size());
    for (size_t i = 0; i < links.size(); ++i) to[i] = links[i] >= 0 ? net.weight[links[i]] : 0.0f;
  };
  const auto load = [&](Block& b) {
    fill(b.w, b.w_link);
    fill(b.padded, b.padded_link);
    b.bias.resize(b.units.size());
    for (size_t r = 0; r < b.units.size(); ++r) b.bias[r] = net.bias[b.units[r]];
  };
  for (Block& b : hidden_blocks_) {
    load(b);
    if (!b.static_inputs.empty()) {
      std::vector<float> w_static;
      fill(w_static, b.w_static_link);
      // [position][unit] is a column-major units × positions matrix.
      b.w_static = Eigen::Map<const Eigen::MatrixXf>(w_static.data(), static_cast<Eigen::Index>(b.units.size()),
                                                     static_cast<Eigen::Index>(b.static_inputs.size()));
    }
  }
  for (Block& b : slope_blocks_) {
    load(b);
    const size_t r_count = b.units.size(), j_count = b.sources.size();
    b.unit_w.resize(r_count * j_count);
    for (size_t r = 0; r < r_count; ++r)
      for (size_t j = 0; j < j_count; ++j) b.unit_w[r * j_count + j] = b.w[j * r_count + r];
  }
  for (SmallContext& c : small_contexts_)
    for (int i = 0; i < 2; ++i) c.w[i] = c.link[i] >= 0 ? net.weight[c.link[i]] : 0.0f;
  for (Back& back : back_) fill(back.w, back.links);
  if (use_recurrence_) {
    Recurrence& k = recurrence_;
    fill(k.weight, recurrence_weight_link_);
    fill(k.out_weight, out_weight_link_);
    fill(k.back_weight, back_weight_link_);
    for (size_t o = 0; backward_capable_ && o < net.outputs.size(); ++o) k.out_bias[o] = net.bias[net.outputs[o]];
    const Block& b = hidden_blocks_[0];
    for (size_t r = 0; r < b.units.size(); ++r) k.bias[r] = b.bias[r];
    for (size_t m = 0; m < small_contexts_.size(); ++m) {
      k.w0[m] = small_contexts_[m].w[0];
      k.w1[m] = small_contexts_[m].links == 2 ? small_contexts_[m].w[1] : 0.0f;
    }
    // Terms of a zero link (an Elman context's self-link, as BigNet
    // leaves it) are left out: they are zero for every pattern.
    k.weight_h.clear();
    k.weight_c.clear();
    k.from_h.clear();
    k.from_c.clear();
    for (const FastTerm& t : fast_terms_) {
      const float w = t.link == 0 ? k.w0[t.context] : k.w1[t.context];
      if (w == 0.0f) continue;
      std::vector<float>& to = t.from_h ? k.weight_h : k.weight_c;
      for (int r = 0; r < kRecurrenceLanes; ++r) to.push_back(k.weight[16 * t.position + r] * w);
      (t.from_h ? k.from_h : k.from_c).push_back(t.lane);
    }
  }
}

// The structure build() was made for: units, kinds, functions and links.
bool BatchGradient::same_structure(const ElmanNetwork& net) const {
  return built_ && net.unit_count == built_for_.unit_count && net.kind == built_for_.kind &&
         net.act_func == built_for_.act_func && net.out_func == built_for_.out_func &&
         net.link_begin == built_for_.link_begin && net.link_src == built_for_.link_src &&
         net.inputs == built_for_.inputs && net.hidden == built_for_.hidden && net.outputs == built_for_.outputs &&
         net.contexts == built_for_.contexts;
}

void BatchGradient::sweep(const ElmanNetwork& net, NetState& state, const PatternData& patterns, int begin,
                          int end) {
  if (use_recurrence_) {
    run_recurrence(recurrence_, recurrence_data_, begin, end);
    return;
  }
  const size_t n = static_cast<size_t>(n_);
  // The input units' outputs in the slope rows, for the whole chunk.
  for (int p = begin; p < end; ++p) {
    const float* in = patterns.input_of(p);
    const float* x = in;
    if (!inputs_identity_) {
      for (size_t k = 0; k < net.inputs.size(); ++k) in_out_[k] = output(net.out_func[net.inputs[k]], in[k]);
      x = in_out_.data();
    }
    for (size_t bi = 0; bi < slope_blocks_.size(); ++bi) {
      float* row = slope_x_[bi].data() + static_cast<size_t>(p) * slope_blocks_[bi].stride;
      copy_runs(slope_blocks_[bi].input_columns, x, row);
    }
  }
  auto fill_row = [&](size_t bi, int p) {
    float* row = slope_x_[bi].data() + static_cast<size_t>(p) * slope_blocks_[bi].stride;
    // One float at a time: these outputs were just stored one at a time, and
    // a vector load of them would wait for the stores to complete.
    for (const auto& [j, src] : slope_blocks_[bi].unit_columns) row[j] = state.out[src];
    return row;
  };
  for (int p = begin; p < end; ++p) {
    if (inputs_in_state_ || p == n_ - 1) {
      const float* in = patterns.input_of(p);
      for (size_t k = 0; k < net.inputs.size(); ++k) {
        const int u = net.inputs[k];
        state.act[u] = in[k];
        state.out[u] = output(net.out_func[u], in[k]);
      }
    }
    for (const Block& b : hidden_blocks_) {
      const size_t r_count = b.units.size();
      float* s = sums_.data();
      // Side by side, but each unit's sum still runs over its links in memory order.
      if (b.row_block >= 0) {
        const float* row = fill_row(static_cast<size_t>(b.row_block), p);
        if (b.lanes == 4) row_sums<4>(b, row, s);
        else if (b.lanes == 8) row_sums<8>(b, row, s);
        else if (b.lanes == 12) row_sums<12>(b, row, s);
        else row_sums<16>(b, row, s);
      } else if (b.lanes == 4) {
        block_sums<4>(b, state.out.data(), s);
      } else if (b.lanes == 8) {
        block_sums<8>(b, state.out.data(), s);
      } else if (b.lanes == 12) {
        block_sums<12>(b, state.out.data(), s);
      } else if (b.lanes == 16) {
        block_sums<16>(b, state.out.data(), s);
      } else {
        std::fill(s, s + r_count, 0.0f);
        for (size_t j = 0; j < b.sources.size(); ++j) {
          const float x = state.out[b.sources[j]];
          const float* w = b.w.data() + j * r_count;
          for (size_t r = 0; r < r_count; ++r) s[r] = s[r] + w[r] * x;
        }
      }
      if (fast_ && !b.static_inputs.empty()) {
        const float* pre = b.pre.data() + static_cast<size_t>(p) * r_count;
        for (size_t r = 0; r < r_count; ++r) s[r] += pre[r];
      }
      if (b.uniform_tanh) {
        // tanh_act's arithmetic, the whole block at once (the padding lanes too: they are 0).
        for (size_t r = 0; r < r_count; ++r) s[r] = s[r] + b.bias[r];
        tanh_exact(s, s, b.lanes ? b.lanes : static_cast<int>(r_count));
        for (size_t r = 0; r < r_count; ++r) {
          const int u = b.units[r];
          state.act[u] = state.out[u] = s[r];
          deriv_[u * n + p] = s[r];  // the activation: finish() turns it into the derivative
        }
        continue;
      }
      for (size_t r = 0; r < r_count; ++r) {
        const int u = b.units[r];
        const float a = activation(net.act_func[u], s[r], net.bias[u]);
        state.act[u] = a;
        state.out[u] = output(net.out_func[u], a);
        deriv_[u * n + p] = derivative(net.act_func[u], a);
      }
    }
    // The other slope rows' sources, for the second phase.
    for (size_t bi = 0; bi < slope_blocks_.size(); ++bi)
      if (!slope_blocks_[bi].hidden_row) fill_row(bi, p);
    if (!small_contexts_.empty()) {
      float* out = state.out.data();
      for (const SmallContext& c : small_contexts_) {
        float sum = 0.0f + c.w[0] * out[c.src[0]];
        if (c.links == 2) sum = sum + c.w[1] * out[c.src[1]];
        state.act[c.unit] = out[c.unit] = sum;
      }
    } else if (identity_contexts_) {
      // Act_Identity/Out_Identity contexts: the net input is the new output.
      float* act = state.act.data();
      float* outw = state.out.data();
      for (int c : net.contexts) {
        float sum = 0.0f;
        for (int l = net.link_begin[c]; l < net.link_begin[c + 1]; ++l)
          sum = sum + net.weight[l] * outw[net.link_src[l]];
        act[c] = outw[c] = sum;
      }
    } else {
      for (int c : net.contexts) update_unit(net, state, c);
    }
  }
}

void BatchGradient::finish(const ElmanNetwork& net, const PatternData& patterns, bool quickprop, float dmax,
                           int begin, int end) {
  if (backward_) {
    // The per-pattern backward step from the records, then the slope sums.
    error_ += run_backward(recurrence_, recurrence_data_, begin, end, last_output_.data());
    float* tile = tiles_.data();
    for (size_t bi = 0; bi < slope_blocks_.size(); ++bi) {
      const Block& b = slope_blocks_[bi];
      fused_slopes(tile, static_cast<int>(b.units.size()), b.stride, b.delta_rows.data(), record_stride_,
                   slope_rows(bi), record_stride_, begin, end);
      tile += b.units.size() * b.stride;
    }
    return;
  }
  if (use_recurrence_) unpack_records(begin, end);
  const size_t n = static_cast<size_t>(n_);
  // Outputs from the sources the sweep laid out per pattern; the units of a
  // block side by side, each sum in its links' memory order.
  for (size_t bi = 0; bi < slope_blocks_.size(); ++bi) {
    const Block& b = slope_blocks_[bi];
    if (!b.has_output) continue;
    const size_t r_count = b.units.size(), j_count = b.sources.size();
    if (!b.source_rows.empty()) {
      // Across patterns: each unit's sum in its links' order, 16 patterns at a time.
      for (size_t r = 0; r < r_count; ++r) {
        const int o = b.units[r];
        if (net.kind[o] != Kind::Output) continue;
        float* out = out_t_.data() + o * n;
        float* deriv = deriv_.data() + o * n;
        (fused_ ? fused_weighted_rows : exact_weighted_rows)(b.source_rows.data(), b.unit_w.data() + r * j_count,
                                                             static_cast<int>(j_count), out, begin, end);
        const float bias = b.bias[r];
        if (end == n_)
          last_output_act_[trained_index_[o] - net.hidden.size()] = activation(net.act_func[o], out[n - 1], bias);
        if (b.identity_plus_bias) {
          for (int p = begin; p < end; ++p) out[p] = out[p] + bias, deriv[p] = 1.0f;
          continue;
        }
        for (int p = begin; p < end; ++p) {
          const float a = activation(net.act_func[o], out[p], bias);
          out[p] = output(net.out_func[o], a);
          deriv[p] = derivative(net.act_func[o], a);
        }
      }
      continue;
    }
    float* s = finish_sums_.data();
    for (int p = begin; p < end; ++p) {
      const float* x = slope_rows(bi) + static_cast<size_t>(p) * slope_row_stride(b);
      if (b.lanes == 4) {
        row_sums<4>(b, x, s);
      } else if (b.lanes == 8) {
        row_sums<8>(b, x, s);
      } else if (b.lanes == 12) {
        row_sums<12>(b, x, s);
      } else if (b.lanes == 16) {
        row_sums<16>(b, x, s);
      } else {
        std::fill(s, s + r_count, 0.0f);
        for (size_t j = 0; j < j_count; ++j)
          for (size_t r = 0; r < r_count; ++r) s[r] = s[r] + b.w[j * r_count + r] * x[b.column[j]];
      }
      if (b.identity_plus_bias) {
        for (size_t r = 0; r < r_count; ++r) {
          const int o = b.units[r];
          const float a = s[r] + b.bias[r];
          out_t_[o * n + p] = a;
          deriv_[o * n + p] = 1.0f;
        }
        if (p == n_ - 1)
          for (size_t r = 0; r < r_count; ++r)
            last_output_act_[trained_index_[b.units[r]] - net.hidden.size()] = s[r] + b.bias[r];
        continue;
      }
      for (size_t r = 0; r < r_count; ++r) {
        const int o = b.units[r];
        if (net.kind[o] != Kind::Output) continue;
        const float a = activation(net.act_func[o], s[r], net.bias[o]);
        out_t_[o * n + p] = output(net.out_func[o], a);
        deriv_[o * n + p] = derivative(net.act_func[o], a);
        if (p == n_ - 1) last_output_act_[trained_index_[o] - net.hidden.size()] = a;
      }
    }
  }
  // Errors and output error signals, last output first.
  std::fill(e_.begin() + begin, e_.begin() + end, 0.0f);
  bool any_skip = false;
  for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
    const int o = net.outputs[k];
    const float* target = patterns.target.data() + k;
    const size_t t_stride = static_cast<size_t>(patterns.outputs);
    const float* out = out_t_.data() + o * n;
    const float* deriv = deriv_.data() + o * n;
    float* delta = delta_.data() + o * n;
    unsigned char* skip = skip_.data() + k * n;
    any_skip = output_errors(target, t_stride, out, deriv, e_.data(), delta, skip, quickprop, dmax, begin, end) ||
               any_skip;
  }
  if (!any_skip) {
    for (size_t i = 0; i < net.hidden.size(); ++i) {
      const Back& back = back_[i];
      (fused_ ? fused_weighted_rows : exact_weighted_rows)(back.rows.data(), back.w.data(),
                                                           static_cast<int>(back.w.size()),
                                                           acc_.data() + net.hidden[i] * n, begin, end);
    }
  } else {
    for (int h : net.hidden) std::fill(acc_.begin() + h * n + begin, acc_.begin() + h * n + end, 0.0f);
  }
  for (int k = any_skip ? static_cast<int>(net.outputs.size()) - 1 : -1; k >= 0; --k) {
    const int o = net.outputs[k];
    const float* delta = delta_.data() + o * n;
    const unsigned char* skip = skip_.data() + k * n;
    for (int l = net.link_begin[o]; l < net.link_begin[o + 1]; ++l) {
      const int src = net.link_src[l];
      if (net.kind[src] != Kind::Hidden) continue;
      const float w = net.weight[l];
      float* acc = acc_.data() + src * n;
      if (any_skip) {
        for (int p = begin; p < end; ++p) acc[p] = skip[p] ? acc[p] : acc[p] + w * delta[p];
      } else {
        for (int p = begin; p < end; ++p) acc[p] = acc[p] + w * delta[p];
      }
    }
  }
  // The sweep left TanH blocks' activations in deriv_.
  for (const Block& b : hidden_blocks_) {
    if (!b.uniform_tanh) continue;
    for (int u : b.units) {
      float* d = deriv_.data() + u * n;
      for (int p = begin; p < end; ++p) d[p] = derivative(ActFunc::TanH, d[p]);
    }
  }
  for (auto it = net.hidden.rbegin(); it != net.hidden.rend(); ++it) {
    const int h = *it;
    const float* deriv = deriv_.data() + h * n;
    const float* acc = acc_.data() + h * n;
    float* delta = delta_.data() + h * n;
    if (quickprop) {
      for (int p = begin; p < end; ++p) delta[p] = quickprop_delta_hidden(deriv[p], acc[p]);
    } else {
      for (int p = begin; p < end; ++p) delta[p] = deriv[p] * acc[p];
    }
    for (int l = net.link_begin[h]; l < net.link_begin[h + 1]; ++l) {
      const int src = net.link_src[l];
      if (net.kind[src] != Kind::Hidden) continue;
      const float w = net.weight[l];
      float* to = acc_.data() + src * n;
      for (int p = begin; p < end; ++p) to[p] = to[p] + w * delta[p];
    }
  }
  float* tile = tiles_.data();
  for (size_t bi = 0; bi < slope_blocks_.size(); ++bi) {
    const Block& b = slope_blocks_[bi];
    const size_t r_count = b.units.size();
    if (!any_skip) {
      (fused_ ? fused_slopes : exact_slopes)(tile, static_cast<int>(r_count), b.stride, b.delta_rows.data(), 1,
                                             slope_rows(bi), slope_row_stride(b), begin, end);
      tile += r_count * b.stride;
      continue;
    }
    // Pattern after pattern, leaving out the outputs inside the tolerance.
    for (int p = begin; p < end; ++p) {
      const float* x = slope_rows(bi) + static_cast<size_t>(p) * slope_row_stride(b);
      for (size_t r = 0; r < r_count; ++r) {
        const int u = b.units[r];
        const int k = net.kind[u] == Kind::Output ? trained_index_[u] - static_cast<int>(net.hidden.size()) : -1;
        if (k >= 0 && skip_[k * n + p]) continue;
        const float nd = -delta_[u * n + p];
        float* t = tile + r * b.stride;
        for (int j = 0; j < b.stride; ++j) t[j] = t[j] + nd * x[j];  // x[bias_column] = 1
      }
    }
    tile += r_count * b.stride;
  }
  for (int p = begin; p < end; ++p) error_ = error_ + e_[p];
}

float BatchGradient::run(const ElmanNetwork& net, NetState& state, const PatternData& patterns, bool quickprop,
                              float dmax, std::vector<float>& g) {
  if (!same_structure(net)) {
    build(net);
    built_for_ = net;
    built_ = true;
  }
  load_weights(net);
  n_ = patterns.count;
  if (fast_) {
    Eigen::Map<const Eigen::MatrixXf> x(patterns.input.data(), patterns.inputs, patterns.count);
    for (Block& b : hidden_blocks_)
      if (!b.static_inputs.empty()) b.pre.noalias() = b.w_static * x(b.static_inputs, Eigen::all);
  }
  const size_t n = static_cast<size_t>(n_), units = static_cast<size_t>(net.unit_count);
  out_t_.resize(units * n);
  deriv_.resize(units * n);
  acc_.resize(units * n);
  delta_.resize(units * n);
  skip_.resize(net.outputs.size() * n);
  e_.resize(n);
  reset_contexts(net, state);
  for (Back& back : back_) {
    back.rows.clear();
    for (int o : back.outputs) back.rows.push_back(delta_.data() + o * n);
  }
  if (use_recurrence_) {
    backward_ = backward_capable_ && !quickprop && dmax < 0.0f;
    recurrence_.backward = backward_;
    record_stride_ = record_stride(patterns.inputs, backward_);
    records_.resize(n * record_stride_);
    activation_rows_.clear();
    for (int u : hidden_blocks_[0].units) activation_rows_.push_back(deriv_.data() + u * n);
    RecurrenceData& d = recurrence_data_;
    d.inputs = patterns.input.data();
    d.input_count = patterns.inputs;
    d.targets = patterns.target.data();
    d.record = records_.data();
    for (size_t m = 0; m < net.contexts.size(); ++m) d.context[m] = state.out[net.contexts[m]];
  }
  slope_x_.resize(slope_blocks_.size());
  for (size_t bi = 0; bi < slope_blocks_.size(); ++bi) {
    Block& b = slope_blocks_[bi];
    if (use_recurrence_) {
      b.delta_rows.clear();
      // With the backward step the error signals are in the records: the
      // block's in its lanes, the outputs' in theirs.
      const float* deltas = records_.data() + delta_lane(patterns.inputs);
      for (size_t r = 0; r < b.units.size(); ++r)
        b.delta_rows.push_back(!backward_ ? delta_.data() + b.units[r] * n
                               : bi == 0  ? deltas + record_lane_[b.units[r]]
                                          : deltas + kRecurrenceLanes + r);
      b.source_rows.clear();
      if (b.from_rows)
        for (int src : b.sources) b.source_rows.push_back(deriv_.data() + src * n);
      continue;
    }
    b.stride = (b.bias_column + 1 + 7) / 8 * 8;
    // The sweep writes the sources only; the 1 of the bias and the zero
    // padding stay from the first cycle.
    std::vector<float>& x = slope_x_[bi];
    if (x.size() != n * b.stride || x[b.bias_column] != 1.0f) {
      x.assign(n * b.stride, 0.0f);
      for (size_t p = 0; p < n; ++p) x[p * b.stride + b.bias_column] = 1.0f;
    }
    b.delta_rows.clear();
    for (int u : b.units) b.delta_rows.push_back(delta_.data() + u * n);
    b.source_rows.clear();
  }
  last_output_act_.resize(net.outputs.size());
  // The slope sums continue from g (Quickprop seeds them with its decay term).
  tiles_.clear();
  for (const Block& b : slope_blocks_)
    for (int u : b.units) {
      const size_t at = tiles_.size();
      tiles_.resize(at + b.stride, 0.0f);
      for (size_t j = 0; j < b.sources.size(); ++j)
        tiles_[at + b.column[j]] = g[net.unit_count + net.link_begin[u] + j];
      tiles_[at + b.bias_column] = g[u];
    }
  error_ = 0.0f;
  if (n_ < 2 * kChunk) {
    sweep(net, state, patterns, 0, n_);
    finish(net, patterns, quickprop, dmax, 0, n_);
  } else {
    // The sweep runs ahead; the second thread takes finished chunks in order,
    // so the error and slope sums still run over the patterns in file order.
    if (!worker_.joinable()) worker_ = std::thread([this] { work(); });
    job_ = Job{&net, &patterns, quickprop, dmax};
    jobs_.publish(++cycle_);
    for (int begin = 0; begin < n_; begin += kChunk) {
      const int end = std::min(n_, begin + kChunk);
      sweep(net, state, patterns, begin, end);
      swept_.publish((cycle_ << 32) + static_cast<std::uint64_t>(end));
    }
    done_.wait_for(cycle_);
  }
  if (use_recurrence_) {
    // What the per-pattern loop leaves: the last pattern's inputs, block and contexts.
    const float* in = patterns.input_of(n_ - 1);
    for (size_t k = 0; k < net.inputs.size(); ++k) state.act[net.inputs[k]] = state.out[net.inputs[k]] = in[k];
    const float* rec = records_.data() + (n - 1) * record_stride_;
    for (int u : hidden_blocks_[0].units) state.act[u] = state.out[u] = rec[record_lane_[u]];
    for (size_t m = 0; m < net.contexts.size(); ++m)
      state.act[net.contexts[m]] = state.out[net.contexts[m]] = recurrence_data_.context[m];
  }
  for (size_t k = 0; k < net.outputs.size(); ++k) {
    const int o = net.outputs[k];
    state.act[o] = backward_ ? last_output_[k] : last_output_act_[k];
    state.out[o] = backward_ ? last_output_[k] : out_t_[o * n + n - 1];
  }
  const float* tile = tiles_.data();
  for (const Block& b : slope_blocks_)
    for (int u : b.units) {
      for (size_t j = 0; j < b.sources.size(); ++j) g[net.unit_count + net.link_begin[u] + j] = tile[b.column[j]];
      g[u] = tile[b.bias_column];
      tile += b.stride;
    }
  return error_;
}

}  // namespace elman
