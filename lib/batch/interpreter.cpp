#include "lib/batch/interpreter.h"

#include <sys/wait.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <utility>

#include "lib/batch/parser.h"

namespace batch {
namespace {

using Type = Value::Type;

// batchman's integers are C ints: results wrap at 32 bits, as its int
// arithmetic does on every machine it ran on.
long wrap(long long v) { return static_cast<int32_t>(static_cast<uint32_t>(static_cast<unsigned long long>(v))); }

std::string format(const char* spec, double v) {
  char buffer[512];
  const int n = std::snprintf(buffer, sizeof buffer, spec, v);
  if (n >= 0 && static_cast<size_t>(n) < sizeof buffer) return std::string(buffer, static_cast<size_t>(n));
  std::string big(static_cast<size_t>(n) + 1, '\0');  // %f of a huge real
  std::snprintf(big.data(), big.size(), spec, v);
  big.resize(static_cast<size_t>(n));
  return big;
}

// The text a value has when '+' joins it to a string: %d and %f (six
// decimals: "7.250000"), unlike print()'s %g.
std::string join_text(const Value& v) {
  if (v.type() == Type::Int) return std::to_string(v.as_int());
  if (v.type() == Type::Float) return format("%f", v.as_float());
  return v.as_string();
}

bool numeric(const Value& v) { return v.is_number(); }

const char* op_name(BinaryOp op) {
  switch (op) {
    case BinaryOp::Add: return "'+'";
    case BinaryOp::Sub: return "'-'";
    case BinaryOp::Mul: return "'*'";
    case BinaryOp::Div: return "'/'";
    case BinaryOp::IntDiv: return "'div'";
    case BinaryOp::Mod: return "'mod'";
    case BinaryOp::Pow: return "'**' resp. '^'";
    case BinaryOp::Less: return "'<'";
    case BinaryOp::Greater: return "'>'";
    case BinaryOp::LessEq: return "'<='";
    case BinaryOp::GreaterEq: return "'>='";
    case BinaryOp::Eq: return "'=='";
    case BinaryOp::NotEq: return "'!=' resp. '<>'";
    case BinaryOp::And: return "'and'";
    case BinaryOp::Or: return "'or'";
  }
  return "";
}

// Warnings of a call carry the call's place.
class PlacedOutput : public Output {
 public:
  PlacedOutput(Output& out, std::string place) : out_(out), place_(std::move(place)) {}
  void print(std::string_view line) override { out_.print(line); }
  void progress(std::string_view line) override { out_.progress(line); }
  void warning(std::string_view line) override { out_.warning(place_ + ": warning: " + std::string(line)); }

