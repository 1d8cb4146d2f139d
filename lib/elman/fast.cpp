#include "lib/elman/fast.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace elman {
namespace {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1>;
using Array = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic>;

// Units computed together: one level of hidden units, or the outputs.
struct Group {
  std::vector<int> rows;  // units
  std::vector<int> cols;  // their sources, ascending
  Matrix w;               // rows × cols, 0 where there is no link
  std::vector<int> link;  // rows × cols (column-major), link index or -1
  Vector bias;
  bool uniform = true;    // all rows share one activation function
  ActFunc func = ActFunc::Identity;
  bool out_identity = true;
  // Sweep groups: inputs' part precomputed over all patterns.
  std::vector<int> static_cols, dynamic_cols;  // positions in cols
  std::vector<int> static_inputs;              // input index of each static col
  Matrix w_static, w_dynamic;
  std::vector<int> hidden_cols;  // positions in cols of hidden sources
  Matrix w_hidden;
};

Group make_group(const ElmanNetwork& net, std::vector<int> rows) {
  Group g;
  g.rows = std::move(rows);
  for (int u : g.rows)
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) g.cols.push_back(net.link_src[l]);
  std::sort(g.cols.begin(), g.cols.end());
  g.cols.erase(std::unique(g.cols.begin(), g.cols.end()), g.cols.end());
  const int nr = static_cast<int>(g.rows.size()), nc = static_cast<int>(g.cols.size());
  g.w = Matrix::Zero(nr, nc);
  g.link.assign(static_cast<size_t>(nr) * nc, -1);
  g.bias.resize(nr);
  g.func = net.act_func[g.rows[0]];
  for (int r = 0; r < nr; ++r) {
    const int u = g.rows[r];
    g.bias[r] = net.bias[u];
    g.uniform = g.uniform && net.act_func[u] == g.func;
    g.out_identity = g.out_identity && net.out_func[u] == OutFunc::Identity;
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
      const int c = static_cast<int>(std::lower_bound(g.cols.begin(), g.cols.end(), net.link_src[l]) - g.cols.begin());
      g.w(r, c) = net.weight[l];
      g.link[static_cast<size_t>(c) * nr + r] = l;
    }
  }
  std::vector<int> input_index(net.unit_count, -1);
  for (size_t k = 0; k < net.inputs.size(); ++k) input_index[net.inputs[k]] = static_cast<int>(k);
  for (int c = 0; c < nc; ++c) {
    const int src = g.cols[c];
    if (input_index[src] >= 0) {
      g.static_cols.push_back(c);
      g.static_inputs.push_back(input_index[src]);
    } else {
      g.dynamic_cols.push_back(c);
    }
    if (net.kind[src] == Kind::Hidden) g.hidden_cols.push_back(c);
  }
  g.w_static = g.w(Eigen::all, g.static_cols);
  g.w_dynamic = g.w(Eigen::all, g.dynamic_cols);
  g.w_hidden = g.w(Eigen::all, g.hidden_cols);
  return g;
}

// Activation of a group's rows from their net inputs (columns = patterns).
Array activate(const ElmanNetwork& net, const Group& g, const Array& s) {
  Array a(s.rows(), s.cols());
  auto biased = [&] { return (s.colwise() + g.bias.array()).eval(); };
  if (g.uniform) {
    switch (g.func) {
      case ActFunc::Logistic: a = (1.0f + (-biased()).exp()).inverse(); break;
      case ActFunc::TanH: a = biased().tanh(); break;
      case ActFunc::Identity: a = s; break;
      case ActFunc::IdentityPlusBias: a = biased(); break;
    }
  } else {
    for (Eigen::Index r = 0; r < s.rows(); ++r)
      for (Eigen::Index c = 0; c < s.cols(); ++c) a(r, c) = activation(net.act_func[g.rows[r]], s(r, c), g.bias[r]);
  }
  return a;
}

Array outputs_of(const ElmanNetwork& net, const Group& g, const Array& act) {
  if (g.out_identity) return act;
  Array o(act.rows(), act.cols());
  for (Eigen::Index r = 0; r < act.rows(); ++r)
    for (Eigen::Index c = 0; c < act.cols(); ++c) o(r, c) = output(net.out_func[g.rows[r]], act(r, c));
  return o;
}

