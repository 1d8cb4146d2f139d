// batchman's golden `language` program (../shared/golden/batchman/language):
// it calls nothing of SNNS, so the interpreter runs it over calls that
// know no name; its stdout (with and without -q) must be batchman's byte
// for byte, its exit status and (empty) stderr too.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lib/batch/interpreter.h"
#include "lib/batch/parser.h"
#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::shared_path;

class NoCalls : public batch::Calls {
 public:
  bool knows(const std::string&) const override { return false; }
  void call(const std::string& name, const std::vector<batch::Value>&, batch::SystemVariables&,
            batch::Output&) override {
    ADD_FAILURE() << "call " << name;
  }
};

// stdout as batchman writes it: print() lines, and progress lines unless quiet.
class Capture : public batch::Output {
 public:
  explicit Capture(bool quiet) : quiet_(quiet) {}
  void print(std::string_view line) override { out += std::string(line) + "\n"; }
  void progress(std::string_view line) override {
    if (!quiet_) out += std::string(line) + "\n";
  }
  void warning(std::string_view line) override { err += std::string(line) + "\n"; }
  std::string out, err;

 private:
  bool quiet_;
};

std::string golden(const std::string& file) { return shared_path("golden/batchman/language/" + file); }

void check(bool quiet) {
  REQUIRE_SHARED();
  NoCalls calls;
  const batch::Program program = batch::parse(read_file(golden("run.bat")), "run.bat", calls);
  Capture out(quiet);
  batch::Interpreter interpreter(calls, out);
  const int status = interpreter.run(program);
  EXPECT_EQ(out.out, read_file(golden(quiet ? "expected/stdout-q.txt" : "expected/stdout.txt")));
  EXPECT_EQ(out.err, read_file(golden("expected/stderr.txt")));
  EXPECT_EQ(std::to_string(status) + "\n", read_file(golden("expected/exit.txt")));
}

TEST(BatchmanGoldenLanguage, Stdout) { check(false); }
TEST(BatchmanGoldenLanguage, StdoutQuiet) { check(true); }

}  // namespace
