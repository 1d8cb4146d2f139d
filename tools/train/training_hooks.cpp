#include "tools/train/training_hooks.h"

#include <csignal>
#include <cstdio>

#include "lib/cli/io.h"
#include "lib/cli/tool.h"

std::string checkpoint_name(const std::string& pattern, int cycle) {
  if (pattern.find('%') == std::string::npos) throw cli::UsageError("--save-pattern needs a %d-style field");
  char buffer[4096];
  int n = std::snprintf(buffer, sizeof buffer, pattern.c_str(), cycle);
  if (n < 0 || static_cast<size_t>(n) >= sizeof buffer) throw cli::UsageError("bad --save-pattern");
  return buffer;
}

std::string stopped_message(int signal_number, int cycle, int cycles, const std::vector<std::string>& kept) {
  std::string message = std::string(signal_number == SIGINT ? "interrupted" : "terminated") + " after cycle " +
                        std::to_string(cycle) + " of " + std::to_string(cycles) + "; kept ";
  if (kept.empty()) message += "no files";
  for (std::size_t i = 0; i < kept.size(); ++i) message += (i ? ", " : "") + kept[i];
  return message + "; wrote nothing else";
}


void SessionHooks::checkpoint(int cycle, const nets::Network& net, const nets::NetState& state) {
  kept_.push_back(checkpoint_name(pattern_, cycle));
  cli::write_output(kept_.back(), run_.net_text(net, state));
}

bool SessionHooks::stop_after(int cycle, const nets::Errors& train) {
  // After two seconds, at most five times a second: short runs print nothing.
  const auto now = std::chrono::steady_clock::now();
  if (progress_ && now - started_ > std::chrono::seconds(2) && now - last_shown_ > std::chrono::milliseconds(200)) {
    last_shown_ = now;
    shown_ = true;
    std::fprintf(stderr, "\rcycle %d/%d  SSE %g   ", cycle, cycles_, train.sse);
  }
  return stop.requested();
}

void SessionHooks::clear_progress() const {
  if (shown_) std::fprintf(stderr, "\r%60s\r", "");
}