 private:
  Output& out_;
  std::string place_;
};

// A word of a shell command's output as execute() types it (batchman's
// scan2.l): an integer, a real, TRUE or FALSE, else a string.
Value typed_word(const std::string& w) {
  size_t i = (w[0] == '+' || w[0] == '-') ? 1 : 0;
  size_t digits = 0;
  while (i + digits < w.size() && std::isdigit(static_cast<unsigned char>(w[i + digits]))) ++digits;
  if (digits > 0 && i + digits == w.size()) {
    const long long v = std::strtoll(w.c_str(), nullptr, 10);
    if (v >= INT32_MIN && v <= INT32_MAX) return Value::integer(static_cast<long>(v));
    return Value::real(std::strtod(w.c_str(), nullptr));
  }
  // [+-]?[0-9]*"."?[0-9]+([eE][+-]?[0-9]+)? over the whole word
  size_t p = i + digits;
  bool ok = true;
  if (p < w.size() && w[p] == '.') {
    ++p;
    const size_t start = p;
    while (p < w.size() && std::isdigit(static_cast<unsigned char>(w[p]))) ++p;
    ok = p > start;
  } else ok = digits > 0;
  if (ok && p < w.size() && (w[p] == 'e' || w[p] == 'E')) {
    ++p;
    if (p < w.size() && (w[p] == '+' || w[p] == '-')) ++p;
    const size_t start = p;
    while (p < w.size() && std::isdigit(static_cast<unsigned char>(w[p]))) ++p;
    ok = p > start;
  }
  if (ok && p == w.size()) return Value::real(std::strtod(w.c_str(), nullptr));
  if (w == "TRUE") return Value::boolean(true);
  if (w == "FALSE") return Value::boolean(false);
  return Value::string(w);
}

}  // namespace

std::string print_text(const Value& value) {
  switch (value.type()) {
    case Type::Int: return std::to_string(value.as_int());
    case Type::Float: return format("%g", value.as_float());
    case Type::Bool: return value.as_bool() ? "TRUE" : "FALSE";
    case Type::String: return value.as_string();
    case Type::Undefined: return "<undef>";
  }
  return "";
}

RunError::RunError(const Program& program, Position pos, const std::string& message, int status)
    : snns::FileError(program.file, pos.line, message, {}, pos.column,
                      pos.line >= 1 && pos.line <= static_cast<int>(program.lines.size()) ? program.lines[pos.line - 1]
                                                                                          : std::string()),
      status_(status) {}

Interpreter::Interpreter(Calls& calls, Output& out, InterpreterOptions options)
    : calls_(calls), out_(out), options_(std::move(options)) {
  // Before any training batchman's errors are the largest float.
  system_.sse = system_.mse = system_.ssepu = FLT_MAX;
}

Value Interpreter::variable(const std::string& name) const {
  if (program_)
    for (size_t i = 0; i < program_->variables.size(); ++i)
      if (program_->variables[i] == name && i < variables_.size()) return variables_[i];
  return Value();
}

int Interpreter::run(const Program& program) {
  program_ = &program;
  variables_.assign(program.variables.size(), Value());
  steps_ = 0;
  exit_status_ = 0;
  exit_requested_ = false;
  block(program.body);  // Stop, or a break outside any loop, ends the program
  return exit_status_;
}

void Interpreter::fail(Position pos, const std::string& message, int status) const {
  throw RunError(*program_, pos, message, status);
}

void Interpreter::refuse(BinaryOp op, Position pos) const {
  fail(pos, std::string("Invalid operand type(s) for ") + op_name(op));
}

void Interpreter::step() {
  if (options_.max_steps > 0 && ++steps_ > options_.max_steps) throw StepBudgetExceeded();
}

Interpreter::Flow Interpreter::block(const Block& body) {
  for (const StmtPtr& s : body) {
    const Flow flow = statement(*s);
    if (flow != Flow::Next) return flow;
  }
  return Flow::Next;
}

void Interpreter::assign(int slot, Position pos, Value value) {
  if (slot < 0) fail(pos, "Assignment to constant or built-in variable");
  if (value.type() == Type::Undefined) fail(pos, "Right side of assignment is undefined");
  variables_[static_cast<size_t>(slot)] = std::move(value);
}

Interpreter::Flow Interpreter::statement(const Stmt& s) {
  step();
  if (options_.pending_signal)
    if (const int signal = options_.pending_signal()) system_.signal = signal;
  switch (s.kind) {
    case Stmt::Kind::Call:
      call(s);
      return exit_requested_ ? Flow::Stop : Flow::Next;
    case Stmt::Kind::Assign:
      assign(s.slot, s.target_pos, evaluate(*s.value));
      return Flow::Next;
    case Stmt::Kind::For: {
      assign(s.slot, s.target_pos, evaluate(*s.value));
      const Value limit = evaluate(*s.limit);  // once, after the start is assigned
      Value& counter = variables_[static_cast<size_t>(s.slot)];
      for (;;) {
        step();
        if (!binary(BinaryOp::LessEq, counter, limit, s.pos).as_bool()) return Flow::Next;
        const Flow flow = block(s.body);
        if (flow == Flow::Break) return Flow::Next;  // the counter keeps its value
        if (flow == Flow::Stop) return flow;
        counter = binary(BinaryOp::Add, counter, Value::integer(1), s.pos);
      }
    }
    case Stmt::Kind::While:
      for (;;) {
        step();
        if (!condition(*s.condition)) return Flow::Next;
        const Flow flow = block(s.body);
        if (flow == Flow::Break) return Flow::Next;
        if (flow == Flow::Stop) return flow;
      }
    case Stmt::Kind::Repeat:
      for (;;) {
        step();
        const Flow flow = block(s.body);
        if (flow == Flow::Break) return Flow::Next;
        if (flow == Flow::Stop) return flow;
        if (condition(*s.condition)) return Flow::Next;
      }
    case Stmt::Kind::If:
      return block(condition(*s.condition) ? s.body : s.else_body);
    case Stmt::Kind::Break:
      // Outside any loop batchman jumps to the program's end.
      return s.in_loop ? Flow::Break : Flow::Stop;
    case Stmt::Kind::Continue:
      if (s.in_loop) return Flow::Continue;
      warn(s.pos, "Continue found outside of a block; ignored");
      return Flow::Next;
  }
  return Flow::Next;
}

bool Interpreter::condition(const Expr& e) {
  const Value v = evaluate(e);
  if (v.type() != Type::Bool) fail(e.pos, "Boolean type expression expected");
  return v.as_bool();
}

Value Interpreter::evaluate(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Constant: return e.constant;
    case Expr::Kind::Variable: return variables_[static_cast<size_t>(e.slot)];
    case Expr::Kind::System:
      switch (e.system) {
        case SystemVar::Sse: return Value::real(system_.sse);
        case SystemVar::Mse: return Value::real(system_.mse);
        case SystemVar::Ssepu: return Value::real(system_.ssepu);
        case SystemVar::Cycles: return Value::integer(system_.cycles);
        case SystemVar::Pat: return Value::integer(system_.pat);
        case SystemVar::ExitCode: return Value::integer(system_.exit_code);
        case SystemVar::Signal: return Value::integer(system_.signal);
      }
      break;
    case Expr::Kind::Function:
      fail(e.pos, "'" + e.name + "' is a function, not a value");
    case Expr::Kind::Unary: return unary(e.unary, evaluate(*e.left), e.pos);
    case Expr::Kind::Binary: {
      // Both sides, left first, always (batchman has no short circuit).
      const Value left = evaluate(*e.left);
      return binary(e.binary, left, evaluate(*e.right), e.pos);
    }
  }
  return Value();
}

