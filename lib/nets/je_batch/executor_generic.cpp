// The generic executor: the recurrence pattern by pattern over the plan's
// unit blocks, for every net the engine applies to and every CPU; then the
// steps across patterns (steps.h) in exact lanes.
#include <algorithm>

#include "lib/nets/arith.h"
#include "lib/nets/je_batch/executor.h"
#include "lib/nets/je_batch/kernels.h"
#include "lib/nets/je_batch/steps.h"
#include "lib/nets/exact_tanh.h"

namespace nets::je_batch {
namespace {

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

class GenericExecutor final : public Executor {
 public:
  explicit GenericExecutor(const BatchPlan& plan)
      : plan_(plan), sums_(plan.sweep_width), finish_sums_(plan.finish_width), in_out_(plan.structure.inputs.size()) {}

  void begin(const Cycle& c, BatchWorkspace& w, NetState&) override {
    // Fast mode: the input units' part of the hidden sums, one matrix product.
    if (!plan_.fast) return;
    Eigen::Map<const Eigen::MatrixXf> x(c.patterns.input.data(), c.patterns.inputs, c.patterns.count);
    for (size_t i = 0; i < plan_.hidden_blocks.size(); ++i) {
      const std::vector<int>& inputs = plan_.hidden_blocks[i].static_inputs;
      if (!inputs.empty()) w.weights.hidden[i].pre.noalias() = w.weights.hidden[i].w_static * x(inputs, Eigen::all);
    }
  }

  void sweep(const Cycle& c, BatchWorkspace& w, NetState& state, int begin, int end) override;

  void finish(const Cycle& c, BatchWorkspace& w, int begin, int end) override {
    across_patterns(plan_, exact_kernels(), c, w, finish_sums_.data(), begin, end);
  }

  void end(const Cycle& c, BatchWorkspace& w, NetState& state) override { leave_outputs(c, w, state); }

 private:
  float* own_row(BatchWorkspace& w, size_t bi, int p) {
    return w.own_rows[bi].data() + static_cast<size_t>(p) * plan_.slope_blocks[bi].stride;
  }
  // The row's other units' outputs. One float at a time: these outputs were
  // just stored one at a time, and a vector load of them would wait for the
  // stores to complete.
  float* fill_row(BatchWorkspace& w, const NetState& state, size_t bi, int p) {
    float* row = own_row(w, bi, p);
    for (const auto& [j, src] : plan_.slope_blocks[bi].unit_columns) row[j] = state.out[src];
    return row;
  }
  void update_contexts(const Network& net, const BatchWorkspace& w, NetState& state) const;

