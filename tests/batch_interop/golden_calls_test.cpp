// The golden batchman programs (golden/batchman/*/run.bat) made as their
// calls, in their order, with their control flow written out in C++: what
// SnnsCalls prints (with and without progress lines) and every file it
// writes against what SNNS's batchman printed and wrote. The same programs
// through snns-batch are in golden_programs_test.cpp.
#include <gtest/gtest.h>

#include <cfloat>
#include <filesystem>
#include <functional>

#include "formats/number_text.h"
#include "lib/batch/snns_calls.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using batch::Value;

class Collect : public batch::Output {
 public:
  void print(std::string_view line) override { both(line); }
  void progress(std::string_view line) override { out += std::string(line) + "\n"; }
  void warning(std::string_view line) override { err += std::string(line) + "\n"; }
  void both(std::string_view line) {
    out += std::string(line) + "\n";
    quiet += std::string(line) + "\n";
  }
  std::string out, quiet, err;
};

Value s(const char* v) { return Value::string(v); }
Value i(long v) { return Value::integer(v); }
Value r(double v) { return Value::real(v); }
Value b(bool v) { return Value::boolean(v); }
std::string g(double v) { return snns::printf_text("%g", v); }

// One program's run in a copy of its golden folder.
class Program {
 public:
  explicit Program(const std::string& name) : golden_(test_support::shared_path("golden/batchman/" + name)) {
    dir_ = test_support::temp_dir();
    for (const auto& e : fs::directory_iterator(golden_))
      if (e.is_regular_file() && e.path().filename() != "run.bat") fs::copy_file(e.path(), dir_ / e.path().filename());
    previous_ = fs::current_path();
    fs::current_path(dir_);
    // batchman's values before any call (symtab.c: MAXFLOAT).
    vars.sse = vars.mse = vars.ssepu = FLT_MAX;
  }
  ~Program() { fs::current_path(previous_); }

  void operator()(const std::string& call, std::vector<Value> args = {}) { calls.call(call, args, vars, out); }
  void print(const std::string& line) { out.both(line); }

  // stdout with and without -q, stderr (no warnings expected) and every file
  // of expected/ but the captured streams, without timestamps.
  void check() const {
    const std::string expected = golden_ + "/expected/";
    EXPECT_EQ(out.out, test_support::read_file(expected + "stdout.txt"));
    EXPECT_EQ(out.quiet, test_support::read_file(expected + "stdout-q.txt"));
    EXPECT_EQ(out.err, test_support::read_file(expected + "stderr.txt"));
    for (const auto& e : fs::directory_iterator(expected)) {
      const std::string file = e.path().filename().string();
      if (file == "stdout.txt" || file == "stdout-q.txt" || file == "stderr.txt" || file == "exit.txt") continue;
      ASSERT_TRUE(fs::exists(dir_ / file)) << file << " not written";
      EXPECT_EQ(test_support::without_timestamps(test_support::read_file((dir_ / file).string())),
                test_support::without_timestamps(test_support::read_file(e.path().string())))
          << file;
    }
  }

  batch::SnnsCalls calls;
  batch::SystemVariables vars;
  Collect out;

 private:
  std::string golden_;
  fs::path dir_, previous_;
};

TEST(GoldenCalls, Example1) {
  REQUIRE_SHARED();
  Program p("example1");
  p("loadNet", {s("encoder.net")});
  p("loadPattern", {s("encoder.pat")});
  p("setSeed", {i(12)});
  p("setInitFunc", {s("Randomize_Weights"), r(1.0), r(-1.0)});
  p("initNet");
  while (p.vars.sse > 6.9 && p.vars.cycles < 1000) {
    if (p.vars.cycles % 10 == 0) p.print("cycles = " + std::to_string(p.vars.cycles) + " SSE = " + g(p.vars.sse));
    p("trainNet");
  }
  p("saveResult", {s("encoder.res"), i(1), i(p.vars.pat), b(true), b(true), s("create")});
  p("saveNet", {s("encoder.trained.net")});
  p.print("Cycles trained: " + std::to_string(p.vars.cycles));
  p.print("Training stopped at error: " + g(p.vars.sse));
  p.check();
}

