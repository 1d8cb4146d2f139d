#pragma once
// Progress of a long run on a terminal: "walks 3/20, about 1 min 5 s left",
// one line on a file descriptor, rewritten in place (\r) and cleared at the
// end. Silent when the descriptor is not a terminal, so pipes, logs and
// tests see exactly what they saw without it.
#include <cstddef>
#include <functional>
#include <string>

namespace cli {

class TerminalProgress {
 public:
  using Clock = std::function<double()>;  // monotonic seconds

  // Shows "NOUN 0/TOTAL" at once when `fd` is a terminal.
  TerminalProgress(int fd, std::string noun, std::size_t total, Clock clock = steady_seconds);
  ~TerminalProgress();  // clears the line
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  // `done` of the total are finished: shows the count and, from the first
  // one on, the time left at the rate so far.
  void update(std::size_t done);
  // Blanks the line and puts the cursor back at its start (once).
  void clear();

  bool active() const { return active_; }
  static double steady_seconds();

 private:
  void show(const std::string& text);

  int fd_;
  std::string noun_;
  std::size_t total_;
  Clock clock_;
  double start_;
  bool active_;
  std::size_t shown_ = 0;  // length of the line on screen
};

// "12 s", "3 min 05 s", "2 h 07 min": a time left, rounded up to the unit shown.
std::string duration_text(double seconds);

}  // namespace cli
