#pragma once
// batchman's command line as a library function: read the program (a file
// or stdin), parse it, run it over a set of calls, report its errors.
#include <fstream>
#include <string>

#include "lib/batch/calls.h"

namespace batch {

struct RunOptions {
  std::string program;      // -f FILE; empty: standard input
  std::string log;          // -l FILE: a copy of everything printed on stdout
  bool parse_only = false;  // -p: check the syntax, run nothing
  bool quiet = false;       // -q: no progress lines ("#  ..."), no warnings, no "Exiting with status"
  bool silent = false;      // -s: no warnings
};

// Where a run's output goes: print() and progress lines to stdout (and the
// log), warnings to stderr; -q and -s as batchman has them. At most 100
// warnings are shown, then one line says the rest are suppressed.
class StreamOutput : public Output {
 public:
  explicit StreamOutput(const RunOptions& options);
  void print(std::string_view line) override;
  void progress(std::string_view line) override;
  void warning(std::string_view line) override;
  // Throws std::runtime_error if the log could not be written.
  void finish();

 private:
  void emit(std::string_view line);

  bool quiet_, silent_;
  std::string log_name_;
  std::ofstream log_;
  int warnings_ = 0;
};

// Runs batchman's command line on `calls`: returns the exit status
// (0; 1 after a syntax or run-time error, whose messages go to stderr;
// exit()'s argument modulo 256). Throws std::runtime_error when the program
// or the log cannot be opened.
int run_batch(const RunOptions& options, Calls& calls);

}  // namespace batch
