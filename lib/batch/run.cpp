#include "lib/batch/run.h"

#include <unistd.h>

#include <cstring>
#include <iostream>
#include <stdexcept>

#include "formats/error.h"
#include "lib/batch/interpreter.h"
#include "lib/batch/parser.h"
#include "lib/cli/interrupt.h"
#include "lib/cli/io.h"

namespace batch {
namespace {

constexpr int kMaxWarnings = 100;

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

}  // namespace

StreamOutput::StreamOutput(const RunOptions& options)
    : quiet_(options.quiet), silent_(options.silent), log_name_(options.log) {
  if (!log_name_.empty()) {
    // Written as the program runs (a log, not a result): what ran before an
    // error stays in it.
    log_.open(log_name_, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!log_) throw std::runtime_error(log_name_ + ": cannot open: " + std::strerror(errno));
  }
}

void StreamOutput::emit(std::string_view line) {
  std::cout << line << '\n';
  if (log_.is_open()) log_ << line << '\n';
}

void StreamOutput::print(std::string_view line) { emit(line); }

void StreamOutput::progress(std::string_view line) {
  if (!quiet_) emit(line);
}

void StreamOutput::warning(std::string_view line) {
  if (quiet_ || silent_) return;
  if (warnings_ < kMaxWarnings) std::cerr << line << '\n';
  else if (warnings_ == kMaxWarnings) std::cerr << "further warnings suppressed\n";
  ++warnings_;
}

void StreamOutput::finish() {
  if (!log_.is_open()) return;
  log_.close();
  if (!log_) throw std::runtime_error(log_name_ + ": write failed");
}

int run_batch(const RunOptions& options, Calls& calls) {
  const bool from_stdin = options.program.empty() || options.program == "-";
  if (from_stdin && isatty(STDIN_FILENO))
    std::cerr << "reading the program from standard input: end it with Ctrl-D\n";
  const cli::InputText input = cli::read_input(from_stdin ? "-" : options.program);
  StreamOutput out(options);
  int status = 0;
  try {
    const Program program = parse(input.text, input.name, calls);
    if (!options.parse_only) {
      // The first SIGINT or SIGTERM only sets SIGNAL, as in batchman; a
      // second one ends the program.
      cli::StopOnInterrupt stop;
      bool told = false;
      InterpreterOptions run_options;
      run_options.pending_signal = [&]() {
        if (told || !stop.requested()) return 0;
        told = true;
        std::cerr << "\n" << signal_name(stop.signal_number()) << " caught: SIGNAL is now " << stop.signal_number()
                  << "; a second one ends the program\n";
        return stop.signal_number();
      };
      Interpreter interpreter(calls, out, run_options);
      status = interpreter.run(program) & 0xff;
    }
  } catch (const SyntaxErrors& e) {
    for (const snns::FileError& error : e.errors()) std::cerr << snns::diagnostic(error);
    status = 1;
  } catch (const RunError& e) {
    std::cout.flush();  // what ran before the error, then the error
    std::cerr << snns::diagnostic(e);
    status = e.status();
  }
  out.finish();
  return status;
}

}  // namespace batch
