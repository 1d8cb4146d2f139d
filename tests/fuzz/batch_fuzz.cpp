// libFuzzer target for the batch language: any bytes as a batch program
// are either refused with SyntaxErrors (1 to kMaxErrors errors, each at a
// line and column inside the text) or parsed; a parsed program runs, over
// calls that accept every name and do nothing, to its end, to a RunError
// at a place inside the text, or to the step budget (loops are bounded
// here only). execute() is disabled: no shell, no files.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "formats/error.h"
#include "lib/batch/interpreter.h"
#include "lib/batch/parser.h"

namespace {

class AcceptAll : public batch::Calls {
 public:
  bool knows(const std::string&) const override { return true; }
  void call(const std::string&, const std::vector<batch::Value>&, batch::SystemVariables&, batch::Output&) override {}
};

class Discard : public batch::Output {
 public:
  void print(std::string_view line) override { bytes += line.size(); }
  void progress(std::string_view line) override { bytes += line.size(); }
  void warning(std::string_view line) override { bytes += line.size(); }
  size_t bytes = 0;
};

// A place must name a line of the program and a column on it (one past
// its end for an error at the line's end); the diagnostic must render.
void check_place(const snns::FileError& e, const batch::Program* program, const std::string& text) {
  size_t lines = 1;
  for (char c : text) lines += c == '\n';
  if (e.line() < 1 || static_cast<size_t>(e.line()) > lines || e.column() < 1) std::abort();
  if (e.source_line().size() + 1 < static_cast<size_t>(e.column())) std::abort();
  if (program && program->lines.size() != lines) std::abort();
  if (snns::diagnostic(e).empty()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  AcceptAll calls;
  batch::Program program;
  try {
    program = batch::parse(text, "fuzz.bat", calls);
  } catch (const batch::SyntaxErrors& e) {
    if (e.errors().empty() || e.errors().size() > batch::SyntaxErrors::kMaxErrors) std::abort();
    for (const snns::FileError& error : e.errors()) check_place(error, nullptr, text);
    return 0;
  }
  Discard out;
  batch::InterpreterOptions options;
  options.max_steps = 20000;
  options.max_string = 1 << 16;
  options.allow_execute = false;
  batch::Interpreter interpreter(calls, out, options);
  try {
    interpreter.run(program);
  } catch (const batch::RunError& e) {
    if (e.status() != 1) std::abort();
    check_place(e, &program, text);
  } catch (const batch::StepBudgetExceeded&) {
  }
  return 0;
}
