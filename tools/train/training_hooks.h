#pragma once
// What a training run hands back to snns-train: checkpoint files, the
// progress line on a terminal, and stopping on SIGINT/SIGTERM after the
// current cycle (the final outputs would describe an unfinished run, so
// none is written). Tool-side: it writes files and the terminal.
#include <chrono>
#include <string>
#include <vector>

#include "lib/cli/interrupt.h"
#include "lib/nets/training_run.h"

// The file name of the checkpoint after `cycle` (a printf pattern with one
// %d-style field); cli::UsageError for a pattern without one.
std::string checkpoint_name(const std::string& pattern, int cycle);

// "interrupted after cycle C of N; kept FILES; wrote nothing else".
std::string stopped_message(int signal_number, int cycle, int cycles, const std::vector<std::string>& kept);

class SessionHooks : public nets::SessionObserver {
 public:
  // Checkpoints go to files named by `pattern`, and each file written is
  // added to `kept`; `progress`: show the cycle on stderr (a terminal).
  SessionHooks(const nets::TrainingRun& run, std::string pattern, std::vector<std::string>& kept, bool progress,
               int cycles)
      : run_(run), pattern_(std::move(pattern)), kept_(kept), progress_(progress), cycles_(cycles) {}

  void checkpoint(int cycle, const nets::Network& net, const nets::NetState& state) override;
  bool stop_after(int cycle, const nets::Errors& train) override;
  void clear_progress() const;

  cli::StopOnInterrupt stop;

 private:
  const nets::TrainingRun& run_;
  std::string pattern_;
  std::vector<std::string>& kept_;
  bool progress_;
  int cycles_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now(), last_shown_ = started_;
  bool shown_ = false;
};