// Derivative from activations (the Out_Identity case; ELMAN.md §2).
Array derivatives(const ElmanNetwork& net, const Group& g, const Array& act, bool quickprop) {
  Array d(act.rows(), act.cols());
  for (Eigen::Index r = 0; r < act.rows(); ++r) {
    switch (net.act_func[g.rows[r]]) {
      case ActFunc::Logistic: d.row(r) = act.row(r) * (1.0f - act.row(r)); break;
      case ActFunc::TanH: d.row(r) = 1.0f - act.row(r).square(); break;
      default: d.row(r).setOnes(); break;
    }
  }
  if (quickprop) d += 0.1f;
  return d;
}

}  // namespace

float FastGradient::run(const ElmanNetwork& net, NetState& state, const PatternData& patterns, bool quickprop,
                         float dmax, float teacher, std::vector<float>& g) {
  const int n = patterns.count;
  const int units = net.unit_count;
  // Hidden levels: a unit comes one level after its latest hidden source.
  std::vector<int> level(units, 0);
  int levels = 0;
  for (int h : net.hidden) {
    int lv = 0;
    for (int l = net.link_begin[h]; l < net.link_begin[h + 1]; ++l)
      if (net.kind[net.link_src[l]] == Kind::Hidden) lv = std::max(lv, level[net.link_src[l]] + 1);
    level[h] = lv;
    levels = std::max(levels, lv + 1);
  }
  std::vector<Group> groups;
  for (int lv = 0; lv < levels; ++lv) {
    std::vector<int> rows;
    for (int h : net.hidden)
      if (level[h] == lv) rows.push_back(h);
    groups.push_back(make_group(net, rows));
  }
  groups.push_back(make_group(net, net.outputs));
  // Outputs wait until after the sweep unless a context reads them (Jordan).
  bool outputs_in_sweep = false;
  for (int c : net.contexts)
    for (int l = net.link_begin[c]; l < net.link_begin[c + 1]; ++l)
      outputs_in_sweep = outputs_in_sweep || net.kind[net.link_src[l]] == Kind::Output;
  const size_t sweep_groups = groups.size() - (outputs_in_sweep ? 0 : 1);

  Eigen::Map<const Matrix> x(patterns.input.data(), patterns.inputs, n);
  Eigen::Map<const Matrix> t(patterns.target.data(), patterns.outputs, n);
  pre_.resize(groups.size());
  for (size_t i = 0; i < sweep_groups; ++i) {
    src_ = x(groups[i].static_inputs, Eigen::all);
    pre_[i].noalias() = groups[i].w_static * src_;
  }
  std::vector<Matrix>& pre = pre_;
  Matrix& out = out_;
  Matrix& act = act_;
  out.resize(units, n);
  act.resize(units, n);
  reset_contexts(net, state);
  std::vector<float> saved(net.outputs.size());
  // Row-major copies of the context/hidden weights for the per-pattern loop.
  std::vector<std::vector<float>> dyn_w(sweep_groups);
  std::vector<std::vector<int>> dyn_src(sweep_groups);
  for (size_t i = 0; i < sweep_groups; ++i) {
    const Group& gr = groups[i];
    for (Eigen::Index r = 0; r < gr.w_dynamic.rows(); ++r)
      for (Eigen::Index c = 0; c < gr.w_dynamic.cols(); ++c) dyn_w[i].push_back(gr.w_dynamic(r, c));
    for (int c : gr.dynamic_cols) dyn_src[i].push_back(gr.cols[c]);
  }
  for (int p = 0; p < n; ++p) {
    for (size_t k = 0; k < net.inputs.size(); ++k) {
      const int u = net.inputs[k];
      state.act[u] = patterns.input_of(p)[k];
      state.out[u] = output(net.out_func[u], state.act[u]);
    }
    for (size_t i = 0; i < sweep_groups; ++i) {
      const Group& gr = groups[i];
      const float* w = dyn_w[i].data();
      const int* src = dyn_src[i].data();
      const size_t nd = dyn_src[i].size();
      const float* pre_p = pre[i].data() + static_cast<size_t>(p) * gr.rows.size();
      float sums[64];
      const size_t nr = gr.rows.size();
      float* sum = nr <= 64 ? sums : nullptr;
      std::vector<float> big;
      if (!sum) {
        big.resize(nr);
        sum = big.data();
      }
      for (size_t r = 0; r < nr; ++r) {
        float v = pre_p[r] + gr.bias[r];
        for (size_t j = 0; j < nd; ++j) v += w[r * nd + j] * state.out[src[j]];
        sum[r] = v;
      }
      Eigen::Map<Eigen::ArrayXf> sv(sum, static_cast<Eigen::Index>(nr));
      if (gr.uniform && gr.func == ActFunc::TanH) sv = sv.tanh();
      else if (gr.uniform && gr.func == ActFunc::Logistic) sv = (1.0f + (-sv).exp()).inverse();
      for (size_t r = 0; r < nr; ++r) {
        const int u = gr.rows[r];
        // The bias is already in the sum; Identity ignores it.
        const float a = gr.uniform && (gr.func == ActFunc::TanH || gr.func == ActFunc::Logistic)
                            ? sum[r]
                            : activation(net.act_func[u], sum[r] - gr.bias[r], gr.bias[r]);
        state.act[u] = a;
        state.out[u] = output(net.out_func[u], a);
      }
    }
    out.col(p) = Eigen::Map<const Vector>(state.out.data(), units);
    act.col(p) = Eigen::Map<const Vector>(state.act.data(), units);
    if (outputs_in_sweep) {
      update_contexts(net, state, patterns.target_of(p), teacher, saved.data());
    } else {
      for (int c : net.contexts) update_unit(net, state, c);
    }
  }
  if (!outputs_in_sweep) {
    const Group& gr = groups.back();
    src_ = out(gr.cols, Eigen::all);
    sum_.noalias() = gr.w * src_;
    Array a = activate(net, gr, sum_.array());
    Array o = outputs_of(net, gr, a);
    out(gr.rows, Eigen::all) = o.matrix();
    act(gr.rows, Eigen::all) = a.matrix();
    for (size_t r = 0; r < gr.rows.size(); ++r) {
      state.out[gr.rows[r]] = o(r, n - 1);
      state.act[gr.rows[r]] = a(r, n - 1);
    }
  }

  // Backward, batched: outputs, then hidden levels from the top.
  Matrix& accm = acc_;
  accm.setZero(units, n);
  float error = 0.0f;
  for (size_t i = groups.size(); i-- > 0;) {
    const Group& gr = groups[i];
    const bool is_output = i + 1 == groups.size();
    rows_ = act(gr.rows, Eigen::all);
    Matrix& dm = delta_;
    if (is_output) {
      diff_ = t - out(gr.rows, Eigen::all);
      if (dmax >= 0.0f) diff_ = (diff_.array().abs() <= dmax).select(0.0f, diff_.array()).matrix();
      error += diff_.squaredNorm();
      dm = (diff_.array() * derivatives(net, gr, rows_.array(), quickprop)).matrix();
    } else {
      diff_ = accm(gr.rows, Eigen::all);
      dm = (derivatives(net, gr, rows_.array(), quickprop) * diff_.array()).matrix();
    }
    Vector gb = -dm.rowwise().sum();
    src_ = out(gr.cols, Eigen::all);
    gw_.noalias() = dm * src_.transpose();
    if (!gr.hidden_cols.empty()) {
      std::vector<int> hidden_units;
      for (int c : gr.hidden_cols) hidden_units.push_back(gr.cols[c]);
      sum_.noalias() = gr.w_hidden.transpose() * dm;
      accm(hidden_units, Eigen::all) += sum_;
    }
    const int nr = static_cast<int>(gr.rows.size());
    for (int r = 0; r < nr; ++r) g[gr.rows[r]] += gb[r];
    for (size_t c = 0; c < gr.cols.size(); ++c)
      for (int r = 0; r < nr; ++r) {
        const int l = gr.link[c * nr + r];
        if (l >= 0) g[static_cast<size_t>(units + l)] -= gw_(r, static_cast<Eigen::Index>(c));
      }
  }
  return error;
}

}  // namespace elman
