#pragma once
// Runs a parsed batch program as batchman runs it: its types and
// conversions (icopjmp.c), its printing, its loops, print(), execute(),
// exit(); every other call goes to a `Calls`.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/error.h"
#include "lib/batch/ast.h"
#include "lib/batch/calls.h"

namespace batch {

// A run-time error: batchman's message, where it happened, and the exit
// status (1, or a CallError's).
class RunError : public snns::FileError {
 public:
  RunError(const Program& program, Position pos, const std::string& message, int status = 1);
  int status() const { return status_; }

 private:
  int status_;
};

// The fuzz target's bound on a run (InterpreterOptions::max_steps, max_string).
class StepBudgetExceeded : public std::runtime_error {
 public:
  StepBudgetExceeded() : std::runtime_error("step budget exceeded") {}
};

struct InterpreterOptions {
  // Statements and loop tests a run may take; 0 is no bound (every normal
  // run: batchman's loops run as long as the program says).
  long max_steps = 0;
  // The longest string '+' may build (0: no bound); a longer one throws
  // StepBudgetExceeded. The fuzz target's: `s := s + s` in a loop doubles.
  size_t max_string = 0;
  // execute() runs its command through /bin/sh; without this it is an error.
  bool allow_execute = true;
  // Polled before each statement: a signal's number once it came, else 0.
  // Its value becomes SIGNAL (batchman: the first SIGINT, SIGTERM, ... only
  // sets SIGNAL, so a program can save its net and stop).
  std::function<int()> pending_signal;
};

// print()'s forms: an integer as %d, a real as %g, TRUE/FALSE, a string
// as it is, an undefined value as <undef>.
std::string print_text(const Value& value);

class Interpreter {
 public:
  Interpreter(Calls& calls, Output& out, InterpreterOptions options = {});

  // Runs `program` to its end, a break outside any loop, or exit(); returns
  // the exit status (0, or exit()'s argument, which may lie outside
  // 0..255). Throws RunError.
  int run(const Program& program);

  const SystemVariables& system() const { return system_; }
  // A variable's value after a run (undefined if it never was assigned).
  Value variable(const std::string& name) const;

 private:
  enum class Flow { Next, Break, Continue, Stop };

  Flow block(const Block& body);
  Flow statement(const Stmt& s);
  void call(const Stmt& s);
  void execute(const Stmt& s, const std::vector<Value>& args);
  Value evaluate(const Expr& e);
  Value unary(UnaryOp op, const Value& v, Position pos);
  Value binary(BinaryOp op, const Value& a, const Value& b, Position pos);
  bool condition(const Expr& e);
  void warn(Position pos, const std::string& message);
  void assign(int slot, Position pos, Value value);
  void step();
  [[noreturn]] void refuse(BinaryOp op, Position pos) const;
  [[noreturn]] void fail(Position pos, const std::string& message, int status = 1) const;

  Calls& calls_;
  Output& out_;
  InterpreterOptions options_;
  SystemVariables system_;
  const Program* program_ = nullptr;
  std::vector<Value> variables_;
  long steps_ = 0;
  int exit_status_ = 0;
  bool exit_requested_ = false;
};

}  // namespace batch
