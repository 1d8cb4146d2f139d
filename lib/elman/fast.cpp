#include "lib/elman/fast.h"

#include <Eigen/Dense>
#include <algorithm>
#include <thread>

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

// a · bᵀ over the pattern columns, split over two threads when it pays.
Matrix outer_sum(const Matrix& a, const Matrix& b) {
  const Eigen::Index n = a.cols();
  if (n < 512) return a * b.transpose();
  const Eigen::Index half = n / 2;
  Matrix first;
  std::thread worker([&] { first = a.leftCols(half) * b.leftCols(half).transpose(); });
  Matrix second = a.rightCols(n - half) * b.rightCols(n - half).transpose();
  worker.join();
  return first + second;
}

}  // namespace

float fast_gradient(const ElmanNetwork& net, NetState& state, const PatternData& patterns, bool quickprop,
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
  std::vector<Matrix> pre(groups.size());
  for (size_t i = 0; i < sweep_groups; ++i) pre[i] = groups[i].w_static * x(groups[i].static_inputs, Eigen::all);

  Matrix out(units, n), act(units, n);
  reset_contexts(net, state);
  std::vector<float> saved(net.outputs.size());
  Vector gathered;
  for (int p = 0; p < n; ++p) {
    for (size_t k = 0; k < net.inputs.size(); ++k) {
      const int u = net.inputs[k];
      state.act[u] = patterns.input_of(p)[k];
      state.out[u] = output(net.out_func[u], state.act[u]);
    }
    for (size_t i = 0; i < sweep_groups; ++i) {
      const Group& gr = groups[i];
      gathered.resize(static_cast<Eigen::Index>(gr.dynamic_cols.size()));
      for (size_t c = 0; c < gr.dynamic_cols.size(); ++c) gathered[c] = state.out[gr.cols[gr.dynamic_cols[c]]];
      Array s = pre[i].col(p) + gr.w_dynamic * gathered;
      Array a = activate(net, gr, s);
      Array o = outputs_of(net, gr, a);
      for (size_t r = 0; r < gr.rows.size(); ++r) {
        state.act[gr.rows[r]] = a(r, 0);
        state.out[gr.rows[r]] = o(r, 0);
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
    Array s = gr.w * out(gr.cols, Eigen::all);
    Array a = activate(net, gr, s);
    Array o = outputs_of(net, gr, a);
    out(gr.rows, Eigen::all) = o.matrix();
    act(gr.rows, Eigen::all) = a.matrix();
    for (size_t r = 0; r < gr.rows.size(); ++r) {
      state.out[gr.rows[r]] = o(r, n - 1);
      state.act[gr.rows[r]] = a(r, n - 1);
    }
  }

  // Backward, batched: outputs, then hidden levels from the top.
  Matrix accm = Matrix::Zero(units, n);
  float error = 0.0f;
  for (size_t i = groups.size(); i-- > 0;) {
    const Group& gr = groups[i];
    const bool is_output = i + 1 == groups.size();
    Array a = act(gr.rows, Eigen::all).array();
    Array delta;
    if (is_output) {
      Array d = t.array() - out(gr.rows, Eigen::all).array();
      if (dmax >= 0.0f) d = (d.abs() <= dmax).select(0.0f, d);
      error += d.square().sum();
      delta = d * derivatives(net, gr, a, quickprop);
    } else {
      delta = derivatives(net, gr, a, quickprop) * accm(gr.rows, Eigen::all).array();
    }
    Matrix dm = delta.matrix();
    Vector gb = -dm.rowwise().sum();
    Matrix gw = -outer_sum(dm, out(gr.cols, Eigen::all));
    if (!gr.hidden_cols.empty()) {
      std::vector<int> hidden_units;
      for (int c : gr.hidden_cols) hidden_units.push_back(gr.cols[c]);
      accm(hidden_units, Eigen::all) += gr.w_hidden.transpose() * dm;
    }
    const int nr = static_cast<int>(gr.rows.size());
    for (int r = 0; r < nr; ++r) g[gr.rows[r]] += gb[r];
    for (size_t c = 0; c < gr.cols.size(); ++c)
      for (int r = 0; r < nr; ++r) {
        const int l = gr.link[c * nr + r];
        if (l >= 0) g[static_cast<size_t>(units + l)] += gw(r, static_cast<Eigen::Index>(c));
      }
  }
  return error;
}

}  // namespace elman