  const BatchPlan& plan_;
  std::vector<float> sums_, finish_sums_;
  std::vector<float> in_out_;  // one pattern's input unit outputs
};

void GenericExecutor::sweep(const Cycle& c, BatchWorkspace& w, NetState& state, int begin, int end) {
  const Network& net = c.net;
  const PatternData& patterns = c.patterns;
  const size_t n = static_cast<size_t>(w.n);
  // The input units' outputs in the slope rows, for the whole chunk.
  for (int p = begin; p < end; ++p) {
    const float* in = patterns.input_of(p);
    const float* x = in;
    if (!plan_.inputs_identity) {
      for (size_t k = 0; k < net.inputs.size(); ++k) in_out_[k] = output(net.out_func[net.inputs[k]], in[k]);
      x = in_out_.data();
    }
    for (size_t bi = 0; bi < plan_.slope_blocks.size(); ++bi)
      copy_runs(plan_.slope_blocks[bi].input_columns, x, own_row(w, bi, p));
  }
  for (int p = begin; p < end; ++p) {
    if (plan_.inputs_in_state || p == w.n - 1) {
      const float* in = patterns.input_of(p);
      for (size_t k = 0; k < net.inputs.size(); ++k) {
        const int u = net.inputs[k];
        state.act[u] = in[k];
        state.out[u] = output(net.out_func[u], in[k]);
      }
    }
    for (size_t i = 0; i < plan_.hidden_blocks.size(); ++i) {
      const HiddenBlock& b = plan_.hidden_blocks[i];
      const HiddenWeights& bw = w.weights.hidden[i];
      const size_t r_count = b.units.size(), j_count = b.sources.size();
      const float* padded = bw.padded.data();
      float* s = sums_.data();
      // Side by side, but each unit's sum still runs over its links in memory order.
      if (b.row_block >= 0) {
        const float* row = fill_row(w, state, static_cast<size_t>(b.row_block), p);
        const int* column = plan_.slope_blocks[b.row_block].column.data();
        if (b.lanes == 4) row_sums<4>(padded, column, j_count, row, s);
        else if (b.lanes == 8) row_sums<8>(padded, column, j_count, row, s);
        else if (b.lanes == 12) row_sums<12>(padded, column, j_count, row, s);
        else row_sums<16>(padded, column, j_count, row, s);
      } else if (b.lanes == 4) {
        row_sums<4>(padded, b.sources.data(), j_count, state.out.data(), s);
      } else if (b.lanes == 8) {
        row_sums<8>(padded, b.sources.data(), j_count, state.out.data(), s);
      } else if (b.lanes == 12) {
        row_sums<12>(padded, b.sources.data(), j_count, state.out.data(), s);
      } else if (b.lanes == 16) {
        row_sums<16>(padded, b.sources.data(), j_count, state.out.data(), s);
      } else {
        std::fill(s, s + r_count, 0.0f);
        for (size_t j = 0; j < j_count; ++j) {
          const float x = state.out[b.sources[j]];
          const float* wj = bw.w.data() + j * r_count;
          for (size_t r = 0; r < r_count; ++r) s[r] = s[r] + wj[r] * x;
        }
      }
      if (!b.static_inputs.empty()) {
        const float* pre = bw.pre.data() + static_cast<size_t>(p) * r_count;
        for (size_t r = 0; r < r_count; ++r) s[r] += pre[r];
      }
      if (b.uniform_tanh) {
        // tanh_act's arithmetic, the whole block at once (the padding lanes too: they are 0).
        for (size_t r = 0; r < r_count; ++r) s[r] = s[r] + bw.bias[r];
        tanh_exact(s, s, b.lanes ? b.lanes : static_cast<int>(r_count));
        for (size_t r = 0; r < r_count; ++r) {
          const int u = b.units[r];
          state.act[u] = state.out[u] = s[r];
          w.deriv[u * n + p] = s[r];  // the activation: the steps across patterns turn it into the derivative
        }
        continue;
      }
      for (size_t r = 0; r < r_count; ++r) {
        const int u = b.units[r];
        const float a = activation(net.act_func[u], s[r], net.bias[u]);
        state.act[u] = a;
        state.out[u] = output(net.out_func[u], a);
        w.deriv[u * n + p] = derivative(net.act_func[u], a, s[r], net.bias[u]);
      }
    }
    // The other slope rows' sources, for the steps across patterns.
    for (size_t bi = 0; bi < plan_.slope_blocks.size(); ++bi)
      if (!plan_.slope_blocks[bi].hidden_row) fill_row(w, state, bi, p);
    update_contexts(net, w, state);
  }
}

void GenericExecutor::update_contexts(const Network& net, const BatchWorkspace& w, NetState& state) const {
  if (!plan_.small_contexts.empty()) {
    float* out = state.out.data();
    for (size_t m = 0; m < plan_.small_contexts.size(); ++m) {
      const SmallContext& sc = plan_.small_contexts[m];
      const std::array<float, 2>& cw = w.weights.small_context[m];
      float sum = 0.0f + cw[0] * out[sc.src[0]];
      if (sc.links == 2) sum = sum + cw[1] * out[sc.src[1]];
      state.act[sc.unit] = out[sc.unit] = sum;
    }
  } else if (plan_.identity_contexts) {
    // Act_Identity/Out_Identity contexts: the net input is the new output.
    float* act = state.act.data();
    float* out = state.out.data();
    for (int c : net.contexts) {
      float sum = 0.0f;
      for (int l = net.link_begin[c]; l < net.link_begin[c + 1]; ++l) sum = sum + net.weight[l] * out[net.link_src[l]];
      act[c] = out[c] = sum;
    }
  } else {
    for (int c : net.contexts) update_unit(net, state, c);
  }
}

}  // namespace

std::unique_ptr<Executor> make_generic_executor(const BatchPlan& plan) {
  return std::make_unique<GenericExecutor>(plan);
}

}  // namespace nets::je_batch