TEST(GoldenCalls, Validate) {
  REQUIRE_SHARED();
  Program p("validate");
  p("loadNet", {s("test.net")});
  p("loadPattern", {s("validate.pat")});
  p("loadPattern", {s("training.pat")});
  p("setLearnFunc", {s("BackpropMomentum"), r(0.2), r(0.5), r(0.1), r(0.0)});
  p("setSeed", {i(4)});
  p("setInitFunc", {s("Randomize_Weights"), r(0.5), r(-0.5)});
  p("initNet");
  double last_error = 1e30;
  bool stop = false;
  while (!stop) {
    for (int k = 1; k <= 20; ++k) p("trainNet");
    p("saveNet", {Value::string("test." + std::to_string(p.vars.cycles) + "cycles.net")});
    p("setPattern", {s("validate.pat")});
    p("testNet");
    const double valid_error = p.vars.sse;
    p.print("cycle " + std::to_string(p.vars.cycles) + ": training SSE " + g(p.vars.sse) + ", validation SSE " +
            g(valid_error));
    p("setPattern", {s("training.pat")});
    stop = valid_error > last_error || p.vars.cycles >= 400;
    last_error = valid_error;
  }
  p.print("stopped after " + std::to_string(p.vars.cycles) + " cycles");
  p.check();
}

TEST(GoldenCalls, Paper) {
  REQUIRE_SHARED();
  Program p("paper");
  p("loadNet", {s("paper.net")});
  p("loadPattern", {s("gen.pat")});
  p("loadPattern", {s("learn.pat")});
  p("setLearnFunc", {s("JE_Rprop"), r(0.001), r(0.01), i(5), i(0)});
  p("setUpdateFunc", {s("JE_Order")});
  p("setShuffle", {b(false)});
  p("setSeed", {i(3)});
  p("setInitFunc", {s("JE_Weights"), r(0.0001), r(-0.0001), i(0), i(1), r(0.2)});
  p("initNet");
  double best = 1e30;
  long best_cycle = 0;
  for (int c = 1; c <= 60; ++c) {
    p("trainNet");
    if (c % 10 == 0) {
      const double learn_mse = p.vars.mse;
      p("setPattern", {s("gen.pat")});
      p("testNet");
      p.print(std::to_string(p.vars.cycles) + " " + g(learn_mse) + " " + g(p.vars.mse));
      if (p.vars.mse < best) {
        best = p.vars.mse;
        best_cycle = p.vars.cycles;
        p("saveNet", {s("best.net")});
      }
      p("setPattern", {s("learn.pat")});
    }
  }
  p.print("best generalisation MSE " + g(best) + " at cycle " + std::to_string(best_cycle));
  p("saveResult", {s("learn.res"), i(1), i(10), b(true), b(false), s("create")});
  p("saveResult", {s("learn.res"), i(20), i(25), b(false), b(true), s("append")});
  p.check();
}

TEST(GoldenCalls, RpropShuffle) {
  REQUIRE_SHARED();
  Program p("rprop-shuffle");
  p("loadNet", {s("letters.net")});
  p("loadPattern", {s("letters.pat")});
  p.print("patterns: " + std::to_string(p.vars.pat));
  p("setLearnFunc", {s("Rprop"), r(0.1), r(50.0), r(4.0)});
  p("setUpdateFunc", {s("Topological_Order")});
  p("setShuffle", {b(true)});
  p("setSeed", {i(77)});
  for (int k = 1; k <= 30; ++k) {
    p("trainNet");
    if (k % 5 == 0)
      p.print(std::to_string(k) + " " + g(p.vars.sse) + " " + g(p.vars.mse) + " " + g(p.vars.ssepu));
  }
  p("setLearnFunc", {s("Std_Backpropagation"), r(0.5), r(0.1)});
  for (int k = 1; k <= 20; ++k) p("trainNet");
  p.print("after backprop: " + std::to_string(p.vars.cycles) + " " + g(p.vars.sse));
  p("testNet");
  p.print("tested: " + g(p.vars.sse) + " " + g(p.vars.mse));
  p("saveNet", {s("letters.trained.net")});
  p("saveResult", {s("letters.res"), i(1), i(p.vars.pat), b(true), b(true), s("create")});
  p("delPattern", {s("letters.pat")});
  p.print("done");
  p.check();
}

}  // namespace
