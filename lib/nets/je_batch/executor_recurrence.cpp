// The executors on recurrence.h's AVX-512 kernel. The kernel runs the
// recurrence and leaves a record per pattern; the recurrence executor then
// lays the block's activations out as rows and takes the steps across
// patterns (steps.h), exact or, in fast mode, fused. The backward
// executor (fast mode, outputs Act_IdentityPlusBias, no tolerance, no
// Quickprop) has the kernel's run_backward take the per-pattern backward
// step from the records instead, and only the slope sums remain.
#include "lib/nets/je_batch/executor.h"
#include "lib/nets/je_batch/kernels.h"
#include "lib/nets/je_batch/steps.h"

namespace nets::je_batch {
namespace {

class RecurrenceExecutor : public Executor {
 public:
  RecurrenceExecutor(const BatchPlan& plan, bool backward)
      : plan_(plan), kernel_(plan.kernel.shape), finish_sums_(plan.finish_width) {
    kernel_.backward = backward;
  }

  void begin(const Cycle& c, BatchWorkspace& w, NetState& state) override {
    load_kernel_weights(c.net, w.weights);
    const size_t n = static_cast<size_t>(w.n);
    stride_ = record_stride(c.patterns.inputs, kernel_.backward);
    w.records.resize(n * stride_);
    for (size_t bi = 0; bi < plan_.slope_blocks.size(); ++bi) {
      w.slope_rows[bi] = w.records.data() + plan_.slope_blocks[bi].window;
      w.row_stride[bi] = stride_;
      if (plan_.slope_blocks[bi].from_rows)
        for (int src : plan_.slope_blocks[bi].sources) w.source_rows[bi].push_back(w.deriv.data() + src * n);
    }
    activation_rows_.clear();
    for (int u : plan_.hidden_blocks[0].units) activation_rows_.push_back(w.deriv.data() + u * n);
    data_.inputs = c.patterns.input.data();
    data_.input_count = c.patterns.inputs;
    data_.targets = c.patterns.target.data();
    data_.record = w.records.data();
    for (size_t m = 0; m < c.net.contexts.size(); ++m) data_.context[m] = state.out[c.net.contexts[m]];
  }

  void sweep(const Cycle&, BatchWorkspace&, NetState&, int begin, int end) override {
    run_recurrence(kernel_, data_, begin, end);
  }

  void finish(const Cycle& c, BatchWorkspace& w, int begin, int end) override {
    // The block's activations from the records into their deriv rows (as the generic sweep leaves them).
    transpose_lanes(w.records.data(), stride_, static_cast<int>(activation_rows_.size()), activation_rows_.data(),
                    begin, end);
    across_patterns(plan_, plan_.fast ? fused_kernels() : exact_kernels(), c, w, finish_sums_.data(), begin, end);
  }

  void end(const Cycle& c, BatchWorkspace& w, NetState& state) override {
    leave_recurrence(c, w, state);
    leave_outputs(c, w, state);
  }

 protected:
  // What the per-pattern loop leaves: the last pattern's inputs, block and contexts.
  void leave_recurrence(const Cycle& c, const BatchWorkspace& w, NetState& state) const {
    const Network& net = c.net;
    const float* in = c.patterns.input_of(w.n - 1);
    for (size_t k = 0; k < net.inputs.size(); ++k) state.act[net.inputs[k]] = state.out[net.inputs[k]] = in[k];
    const float* rec = w.records.data() + static_cast<size_t>(w.n - 1) * stride_;
    for (int u : plan_.hidden_blocks[0].units) state.act[u] = state.out[u] = rec[plan_.kernel.record_lane[u]];
    for (size_t m = 0; m < net.contexts.size(); ++m)
      state.act[net.contexts[m]] = state.out[net.contexts[m]] = data_.context[m];
  }

  const BatchPlan& plan_;
  Recurrence kernel_;  // the plan's shape with this cycle's weights
  RecurrenceData data_;
  int stride_ = 0;

 private:
  void load_kernel_weights(const Network& net, const BatchWeights& weights);

