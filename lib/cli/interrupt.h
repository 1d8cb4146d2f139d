#pragma once
// SIGINT, SIGTERM and SIGPIPE as the tools treat them.
//
// By default an interrupt ends the tool at once, as it would without a
// handler, but first removes the temporary files of outputs being written, so
// that no "NAME.tmpXXXXXX" is left behind (the targets themselves are only
// ever renamed into place whole). A long loop that can stop cleanly between
// two steps (a training cycle) opens a StopOnInterrupt scope: the first
// interrupt then only asks it to stop; a second one ends the tool as usual.
// SIGPIPE keeps its default: a reader that closes the pipe (`| head`) ends
// the tool quietly.
#include <csignal>
#include <stdexcept>
#include <string>

namespace cli {

// Installs the handlers; run_tool calls it before a tool's body.
void install_interrupt_handlers();

// While a TempFileGuard lives, an interrupt unlinks `path` before the tool
// dies. At most a few guards live at once (one per output being written).
class TempFileGuard {
 public:
  explicit TempFileGuard(const std::string& path);
  ~TempFileGuard();
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

 private:
  int slot_;
};

// While it lives, the first SIGINT/SIGTERM is recorded instead of ending the
// tool; the loop polls requested() between its steps.
class StopOnInterrupt {
 public:
  StopOnInterrupt();
  ~StopOnInterrupt();
  StopOnInterrupt(const StopOnInterrupt&) = delete;
  StopOnInterrupt& operator=(const StopOnInterrupt&) = delete;

  bool requested() const;
  int signal_number() const;  // 0 while none came
};

// Thrown by a tool that stopped on request; run_tool prints the message as
// "NAME: message", then ends the tool by the signal, as the shell expects of
// an interrupted command.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal_number, const std::string& message)
      : std::runtime_error(message), signal_number_(signal_number) {}
  int signal_number() const { return signal_number_; }

 private:
  int signal_number_;
};

// Ends the process by `signal_number` with its default action.
[[noreturn]] void die_by_signal(int signal_number);

}  // namespace cli
