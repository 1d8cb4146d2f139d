#pragma once
// What the batch interpreter hands to the SNNS calls (loadNet, trainNet,
// saveResult, ...) and what they give back: the calls are one
// implementation of `Calls`, the language knows nothing of nets.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lib/batch/value.h"

namespace batch {

// batchman's system variables, read by programs, set by the calls.
struct SystemVariables {
  double sse = 0, mse = 0, ssepu = 0;  // of the last trainNet()/testNet() (batchman's values before any)
  long cycles = 0;                     // trainNet() calls since loadNet
  long pat = 0;                        // patterns in the current set
  long exit_code = 0;                  // of the last execute()
  long signal = 0;
};

// Where the program's output goes: print() always, progress lines ("#  Net
// ... loaded") unless -q, warnings (stderr) unless -s.
class Output {
 public:
  virtual ~Output() = default;
  virtual void print(std::string_view line) = 0;     // one line, without its newline
  virtual void progress(std::string_view line) = 0;  // one line, without its newline
  virtual void warning(std::string_view line) = 0;   // one line, without its newline
};

// A call refused or failed as batchman refuses it: the message batchman
// prints; the interpreter adds where the call stands and stops the program
// with exit status `status`.
class CallError : public std::runtime_error {
 public:
  explicit CallError(const std::string& message, int status = 1) : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

class Calls {
 public:
  virtual ~Calls() = default;
  // Whether `name` is a call of this set (the parser refuses unknown calls).
  virtual bool knows(const std::string& name) const = 0;
  // Runs the call with its evaluated arguments; throws CallError.
  virtual void call(const std::string& name, const std::vector<Value>& args, SystemVariables& vars,
                    Output& out) = 0;
};

}  // namespace batch
