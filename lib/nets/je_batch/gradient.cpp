#include "lib/nets/je_batch/gradient.h"

#include <algorithm>

namespace nets {
namespace {

constexpr int kChunk = 64;  // patterns the second thread takes at a time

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
    je_batch::Executor* const executor = job_.executor;
    // A copy on this thread's stack: the original sits among the sweeping
    // thread's busy stack slots, and reading it there would share their cache line.
    const je_batch::Cycle job = *job_.cycle;
    const int n = workspace_.n;
    for (int begin = 0; begin < n; begin += kChunk) {
      const int end = std::min(n, begin + kChunk);
      swept_.wait_for((cycle << 32) + static_cast<std::uint64_t>(end));
      executor->finish(job, workspace_, begin, end);
    }
    done_.publish(cycle);
  }
}

bool BatchGradient::applies(const Network& net) {
  // The engine's sums start from 0 and its derivatives read only the
  // activation: it is checked against the per-pattern loop with these four.
  for (ActFunc f : net.act_func)
    if (f != ActFunc::Logistic && f != ActFunc::TanH && f != ActFunc::Identity && f != ActFunc::IdentityPlusBias)
      return false;
  for (int c : net.contexts)
    for (int l = net.link_begin[c]; l < net.link_begin[c + 1]; ++l)
      if (net.kind[net.link_src[l]] == Kind::Output) return false;
  return true;
}

float BatchGradient::run(const Network& net, NetState& state, const PatternData& patterns, bool quickprop,
                         float dmax, std::vector<float>& g) {
  if (!plan_ || !plan_->fits(net)) {
    plan_ = std::make_unique<je_batch::BatchPlan>(net, fast_, limit_ == je_batch::Path::Generic);
    workspace_ = je_batch::BatchWorkspace{};
    for (auto& e : executors_) e.reset();
  }
  const je_batch::BatchPlan& plan = *plan_;
  last_path_ = std::min(plan.path(quickprop, dmax), limit_);
  std::unique_ptr<je_batch::Executor>& executor = executors_[static_cast<int>(last_path_)];
  if (!executor) executor = je_batch::make_executor(plan, last_path_);
  const je_batch::Cycle cycle{net, patterns, quickprop, dmax};
  je_batch::BatchWorkspace& w = workspace_;
  w.size_for(plan, net, patterns.count);
  w.weights.load(plan, net);
  reset_contexts(net, state);
  executor->begin(cycle, w, state);
  // The slope sums continue from g (Quickprop seeds them with its decay term).
  w.load_slopes(plan, net, g);
  w.error = 0.0f;
  const int n = w.n;
  if (n < 2 * kChunk) {
    executor->sweep(cycle, w, state, 0, n);
    executor->finish(cycle, w, 0, n);
  } else {
    // The sweep runs ahead; the second thread takes finished chunks in order,
    // so the error and slope sums still run over the patterns in file order.
    if (!worker_.joinable()) worker_ = std::thread([this] { work(); });
    job_ = Job{executor.get(), &cycle};
    jobs_.publish(++cycle_);
    for (int begin = 0; begin < n; begin += kChunk) {
      const int end = std::min(n, begin + kChunk);
      executor->sweep(cycle, w, state, begin, end);
      swept_.publish((cycle_ << 32) + static_cast<std::uint64_t>(end));
    }
    done_.wait_for(cycle_);
  }
  executor->end(cycle, w, state);
  w.store_slopes(plan, net, g);
  return w.error;
}

}  // namespace nets
