#include "lib/nets/je_batch/plan.h"

#include <algorithm>
#include <optional>

namespace nets::je_batch {
namespace {

bool same_sources(const Network& net, int a, int b) {
  const int na = net.link_begin[a + 1] - net.link_begin[a];
  if (na != net.link_begin[b + 1] - net.link_begin[b]) return false;
  for (int j = 0; j < na; ++j)
    if (net.link_src[net.link_begin[a] + j] != net.link_src[net.link_begin[b] + j]) return false;
  return true;
}

// The register kernels' copy of a block's weights: `lanes` lanes per position.
void pad_links(BlockShape& b) {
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
template <typename B>
std::vector<B> blocks_of(const Network& net, const std::vector<int>& order) {
  std::vector<B> blocks;
  for (int u : order) {
    if (blocks.empty() || !same_sources(net, blocks.back().units[0], u)) {
      B b;
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) b.sources.push_back(net.link_src[l]);
      blocks.push_back(b);
    }
    blocks.back().units.push_back(u);
  }
  for (B& b : blocks) {
    const size_t r_count = b.units.size(), j_count = b.sources.size();
    b.uniform_tanh = true;
    for (int u : b.units)
      b.uniform_tanh = b.uniform_tanh && net.act_func[u] == ActFunc::TanH && net.out_func[u] == OutFunc::Identity;
    b.w_link.resize(r_count * j_count);
    for (size_t r = 0; r < r_count; ++r)
      for (size_t j = 0; j < j_count; ++j) b.w_link[j * r_count + r] = net.link_begin[b.units[r]] + static_cast<int>(j);
    pad_links(b);
  }
  return blocks;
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

// The slope rows of the generic sweep: the sources in order, then the
// bias's 1, zero-padded to a multiple of 8.
void own_rows(const std::vector<int>& input_index, SlopeBlock& b) {
  const size_t j_count = b.sources.size();
  b.column.resize(j_count);
  for (size_t j = 0; j < j_count; ++j) b.column[j] = static_cast<int>(j);
  b.bias_column = static_cast<int>(j_count);
  b.stride = (b.bias_column + 1 + 7) / 8 * 8;
  for (size_t j = 0; j < j_count; ++j) {
    const int src = b.sources[j], k = input_index[src];
    if (k >= 0) add_to_runs(b.input_columns, static_cast<int>(j), k);
    else b.unit_columns.emplace_back(static_cast<int>(j), src);
  }
}

// Whether the net has recurrence.h's shape; if so, its kernel layout.
std::optional<KernelLayout> kernel_layout(const BatchPlan& plan, const Network& net,
                                          const std::vector<int>& input_index) {
  if (plan.hidden_blocks.size() != 1 || !plan.inputs_identity) return std::nullopt;
  const HiddenBlock& b = plan.hidden_blocks[0];
  const int units = static_cast<int>(b.units.size()), contexts = static_cast<int>(net.contexts.size());
  // Lane 15 of the outputs and of the contexts carries the bias's 1.
  if (units > kBiasLane || !b.uniform_tanh || contexts > kBiasLane ||
      plan.small_contexts.size() != net.contexts.size())
    return std::nullopt;
  KernelLayout layout;
  std::vector<int>& record_lane = layout.record_lane;
  record_lane.assign(net.unit_count, -1);
  for (int r = 0; r < units; ++r) record_lane[b.units[r]] = r;
  for (int m = 0; m < contexts; ++m) record_lane[net.contexts[m]] = kRecurrenceLanes + m;
  Recurrence& k = layout.shape;
  std::vector<int>& weight_link = layout.weight_link;
  k.fast = plan.fast;
  k.hidden = units;
  for (size_t j = 0; j < b.sources.size(); ++j) {
    const int src = b.sources[j], lane = record_lane[src];
    if (input_index[src] >= 0) {
      k.source.push_back(input_index[src]);
    } else if (lane >= kRecurrenceLanes) {
      k.source.push_back(-1 - (lane - kRecurrenceLanes));
    } else {
      return std::nullopt;
    }
    for (int r = 0; r < kRecurrenceLanes; ++r) weight_link.push_back(r < units ? b.w_link[j * units + r] : -1);
  }
  if (plan.fast) {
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
    const SmallContext& c = plan.small_contexts[m];
    // A context reading another context would see that one's new value: not this kernel's order.
    for (int i = 0; i < c.links; ++i)
      if (record_lane[c.src[i]] < 0 || (record_lane[c.src[i]] >= kRecurrenceLanes && c.src[i] != c.unit))
        return std::nullopt;
    k.from0[m] = record_lane[c.src[0]];
    if (c.links == 2) {
      k.from1[m] = record_lane[c.src[1]];
      k.two_links |= 1u << m;
    }
  }
  k.direct_contexts = true;
  for (int m = 0; m < contexts; ++m)
    k.direct_contexts = k.direct_contexts && k.from0[m] == m &&
                        (!(k.two_links >> m & 1) || k.from1[m] == kRecurrenceLanes + m);
  // Fast mode's folded terms: per context position, one per link of its context.
  for (int j = 0; plan.fast && j < k.leading_contexts; ++j) {
    const int m = -1 - k.source[j];
    for (int link = 0; link < (k.two_links >> m & 1 ? 2 : 1); ++link) {
      const int lane = link == 0 ? k.from0[m] : k.from1[m];
      const bool from_h = lane < kRecurrenceLanes;
      layout.fast_terms.push_back({j, m, link, from_h, from_h ? lane : lane - kRecurrenceLanes});
    }
  }
  // The other steps read the outputs of inputs, of the block and of contexts only.
  for (const SlopeBlock& s : plan.slope_blocks)
    for (int src : s.sources)
      if (input_index[src] < 0 && record_lane[src] < 0) return std::nullopt;
  return layout;
}

// Slope rows as windows of the kernel's records: from the block's lanes
// (bias lane 15) or from the contexts' (bias lane 31) to the last lane a source needs.
void record_rows(const KernelLayout& layout, const std::vector<int>& input_index, int inputs, SlopeBlock& s) {
  bool hidden = false, context = false, input = false;
  for (int src : s.sources) {
    input = input || input_index[src] >= 0;
    hidden = hidden || (input_index[src] < 0 && layout.record_lane[src] < kRecurrenceLanes);
    context = context || layout.record_lane[src] >= kRecurrenceLanes;
  }
  s.window = hidden ? 0 : kRecurrenceLanes;
  const int window_end = input ? delta_lane(inputs) : hidden && !context ? kRecurrenceLanes : 2 * kRecurrenceLanes;
  s.stride = window_end - s.window;
  s.column.resize(s.sources.size());
  for (size_t j = 0; j < s.sources.size(); ++j) {
    const int src = s.sources[j];
    const int lane = input_index[src] >= 0 ? 2 * kRecurrenceLanes + input_index[src] : layout.record_lane[src];
    s.column[j] = lane - s.window;
  }
  s.bias_column = kBiasLane;
  s.from_rows = hidden && !context && !input;
}

// The backward step: one output block of Act_IdentityPlusBias units, all
// the outputs in order, summing from the block's units only.
void backward_layout(const BatchPlan& plan, const Network& net, KernelLayout& layout) {
  const SlopeBlock* out = plan.slope_blocks.size() == 2 ? &plan.slope_blocks[1] : nullptr;
  layout.backward_capable = plan.fast && out && plan.slope_blocks[0].units == plan.hidden_blocks[0].units &&
                            out->units == net.outputs && out->from_rows && out->identity_plus_bias &&
                            net.outputs.size() <= kRecurrenceLanes;
  if (!layout.backward_capable) return;
  const size_t outputs = net.outputs.size(), positions = out->sources.size();
  layout.shape.outputs = static_cast<int>(outputs);
  layout.out_weight_link.assign(kRecurrenceLanes * kRecurrenceLanes, -1);
  layout.back_weight_link.assign(outputs * kRecurrenceLanes, -1);
  for (size_t j = 0; j < positions; ++j)
    for (size_t o = 0; o < outputs; ++o) {
      const int lane = layout.record_lane[out->sources[j]], link = out->w_link[j * outputs + o];
      layout.out_weight_link[lane * kRecurrenceLanes + o] = link;
      layout.back_weight_link[o * kRecurrenceLanes + lane] = link;
    }
}

// Fast mode's generic sweep: the input units' part of each hidden sum
// depends on the pattern only, so it becomes one matrix product before the
// sweep, and the sweep keeps only the other sources.
void split_inputs(const std::vector<int>& input_index, HiddenBlock& b) {
  const size_t r_count = b.units.size();
  HiddenBlock rest;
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

}  // namespace

BatchPlan::BatchPlan(const Network& net, bool fast_mode, bool portable) : structure(net), fast(fast_mode) {
  hidden_blocks = blocks_of<HiddenBlock>(net, net.hidden);
  trained = net.hidden;
  trained.insert(trained.end(), net.outputs.begin(), net.outputs.end());
  slope_blocks = blocks_of<SlopeBlock>(net, trained);
  trained_index.assign(net.unit_count, -1);
  for (size_t i = 0; i < trained.size(); ++i) trained_index[trained[i]] = static_cast<int>(i);
  for (SlopeBlock& b : slope_blocks) {
    b.identity_plus_bias = true;
    for (int u : b.units) {
      b.has_output = b.has_output || net.kind[u] == Kind::Output;
      b.identity_plus_bias = b.identity_plus_bias && net.kind[u] == Kind::Output &&
                             net.act_func[u] == ActFunc::IdentityPlusBias && net.out_func[u] == OutFunc::Identity;
    }
  }
  identity_contexts = true;
  for (int c : net.contexts)
    identity_contexts =
        identity_contexts && net.act_func[c] == ActFunc::Identity && net.out_func[c] == OutFunc::Identity;
  std::vector<int> input_index(net.unit_count, -1);
  for (size_t k = 0; k < net.inputs.size(); ++k) input_index[net.inputs[k]] = static_cast<int>(k);
  bool small = identity_contexts;
  for (int c : net.contexts) {
    const int links = net.link_begin[c + 1] - net.link_begin[c];
    small = small && (links == 1 || links == 2);
  }
  for (size_t i = 0; small && i < net.contexts.size(); ++i) {
    const int c = net.contexts[i], l = net.link_begin[c];
    SmallContext sc{c, net.link_begin[c + 1] - l, {net.link_src[l], net.link_src[l]}, {l, -1}};
    if (sc.links == 2) sc.src[1] = net.link_src[l + 1], sc.link[1] = l + 1;
    small_contexts.push_back(sc);
  }
  inputs_identity = true;
  for (int u : net.inputs) inputs_identity = inputs_identity && net.out_func[u] == OutFunc::Identity;
  // Each hidden unit's error from the outputs: one link per (output, hidden)
  // pair, taken last output first as the per-pattern loop does.
  back.assign(net.hidden.size(), {});
  std::vector<int> hidden_index(net.unit_count, -1);
  for (size_t i = 0; i < net.hidden.size(); ++i) hidden_index[net.hidden[i]] = static_cast<int>(i);
  for (int k = static_cast<int>(net.outputs.size()) - 1; k >= 0; --k) {
    const int o = net.outputs[k];
    for (int l = net.link_begin[o]; l < net.link_begin[o + 1]; ++l)
      if (hidden_index[net.link_src[l]] >= 0) {
        BackLinks& b = back[hidden_index[net.link_src[l]]];
        b.links.push_back(l);
        b.outputs.push_back(o);
      }
  }
  // The register kernels write all of a block's padded lanes (up to 16).
  for (const HiddenBlock& b : hidden_blocks) sweep_width = std::max(sweep_width, b.units.size());
  for (const SlopeBlock& b : slope_blocks) finish_width = std::max(finish_width, b.units.size());
  std::optional<KernelLayout> layout;
  if (!portable && recurrence_supported()) layout = kernel_layout(*this, net, input_index);
  recurrence = layout.has_value();
  if (recurrence) {
    kernel = std::move(*layout);
    for (SlopeBlock& s : slope_blocks) record_rows(kernel, input_index, static_cast<int>(net.inputs.size()), s);
    backward_layout(*this, net, kernel);
    return;  // the kernel replaces the generic sweep: nothing below concerns it
  }
  for (SlopeBlock& s : slope_blocks) own_rows(input_index, s);
  if (fast)
    for (HiddenBlock& b : hidden_blocks) split_inputs(input_index, b);
  // A hidden block whose units and sources are those of a slope block sums
  // from that block's rows (first in both lists: hidden units come first).
  for (size_t i = 0; i < hidden_blocks.size(); ++i) {
    HiddenBlock& b = hidden_blocks[i];
    const bool same = !fast && b.lanes && i < slope_blocks.size() && slope_blocks[i].units == b.units &&
                      slope_blocks[i].sources == b.sources;
    b.row_block = same ? static_cast<int>(i) : -1;
    if (same) slope_blocks[i].hidden_row = true;
    if (!same)
      for (int src : b.sources) inputs_in_state = inputs_in_state || input_index[src] >= 0;
  }
  for (int c : net.contexts)
    for (int l = net.link_begin[c]; l < net.link_begin[c + 1]; ++l)
      inputs_in_state = inputs_in_state || input_index[net.link_src[l]] >= 0;
}

bool BatchPlan::fits(const Network& net) const {
  const Network& s = structure;
  return net.unit_count == s.unit_count && net.kind == s.kind && net.act_func == s.act_func &&
         net.out_func == s.out_func && net.link_begin == s.link_begin && net.link_src == s.link_src &&
         net.inputs == s.inputs && net.hidden == s.hidden && net.outputs == s.outputs && net.contexts == s.contexts;
}

}  // namespace nets::je_batch