Value Interpreter::unary(UnaryOp op, const Value& v, Position pos) {
  switch (op) {
    case UnaryOp::Negate:
      // batchman subtracts from the integer 0: -x of a real 0 is +0.
      return binary(BinaryOp::Sub, Value::integer(0), v, pos);
    case UnaryOp::Not:
      if (v.type() != Type::Bool) fail(pos, "Invalid operand type for 'not'");
      return Value::boolean(!v.as_bool());
    case UnaryOp::Sqrt:
      if (!numeric(v)) fail(pos, "Invalid operand type for 'sqrt'");
      if (v.as_float() < 0) fail(pos, "Argument for 'sqrt' has negative value");
      return Value::real(std::sqrt(v.as_float()));
    case UnaryOp::Ln:
      if (!numeric(v)) fail(pos, "Invalid operand type for 'ln'");
      if (v.as_float() <= 0) fail(pos, "Argument for 'ln' is zero or negative");
      return Value::real(std::log(v.as_float()));
    case UnaryOp::Log:
      if (!numeric(v)) fail(pos, "Invalid operand type for 'log'");
      if (v.as_float() <= 0) fail(pos, "Argument for 'log' is zero or negative");
      return Value::real(std::log10(v.as_float()));
  }
  return Value();
}

Value Interpreter::binary(BinaryOp op, const Value& a, const Value& b, Position pos) {
  const bool ints = a.type() == Type::Int && b.type() == Type::Int;
  const bool numbers = numeric(a) && numeric(b);
  const bool bools = a.type() == Type::Bool && b.type() == Type::Bool;
  switch (op) {
    case BinaryOp::Add:
      if (ints) return Value::integer(wrap(static_cast<long long>(a.as_int()) + b.as_int()));
      if (numbers) return Value::real(a.as_float() + b.as_float());
      if ((numeric(a) || a.type() == Type::String) && (numeric(b) || b.type() == Type::String)) {
        std::string joined = join_text(a) + join_text(b);
        if (options_.max_string > 0 && joined.size() > options_.max_string) throw StepBudgetExceeded();
        return Value::string(std::move(joined));
      }
      refuse(op, pos);
    case BinaryOp::Sub:
    case BinaryOp::Mul:
      if (!numbers) refuse(op, pos);
      if (ints)
        return Value::integer(wrap(op == BinaryOp::Sub ? static_cast<long long>(a.as_int()) - b.as_int()
                                                       : static_cast<long long>(a.as_int()) * b.as_int()));
      return Value::real(op == BinaryOp::Sub ? a.as_float() - b.as_float() : a.as_float() * b.as_float());
    case BinaryOp::Div:
      // Always a real: 9 / 3 is the real 3 (printed "3" by %g).
      if (!numbers) refuse(op, pos);
      if (b.as_float() == 0.0) fail(pos, "Division by zero attempted within '/'");
      return Value::real(a.as_float() / b.as_float());
    case BinaryOp::IntDiv:
    case BinaryOp::Mod: {
      if (!ints) refuse(op, pos);
      if (b.as_int() == 0)
        fail(pos, std::string("Division by zero attempted within ") + (op == BinaryOp::Mod ? "'mod'" : "'div'"));
      // C's truncating division (-7 mod 3 is -1); INT_MIN div -1 wraps
      // instead of trapping.
      const long long x = a.as_int(), y = b.as_int();
      return Value::integer(wrap(op == BinaryOp::Mod ? x % y : x / y));
    }
    case BinaryOp::Pow:
      // Always a real: 2 ^ 30 prints as 1.07374e+09.
      if (!numbers) refuse(op, pos);
      if (a.as_float() < 0 && b.type() == Type::Float)
        fail(pos, "Arg 2 of '**' resp. '^' must be of integral type if arg 1 is negative");
      return Value::real(std::pow(a.as_float(), b.as_float()));
    case BinaryOp::Less:
    case BinaryOp::Greater:
    case BinaryOp::LessEq:
    case BinaryOp::GreaterEq: {
      // Booleans (FALSE < TRUE) or numbers, integers compared as reals.
      double x, y;
      if (bools) {
        x = a.as_bool();
        y = b.as_bool();
      } else if (numbers) {
        x = a.as_float();
        y = b.as_float();
      } else refuse(op, pos);
      switch (op) {
        case BinaryOp::Less: return Value::boolean(x < y);
        case BinaryOp::Greater: return Value::boolean(x > y);
        case BinaryOp::LessEq: return Value::boolean(x <= y);
        default: return Value::boolean(x >= y);
      }
    }
    case BinaryOp::Eq:
    case BinaryOp::NotEq: {
      // Only operands of one type: 3 == 3.0 is refused; strings compare
      // with '==' but not with '<>' (batchman's not_eq has no string case).
      bool same;
      if (bools) same = a.as_bool() == b.as_bool();
      else if (ints) same = a.as_int() == b.as_int();
      else if (a.type() == Type::Float && b.type() == Type::Float) same = a.as_float() == b.as_float();
      else if (op == BinaryOp::Eq && a.type() == Type::String && b.type() == Type::String)
        same = a.as_string() == b.as_string();
      else refuse(op, pos);
      return Value::boolean(op == BinaryOp::Eq ? same : !same);
    }
    case BinaryOp::And:
    case BinaryOp::Or:
      if (!bools) refuse(op, pos);
      return Value::boolean(op == BinaryOp::And ? a.as_bool() && b.as_bool() : a.as_bool() || b.as_bool());
  }
  return Value();
}

