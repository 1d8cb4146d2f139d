// The paper workload (golden/train/paper-init): 16-10-12 Elman net, 3000
// patterns, JE_Weights(0.0001, -0.0001, 0, 1, 0.2) seed 7, JE_Rprop 0.001 0.01
// 5 0, 1000 cycles, in exact and in fast mode. SNNS 4.3 takes 3.35 s.
// Each mode runs RUNS times (default 5); the median and the fastest run are
// reported, because a shared virtual machine's speed varies between runs.
// (CPU times count the waiting thread's spinning too.)
// Usage: elman_train_bench [CASE_DIR] [CYCLES] [exact|fast|both] [RUNS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "lib/cli/io.h"
#include "lib/nets/files.h"
#include "lib/nets/init.h"
#include "lib/nets/training.h"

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

Run train(const nets::LoadedNet& loaded, const nets::PatternData& patterns, int cycles, bool fast) {
  nets::Network net = loaded.net;
  nets::NetState state = net.loaded_state();
  nets::Drand48 random(7);
  nets::je_weights(net, state, {0.0001f, -0.0001f, 0.0f, 1.0f, 0.2f}, random);
  nets::JeTrainer trainer(nets::LearnSpec::from_snns("JE_Rprop", {0.001f, 0.01f, 5.0f, 0.0f}), fast);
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
    nets::LoadedNet loaded = nets::load_net(net_text.text, net_text.name);
    nets::PatternData patterns = nets::load_patterns(pat_text.text, pat_text.name);
    const double steps = static_cast<double>(patterns.count) * cycles;
    const std::string only = argc > 3 ? argv[3] : "both";
    const int runs = argc > 4 ? std::max(1, std::stoi(argv[4])) : 5;
    // Runs sorted by wall time: [0] the fastest, [runs / 2] the median.
    const auto repeat = [&](bool fast) {
      std::vector<Run> r;
      for (int i = 0; i < runs; ++i) r.push_back(train(loaded, patterns, cycles, fast));
      std::sort(r.begin(), r.end(), [](const Run& a, const Run& b) { return a.seconds < b.seconds; });
      return r;
    };
    const std::vector<Run> exact = only == "fast" ? std::vector<Run>{} : repeat(false);
    const std::vector<Run> fast = only == "exact" ? std::vector<Run>{} : repeat(true);
    const auto report = [&](const char* name, const std::vector<Run>& r) {
      if (r.empty()) return;
      const Run& m = r[r.size() / 2];
      std::printf("%s median %.3f s (fastest %.3f s; cpu %.3f s, main thread %.3f s), %.3g pattern-steps/s, "
                  "speed-up over SNNS 4.3's 3.35 s %.1fx (fastest %.1fx), final MSE %.9g\n",
                  name, m.seconds, r[0].seconds, m.cpu_seconds, m.main_seconds, steps / m.seconds, 3.35 / m.seconds,
                  3.35 / r[0].seconds, m.mse);
    };
    std::printf("%d cycles of %d patterns, %d runs per mode\n", cycles, patterns.count, runs);
    report("exact:", exact);
    report("fast: ", fast);
    if (!exact.empty() && !fast.empty())
      std::printf("fast final MSE %+.3f%% vs exact\n", 100.0 * (fast[0].mse - exact[0].mse) / exact[0].mse);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "elman_train_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
