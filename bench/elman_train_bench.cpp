// The paper workload (golden/train/paper-init): 16-10-12 Elman net, 3000
// patterns, JE_Weights(0.0001, -0.0001, 0, 1, 0.2) seed 7, JE_Rprop 0.001 0.01
// 5 0, 1000 cycles, in exact and in fast mode. SNNS 4.3 takes 3.35 s.
// Usage: elman_train_bench [CASE_DIR] [CYCLES] [exact|fast]
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

#include "lib/cli/io.h"
#include "lib/elman/files.h"
#include "lib/elman/init.h"
#include "lib/elman/training.h"

namespace {

std::string default_dir() {
  std::string here = __FILE__;  // .../bench/elman_train_bench.cpp
  return here.substr(0, here.rfind('/')) + "/../../shared/golden/train/paper-init";
}

struct Run {
  double seconds;       // wall clock
  double cpu_seconds;   // all threads of the process; on a busy machine the better measure of work
  double main_seconds;  // this thread's CPU time (the sweep; the second thread does the rest)
  float mse;
};

double thread_cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Run train(const elman::LoadedNet& loaded, const elman::PatternData& patterns, int cycles, bool fast) {
  elman::ElmanNetwork net = loaded.net;
  elman::NetState state = net.loaded_state();
  elman::Drand48 random(7);
  elman::je_weights(net, state, {0.0001f, -0.0001f, 0.0f, 1.0f, 0.2f}, random);
  elman::Trainer trainer(elman::LearnSpec::from_snns("JE_Rprop", {0.001f, 0.01f, 5.0f, 0.0f}), fast);
  float sse = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const double main_start = thread_cpu_now();
  for (int c = 0; c < cycles; ++c) sse = trainer.train_cycle(net, state, patterns);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return {seconds, cpu, thread_cpu_now() - main_start, sse / static_cast<float>(patterns.count)};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : default_dir();
  const int cycles = argc > 2 ? std::stoi(argv[2]) : 1000;
  try {
    auto net_text = cli::read_input(dir + "/start.net");
    auto pat_text = cli::read_input(dir + "/train.pat");
    elman::LoadedNet loaded = elman::load_net(net_text.text, net_text.name);
    elman::PatternData patterns = elman::load_patterns(pat_text.text, pat_text.name);
    const double steps = static_cast<double>(patterns.count) * cycles;
    const std::string only = argc > 3 ? argv[3] : "";
    Run exact = only == "fast" ? Run{1, 1, 1, 1} : train(loaded, patterns, cycles, false);
    Run fast = only == "exact" ? Run{1, 1, 1, 1} : train(loaded, patterns, cycles, true);
    std::printf("exact: %.3f s (cpu %.3f s, main thread %.3f s), %.3g pattern-steps/s, final MSE %.9g\n", exact.seconds,
                exact.cpu_seconds, exact.main_seconds, steps / exact.seconds, exact.mse);
    std::printf("fast:  %.3f s (cpu %.3f s, main thread %.3f s), %.3g pattern-steps/s, final MSE %.9g (%+.3f%% vs exact)\n",
                fast.seconds, fast.cpu_seconds, fast.main_seconds, steps / fast.seconds, fast.mse,
                100.0 * (fast.mse - exact.mse) / exact.mse);
    std::printf("SNNS 4.3: 3.35 s; speed-up exact %.1fx, fast %.1fx\n", 3.35 / exact.seconds, 3.35 / fast.seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "elman_train_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