void Interpreter::call(const Stmt& s) {
  std::vector<Value> args;
  args.reserve(s.args.size());
  for (const ExprPtr& a : s.args) args.push_back(evaluate(*a));
  if (s.name == "print") {
    std::string line;
    for (const Value& v : args) line += print_text(v);
    out_.print(line);
  } else if (s.name == "execute") {
    execute(s, args);
  } else if (s.name == "exit") {
    long status = 0;
    if (!args.empty()) {
      if (args[0].type() != Type::Int) fail(s.pos, "Integer value argument expected");
      status = args[0].as_int();
      if (status > 127 || status < -128) warn(s.pos, "Exit status out of range");
      if (args.size() > 1) warn(s.pos, "Found more arguments than expected; ignored");
    }
    out_.progress("Exiting with status " + std::to_string(status));
    exit_status_ = static_cast<int>(status);
    exit_requested_ = true;
  } else {
    PlacedOutput placed(out_, program_->file + ":" + std::to_string(s.pos.line) + ":" + std::to_string(s.pos.column));
    try {
      calls_.call(s.name, args, system_, placed);
    } catch (const CallError& e) {
      fail(s.pos, e.what(), e.status());
    }
  }
}

void Interpreter::warn(Position pos, const std::string& message) {
  out_.warning(program_->file + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) +
               ": warning: " + message);
}

// execute(command, var1, var2, ...): runs the command through /bin/sh,
// reads its standard output as words, and assigns them, typed, to the
// variables in order; EXIT_CODE becomes the command's exit status.
void Interpreter::execute(const Stmt& s, const std::vector<Value>& args) {
  if (args.empty()) fail(s.pos, "Shell command line string missing");
  if (args[0].type() != Type::String) fail(s.args[0]->pos, "String argument expected");
  if (!options_.allow_execute) fail(s.pos, "execute() is disabled here");
  // What the program printed comes before anything the command writes.
  std::cout.flush();
  std::fflush(nullptr);
  FILE* pipe = popen(args[0].as_string().c_str(), "r");
  if (!pipe) fail(s.pos, "Execution of shell command failed");
  std::string output;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = pclose(pipe);
  size_t next = 1;  // the argument receiving the next word
  for (size_t p = 0; p < output.size() && next < args.size();) {
    while (p < output.size() && (output[p] == ' ' || output[p] == '\t' || output[p] == '\n')) ++p;
    const size_t begin = p;
    while (p < output.size() && output[p] != ' ' && output[p] != '\t' && output[p] != '\n') ++p;
    if (p == begin) break;
    const Expr& target = *s.args[next];
    if (target.kind != Expr::Kind::Variable) fail(target.pos, "Constants are not allowed as parameters here");
    variables_[static_cast<size_t>(target.slot)] = typed_word(output.substr(begin, p - begin));
    ++next;
  }
  system_.exit_code = status == -1 ? 127 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace batch
