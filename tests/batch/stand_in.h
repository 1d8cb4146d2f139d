#pragma once
// A small stand-in for the SNNS calls (tests only): it knows a few call
// names, records each call with its arguments, and moves the system
// variables as trainNet() would; "failNet" throws a CallError. An output
// that keeps every line it is given.
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/batch/calls.h"
#include "lib/batch/interpreter.h"
#include "lib/batch/parser.h"

namespace batch_test {

class StandInCalls : public batch::Calls {
 public:
  bool knows(const std::string& name) const override {
    return name == "loadNet" || name == "trainNet" || name == "setSeed" || name == "failNet" || name == "warnNet";
  }
  void call(const std::string& name, const std::vector<batch::Value>& args, batch::SystemVariables& vars,
            batch::Output& out) override {
    std::string record = name + "(";
    for (size_t i = 0; i < args.size(); ++i) record += (i ? "," : "") + batch::print_text(args[i]);
    calls.push_back(record + ")");
    if (name == "loadNet") out.progress("#  Net " + (args.empty() ? std::string() : args[0].as_string()) + " loaded");
    if (name == "trainNet") {
      ++vars.cycles;
      vars.sse = 10.0 / static_cast<double>(vars.cycles);
    }
    if (name == "failNet") throw batch::CallError("Net failed on purpose", 3);
    if (name == "warnNet") out.warning("Found more arguments than expected; ignored");
  }
  std::vector<std::string> calls;
};

class RecordingOutput : public batch::Output {
 public:
  void print(std::string_view line) override { printed.emplace_back(line); }
  void progress(std::string_view line) override { progressed.emplace_back(line); }
  void warning(std::string_view line) override { warned.emplace_back(line); }
  std::vector<std::string> printed, progressed, warned;
};

// A program's run: what it printed (each line ending in '\n'), its exit
// status, and the run-time error's one-line form when it failed.
struct Outcome {
  std::string printed;
  int status = 0;
  std::string error;  // "" when it ran to its end
  std::vector<std::string> warnings;
  std::vector<std::string> calls;
};

inline Outcome run_program(const std::string& text, long max_steps = 0) {
  StandInCalls calls;
  RecordingOutput out;
  batch::InterpreterOptions options;
  options.max_steps = max_steps;
  Outcome o;
  const batch::Program program = batch::parse(text, "t.bat", calls);
  batch::Interpreter interpreter(calls, out, options);
  try {
    o.status = interpreter.run(program);
  } catch (const batch::RunError& e) {
    o.error = e.what();
    o.status = e.status();
  }
  for (const std::string& line : out.printed) o.printed += line + "\n";
  o.warnings = out.warned;
  o.calls = calls.calls;
  return o;
}

// What print(EXPR) prints, without its newline.
inline std::string printed(const std::string& expr) {
  Outcome o = run_program("print(" + expr + ")");
  if (!o.error.empty()) return "error: " + o.error;
  return o.printed.substr(0, o.printed.size() - 1);
}

// The errors of a program that does not parse, each "line:col: message".
inline std::vector<std::string> syntax_errors(const std::string& text) {
  StandInCalls calls;
  try {
    batch::parse(text, "t.bat", calls);
  } catch (const batch::SyntaxErrors& e) {
    std::vector<std::string> out;
    for (const snns::FileError& f : e.errors())
      out.push_back(std::to_string(f.line()) + ":" + std::to_string(f.column()) + ": " + f.message());
    return out;
  }
  return {};
}

}  // namespace batch_test
