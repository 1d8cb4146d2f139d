// samples/paper.bat gives the numbers of samples/paper.sh's training step
// (elman-train with the same seed and parameters) on small data cut from
// golden/batchman/paper: every tested cycle's training and test SSE, the
// best cycle, and the checkpoints byte for byte. Run through snns-batch,
// and made call by call through SnnsCalls.
#include <gtest/gtest.h>

#include <cfloat>
#include <filesystem>
#include <sstream>

#include "formats/number_text.h"
#include "formats/pattern_file.h"
#include "lib/batch/snns_calls.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using batch::Value;

constexpr int kCycles = 1000;

// paper.net and the first 60 patterns of learn.pat and gen.pat.
std::string small_data() {
  const std::string dir = test_support::temp_dir();
  const std::string golden = test_support::shared_path("golden/batchman/paper/");
  fs::copy_file(golden + "paper.net", dir + "/paper.net");
  for (const char* name : {"learn.pat", "gen.pat"}) {
    snns::PatternSet set = snns::read_pattern_file(test_support::read_file(golden + name), name);
    set.patterns.resize(60);
    test_support::write_file(dir + "/" + name, snns::write_pattern_file(set, "Mon Jan  1 00:00:00 2001"));
  }
  return dir;
}

// What paper.bat prints, from elman-train's log of the same run.
std::string expected_output(const std::string& dir) {
  const std::string train = test_support::tool_path("elman-train");
  const test_support::RunResult r = test_support::run(
      "cd " + dir + " && " + train +
      " --net paper.net --patterns learn.pat --test gen.pat --test-interval 10 --keep best"
      " --learn-func JE_Rprop --learn-params 0.001 0.01 5 0 --init-func JE_Weights"
      " --init-params 0.0001 -0.0001 0 1 0.2 --seed 1 --cycles " + std::to_string(kCycles) +
      " --save-every 100 --save-pattern train_ckpt_%d.net -o train_best.net --log log.tsv --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream log(test_support::read_file(dir + "/log.tsv"));
  std::string line, out;
  std::getline(log, line);  // header
  double best = 1e30;
  int best_cycle = 0;
  while (std::getline(log, line)) {
    std::istringstream row(line);
    int cycle;
    double sse, mse, ssepu, test_sse, test_mse;
    row >> cycle >> sse >> mse >> ssepu;
    if (!(row >> test_sse >> test_mse)) continue;  // untested cycle
    out += std::to_string(cycle) + " " + snns::printf_text("%g", sse) + " " + snns::printf_text("%g", test_sse) + " " +
           snns::printf_text("%g", test_mse) + "\n";
    if (test_sse < best) best = test_sse, best_cycle = cycle;
  }
  return out + "best test SSE " + snns::printf_text("%g", best) + " at cycle " + std::to_string(best_cycle) + "\n";
}

void expect_same_checkpoints(const std::string& dir) {
  for (int c = 100; c <= kCycles; c += 100) {
    const std::string ours = dir + "/ckpt_" + std::to_string(c) + ".net";
    const std::string theirs = dir + "/train_ckpt_" + std::to_string(c) + ".net";
    ASSERT_TRUE(fs::exists(ours)) << ours;
    EXPECT_EQ(test_support::without_timestamps(test_support::read_file(ours)),
              test_support::without_timestamps(test_support::read_file(theirs)))
        << "checkpoint " << c;
  }
}

TEST(PaperBat, ThroughSnnsBatchGivesElmanTrainsNumbers) {
  REQUIRE_SHARED();
  const std::string tool = test_support::tool_path("snns-batch");
  if (!fs::exists(tool)) GTEST_SKIP() << tool << " is not built (the interpreter lives on branch blang)";
  const std::string dir = small_data();
  const test_support::RunResult r =
      test_support::run("cd " + dir + " && " + tool + " -q -f " + SOURCE_DIR + "/samples/paper.bat");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, expected_output(dir));
  expect_same_checkpoints(dir);
}

class Quiet : public batch::Output {
 public:
  void print(std::string_view line) override { text += std::string(line) + "\n"; }
  void progress(std::string_view) override {}
  void warning(std::string_view line) override { ADD_FAILURE() << line; }
  std::string text;
};

// The program's calls in its order, as the interpreter makes them.
TEST(PaperBat, CallByCallGivesElmanTrainsNumbers) {
  REQUIRE_SHARED();
  const std::string dir = small_data();
  const fs::path previous = fs::current_path();
  fs::current_path(dir);
  batch::SnnsCalls calls;
  batch::SystemVariables vars;
  vars.sse = vars.mse = vars.ssepu = FLT_MAX;
  Quiet out;
  auto call = [&](const std::string& name, std::vector<Value> args = {}) { calls.call(name, args, vars, out); };
  auto g = [](double v) { return snns::printf_text("%g", v); };
  call("loadNet", {Value::string("paper.net")});
  call("loadPattern", {Value::string("gen.pat")});
  call("loadPattern", {Value::string("learn.pat")});
  call("setLearnFunc", {Value::string("JE_Rprop"), Value::real(0.001), Value::real(0.01), Value::integer(5),
                        Value::integer(0)});
  call("setSeed", {Value::integer(1)});
  call("setInitFunc", {Value::string("JE_Weights"), Value::real(0.0001), Value::real(-0.0001), Value::integer(0),
                       Value::integer(1), Value::real(0.2)});
  call("initNet");
  double best = 1e30;
  long best_cycle = 0;
  for (int c = 1; c <= kCycles; ++c) {
    call("trainNet");
    if (c % 100 == 0) call("saveNet", {Value::string("ckpt_" + std::to_string(c) + ".net")});
    if (c % 10 == 0) {
      const double train_sse = vars.sse;
      call("setPattern", {Value::string("gen.pat")});
      call("testNet");
      out.print(std::to_string(vars.cycles) + " " + g(train_sse) + " " + g(vars.sse) + " " + g(vars.mse));
      if (vars.sse < best) {
        best = vars.sse;
        best_cycle = vars.cycles;
        call("saveNet", {Value::string("best.net")});
      }
      call("setPattern", {Value::string("learn.pat")});
    }
  }
  out.print("best test SSE " + g(best) + " at cycle " + std::to_string(best_cycle));
  fs::current_path(previous);
  EXPECT_EQ(out.text, expected_output(dir));
  expect_same_checkpoints(dir);
}

}  // namespace
