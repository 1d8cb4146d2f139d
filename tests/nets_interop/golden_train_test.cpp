// Every case in shared/golden/train (Elman/Jordan) and golden/train-ff
// (feed-forward), run through the tools with the case's settings, against
// what SNNS 4.3 wrote.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::run;
using test_support::shared_path;
using test_support::tool_path;
using test_support::without_timestamps;

std::string spaces(std::string list) {
  for (char& c : list)
    if (c == ',') c = ' ';
  return list;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, '\t')) out.push_back(f);
  if (!line.empty() && line.back() == '\t') out.push_back("");
  return out;
}

std::string g(const std::string& text) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", std::stod(text));
  return buffer;
}

// Runs the case in `dir` as its run.bat does (tool: elman-train for the
// Elman cases, which must keep working under that name, snns-train for the
// others) and compares every printed error, saved net and result file.
void check_training_case(const std::string& dir, const std::string& tool) {
  auto kv = test_support::read_case(dir);
  const std::string out = test_support::temp_dir();
  std::string cmd = tool_path(tool) + " --quiet --net " + dir + "/start.net --patterns " + dir + "/" +
                    kv["train"] + " --learn-func " + kv["learn_func"] + " --learn-params " + spaces(kv["learn_params"]) +
                    " --cycles " + kv["cycles"] + " --save-every 1 --save-pattern " + out + "/trained_%d.net --log " +
                    out + "/log.tsv --res " + out + "/train.res -o " + out + "/final.net";
  const bool has_test = kv.count("test") != 0;
  if (has_test)
    cmd += " --test " + dir + "/" + kv["test"] + " --test-interval " + kv["cycles"] + " --test-res " + out + "/test.res";
  if (kv.count("init_func"))
    cmd += " --init-func " + kv["init_func"] + " --init-params " + spaces(kv["init_params"]) + " --init-net " + out +
           "/init.net";
  if (kv["shuffle"] == "on") cmd += " --shuffle";
  if (kv.count("seed")) cmd += " --seed " + kv["seed"];
  if (kv.count("update_func") && kv["update_func"] != "JE_Order") cmd += " --update-func " + kv["update_func"];
  auto result = run(cmd);
  ASSERT_EQ(result.exit_code, 0) << result.err;

  // errors.tsv: every cycle, and the test row, as %g strings.
  auto golden = lines(read_file(dir + "/errors.tsv"));
  auto ours = lines(read_file(out + "/log.tsv"));
  const int cycles = std::stoi(kv["cycles"]);
  ASSERT_EQ(static_cast<int>(ours.size()), cycles + 1);
  for (int c = 1; c <= cycles; ++c) {
    auto gf = fields(golden[c]), of = fields(ours[c]);
    ASSERT_GE(of.size(), 4u);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(k == 0 ? of[0] : g(of[k]), gf[k]) << "cycle " << c << " column " << k;
  }
  if (has_test) {
    auto gf = fields(golden.back()), of = fields(ours.back());
    ASSERT_EQ(gf[0], "test");
    ASSERT_EQ(of.size(), 7u);
    for (int k = 1; k < 4; ++k) EXPECT_EQ(g(of[k + 3]), gf[k]) << "test column " << k;
  }
  // Saved nets, the initialised net, result files (all but the timestamp line).
  std::istringstream saved(kv["saved_at"]);
  for (std::string n; saved >> n;)
    EXPECT_EQ(without_timestamps(read_file(out + "/trained_" + n + ".net")),
              without_timestamps(read_file(dir + "/trained_" + n + ".net")))
        << "trained_" << n;
  EXPECT_EQ(without_timestamps(read_file(out + "/final.net")),
            without_timestamps(read_file(dir + "/trained_" + kv["cycles"] + ".net")));
  if (kv.count("init_func")) {
    EXPECT_EQ(without_timestamps(read_file(out + "/init.net")), without_timestamps(read_file(dir + "/init.net")));
  }
  EXPECT_EQ(without_timestamps(read_file(out + "/train.res")), without_timestamps(read_file(dir + "/train.res")));
  if (has_test) {
    EXPECT_EQ(without_timestamps(read_file(out + "/test.res")), without_timestamps(read_file(dir + "/test.res")));
  }
}