  std::vector<float> finish_sums_;
  std::vector<float*> activation_rows_;  // the block's deriv rows
};

void RecurrenceExecutor::load_kernel_weights(const Network& net, const BatchWeights& weights) {
  const KernelLayout& layout = plan_.kernel;
  Recurrence& k = kernel_;
  const auto fill = [&](std::vector<float>& to, const std::vector<int>& links) {
    to.resize(links.size());
    for (size_t i = 0; i < links.size(); ++i) to[i] = links[i] >= 0 ? net.weight[links[i]] : 0.0f;
  };
  fill(k.weight, layout.weight_link);
  fill(k.out_weight, layout.out_weight_link);
  fill(k.back_weight, layout.back_weight_link);
  for (size_t o = 0; layout.backward_capable && o < net.outputs.size(); ++o) k.out_bias[o] = net.bias[net.outputs[o]];
  const std::vector<float>& bias = weights.hidden[0].bias;
  for (size_t r = 0; r < bias.size(); ++r) k.bias[r] = bias[r];
  for (size_t m = 0; m < plan_.small_contexts.size(); ++m) {
    k.w0[m] = weights.small_context[m][0];
    k.w1[m] = plan_.small_contexts[m].links == 2 ? weights.small_context[m][1] : 0.0f;
  }
  // Terms of a zero link (an Elman context's self-link, as BigNet
  // leaves it) are left out: they are zero for every pattern.
  k.weight_h.clear();
  k.weight_c.clear();
  k.from_h.clear();
  k.from_c.clear();
  for (const KernelLayout::FastTerm& t : layout.fast_terms) {
    const float w = t.link == 0 ? k.w0[t.context] : k.w1[t.context];
    if (w == 0.0f) continue;
    std::vector<float>& to = t.from_h ? k.weight_h : k.weight_c;
    for (int r = 0; r < kRecurrenceLanes; ++r) to.push_back(k.weight[16 * t.position + r] * w);
    (t.from_h ? k.from_h : k.from_c).push_back(t.lane);
  }
}

class BackwardExecutor final : public RecurrenceExecutor {
 public:
  explicit BackwardExecutor(const BatchPlan& plan) : RecurrenceExecutor(plan, true) {}

  void begin(const Cycle& c, BatchWorkspace& w, NetState& state) override {
    RecurrenceExecutor::begin(c, w, state);
    // The error signals are in the records: the block's in its lanes, the outputs' in theirs.
    const float* deltas = w.records.data() + delta_lane(c.patterns.inputs);
    delta_rows_.resize(plan_.slope_blocks.size());
    for (size_t bi = 0; bi < plan_.slope_blocks.size(); ++bi) {
      const SlopeBlock& b = plan_.slope_blocks[bi];
      delta_rows_[bi].clear();
      for (size_t r = 0; r < b.units.size(); ++r)
        delta_rows_[bi].push_back(bi == 0 ? deltas + plan_.kernel.record_lane[b.units[r]]
                                          : deltas + kRecurrenceLanes + r);
    }
  }

  void finish(const Cycle&, BatchWorkspace& w, int begin, int end) override {
    w.error += run_backward(kernel_, data_, begin, end, last_output_);
    float* tile = w.tiles.data();
    for (size_t bi = 0; bi < plan_.slope_blocks.size(); ++bi) {
      const SlopeBlock& b = plan_.slope_blocks[bi];
      fused_kernels().slopes(tile, static_cast<int>(b.units.size()), b.stride, delta_rows_[bi].data(), stride_,
                             w.slope_rows[bi], stride_, begin, end);
      tile += b.units.size() * b.stride;
    }
  }

  void end(const Cycle& c, BatchWorkspace& w, NetState& state) override {
    leave_recurrence(c, w, state);
    for (size_t k = 0; k < c.net.outputs.size(); ++k)
      state.act[c.net.outputs[k]] = state.out[c.net.outputs[k]] = last_output_[k];
  }

 private:
  std::vector<std::vector<const float*>> delta_rows_;  // per slope block, a record lane per unit
  float last_output_[kRecurrenceLanes] = {};  // the outputs of the last pattern
};

}  // namespace

std::unique_ptr<Executor> make_recurrence_executor(const BatchPlan& plan) {
  return std::make_unique<RecurrenceExecutor>(plan, false);
}

std::unique_ptr<Executor> make_backward_executor(const BatchPlan& plan) {
  return std::make_unique<BackwardExecutor>(plan);
}

std::unique_ptr<Executor> make_executor(const BatchPlan& plan, Path path) {
  switch (path) {
    case Path::Recurrence: return make_recurrence_executor(plan);
    case Path::Backward: return make_backward_executor(plan);
    case Path::Generic: break;
  }
  return make_generic_executor(plan);
}

}  // namespace nets::je_batch
