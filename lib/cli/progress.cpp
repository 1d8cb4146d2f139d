#include "lib/cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace cli {

double TerminalProgress::steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

TerminalProgress::TerminalProgress(int fd, std::string noun, std::size_t total, Clock clock)
    : fd_(fd), noun_(std::move(noun)), total_(total), clock_(std::move(clock)), start_(clock_()),
      active_(::isatty(fd) == 1) {
  update(0);
}

TerminalProgress::~TerminalProgress() { clear(); }

void TerminalProgress::update(std::size_t done) {
  if (!active_) return;
  std::string text = noun_ + " " + std::to_string(done) + "/" + std::to_string(total_);
  if (done > 0 && done < total_) {
    const double left = (clock_() - start_) / static_cast<double>(done) * static_cast<double>(total_ - done);
    text += ", about " + duration_text(left) + " left";
  }
  show(text);
}

void TerminalProgress::clear() {
  if (!active_) return;
  show("");
  active_ = false;
}

void TerminalProgress::show(const std::string& text) {
  // Spaces over the rest of a longer previous line, then back to the end of the text.
  std::string line = "\r" + text;
  if (text.size() < shown_) line += std::string(shown_ - text.size(), ' ') + "\r" + text;
  shown_ = text.size();
  // Best effort: a terminal that cannot take the progress line must not fail the run.
  if (::write(fd_, line.data(), line.size()) < 0) active_ = false;
}

std::string duration_text(double seconds) {
  const long s = std::max(0L, static_cast<long>(std::ceil(seconds)));
  char text[64];
  if (s < 60)
    std::snprintf(text, sizeof text, "%ld s", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  else {
    const long m = (s + 59) / 60;
    std::snprintf(text, sizeof text, "%ld h %02ld min", m / 60, m % 60);
  }
  return text;
}

}  // namespace cli