class GoldenTrain : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenTrain, ToolsReproduceSnns) {
  REQUIRE_SHARED();
  check_training_case(shared_path("golden/train/" + GetParam()), "elman-train");
}

// Not named GoldenTrain*: the portable (valgrind) run filters on that name
// for the Elman engine's vector paths, which these nets do not take.
class FeedForwardGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(FeedForwardGolden, SnnsTrainReproducesSnns) {
  REQUIRE_SHARED();
  check_training_case(shared_path("golden/train-ff/" + GetParam()), "snns-train");
}

INSTANTIATE_TEST_SUITE_P(Cases, FeedForwardGolden,
                         ::testing::Values("xor-bp", "xor-bp-shuffle", "encoder-momentum", "letters-rprop",
                                           "letters-wd", "encoder-quickprop", "patmat-batch", "xor-scg",
                                           "mlp4-rprop", "short-perc"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// The benchmark's workload (issue: --fast within 1% of exact's final MSE):
// the paper-init case's net, patterns and settings, 1000 cycles.
TEST(GoldenTrain, FastModeEndsWithinOnePercentOfExact) {
  REQUIRE_SHARED();
  const std::string dir = shared_path("golden/train/paper-init");
  const std::string out = test_support::temp_dir();
  const std::string base = tool_path("elman-train") + " --quiet --net " + dir + "/start.net --patterns " + dir +
                           "/train.pat --learn-func JE_Rprop --learn-params 0.001 0.01 5 0 --init-func JE_Weights "
                           "--init-params 0.0001 -0.0001 0 1 0.2 --seed 7 --cycles 1000 -o " + out + "/net";
  double mse[2] = {0, 0};
  for (int fast = 0; fast < 2; ++fast) {
    const std::string log = out + "/log" + std::to_string(fast) + ".tsv";
    auto result = run(base + (fast ? " --fast" : "") + " --log " + log);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    auto rows = lines(read_file(log));
    ASSERT_EQ(rows.size(), 1001u);
    mse[fast] = std::stod(fields(rows.back())[2]);
  }
  EXPECT_GT(mse[0], 0.0);
  EXPECT_NEAR(mse[1], mse[0], 0.01 * mse[0]);
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenTrain,
                         ::testing::Values("eight-rprop", "eight-rprop-wd", "eight-bp", "eight-momentum",
                                           "eight-quickprop", "eight-init", "paper-rprop", "paper-init"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// testNet() on the start net is the first cycle's error of the batch
// functions (weights change only after the cycle; Elman contexts read no
// outputs, so teacher forcing does not matter).
class GoldenTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenTest, StartNetGivesFirstCycleErrors) {
  REQUIRE_SHARED();
  const std::string dir = shared_path("golden/train/" + GetParam());
  auto result = run(tool_path("elman-test") + " --net " + dir + "/start.net --patterns " + dir + "/train.pat");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto row = fields(lines(read_file(dir + "/errors.tsv"))[1]);
  EXPECT_EQ(result.out, row[1] + " " + row[2] + " " + row[3] + "\n");
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenTest,
                         ::testing::Values("eight-rprop", "eight-rprop-wd", "eight-quickprop", "paper-rprop"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(GoldenBignet, ElmanNetMatchesSnnsPanels) {
  REQUIRE_SHARED();
  struct Case {
    const char* name;
    const char* args;
  } cases[] = {
      {"elman_2_3_1", "--inputs 2 --hidden 3 --outputs 1"},
      {"elman_16_10_12", "--inputs 16 --hidden 10 --outputs 12"},
      {"elman_2_4_3_2_outctx", "--inputs 2 --hidden 4,3 --outputs 2 --columns 1,2,1,2 --output-context"},
      {"elman_3_5_2_outctx", "--inputs 3 --hidden 5 --outputs 2 --columns 1,2,1 --output-context"},
      {"jordan_2_8_2", "--inputs 2 --hidden 8 --outputs 2 --columns 1,2,1 --jordan"},
  };
  for (const Case& c : cases) {
    auto result = run(tool_path("elman-net") + " " + c.args + " --name " + c.name);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(without_timestamps(result.out),
              without_timestamps(read_file(shared_path(std::string("golden/bignet/") + c.name + ".net"))))
        << c.name;
  }
}

}  // namespace
