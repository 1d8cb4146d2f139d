#include "lib/nets/je_batch/workspace.h"

namespace nets::je_batch {

void BatchWeights::load(const BatchPlan& plan, const Network& net) {
  const auto fill = [&](std::vector<float>& to, const std::vector<int>& links) {
    to.resize(links.size());
    for (size_t i = 0; i < links.size(); ++i) to[i] = links[i] >= 0 ? net.weight[links[i]] : 0.0f;
  };
  const auto load_block = [&](const BlockShape& b, BlockWeights& to) {
    fill(to.w, b.w_link);
    fill(to.padded, b.padded_link);
    to.bias.resize(b.units.size());
    for (size_t r = 0; r < b.units.size(); ++r) to.bias[r] = net.bias[b.units[r]];
  };
  hidden.resize(plan.hidden_blocks.size());
  for (size_t i = 0; i < hidden.size(); ++i) {
    const HiddenBlock& b = plan.hidden_blocks[i];
    load_block(b, hidden[i]);
    if (b.static_inputs.empty()) continue;
    std::vector<float> w_static;
    fill(w_static, b.w_static_link);
    // [position][unit] is a column-major units × positions matrix.
    hidden[i].w_static = Eigen::Map<const Eigen::MatrixXf>(w_static.data(), static_cast<Eigen::Index>(b.units.size()),
                                                           static_cast<Eigen::Index>(b.static_inputs.size()));
  }
  slope.resize(plan.slope_blocks.size());
  for (size_t i = 0; i < slope.size(); ++i) {
    const SlopeBlock& b = plan.slope_blocks[i];
    SlopeWeights& to = slope[i];
    load_block(b, to);
    const size_t r_count = b.units.size(), j_count = b.sources.size();
    to.unit_w.resize(r_count * j_count);
    for (size_t r = 0; r < r_count; ++r)
      for (size_t j = 0; j < j_count; ++j) to.unit_w[r * j_count + j] = to.w[j * r_count + r];
  }
  small_context.resize(plan.small_contexts.size());
  for (size_t m = 0; m < small_context.size(); ++m)
    for (int i = 0; i < 2; ++i) {
      const int l = plan.small_contexts[m].link[i];
      small_context[m][i] = l >= 0 ? net.weight[l] : 0.0f;
    }
  back.resize(plan.back.size());
  for (size_t i = 0; i < back.size(); ++i) fill(back[i], plan.back[i].links);
}

void BatchWorkspace::size_for(const BatchPlan& plan, const Network& net, int patterns) {
  n = patterns;
  const size_t count = static_cast<size_t>(n), units = static_cast<size_t>(net.unit_count);
  out_t.resize(units * count);
  deriv.resize(units * count);
  acc.resize(units * count);
  delta.resize(units * count);
  skip.resize(net.outputs.size() * count);
  e.resize(count);
  last_output_act.resize(net.outputs.size());
  back_rows.resize(plan.back.size());
  for (size_t i = 0; i < plan.back.size(); ++i) {
    back_rows[i].clear();
    for (int o : plan.back[i].outputs) back_rows[i].push_back(delta.data() + o * count);
  }
  const size_t blocks = plan.slope_blocks.size();
  slope_rows.assign(blocks, nullptr);
  row_stride.assign(blocks, 0);
  delta_rows.resize(blocks);
  source_rows.resize(blocks);
  for (size_t bi = 0; bi < blocks; ++bi) {
    delta_rows[bi].clear();
    for (int u : plan.slope_blocks[bi].units) delta_rows[bi].push_back(delta.data() + u * count);
    source_rows[bi].clear();
  }
  if (plan.recurrence) return;  // the executor lays the rows into its records
  // The sweep writes the sources only: the 1 of the bias and the zero
  // padding are written once per pattern count.
  const bool fresh = rows_n_ != n;
  own_rows.resize(blocks);
  for (size_t bi = 0; bi < blocks; ++bi) {
    const SlopeBlock& b = plan.slope_blocks[bi];
    std::vector<float>& x = own_rows[bi];
    if (fresh) {
      x.assign(count * b.stride, 0.0f);
      for (size_t p = 0; p < count; ++p) x[p * b.stride + b.bias_column] = 1.0f;
    }
    slope_rows[bi] = x.data();
    row_stride[bi] = b.stride;
  }
  rows_n_ = n;
}

void BatchWorkspace::load_slopes(const BatchPlan& plan, const Network& net, const std::vector<float>& g) {
  tiles.clear();
  for (const SlopeBlock& b : plan.slope_blocks)
    for (int u : b.units) {
      const size_t at = tiles.size();
      tiles.resize(at + b.stride, 0.0f);
      for (size_t j = 0; j < b.sources.size(); ++j) tiles[at + b.column[j]] = g[net.unit_count + net.link_begin[u] + j];
      tiles[at + b.bias_column] = g[u];
    }
}

void BatchWorkspace::store_slopes(const BatchPlan& plan, const Network& net, std::vector<float>& g) const {
  const float* tile = tiles.data();
  for (const SlopeBlock& b : plan.slope_blocks)
    for (int u : b.units) {
      for (size_t j = 0; j < b.sources.size(); ++j) g[net.unit_count + net.link_begin[u] + j] = tile[b.column[j]];
      g[u] = tile[b.bias_column];
      tile += b.stride;
    }
}

}  // namespace nets::je_batch
