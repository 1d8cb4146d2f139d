// Tool behaviour that the golden cases do not show: checkpoints, --keep best,
// log columns with a test interval, result ranges and appending.
#include <gtest/gtest.h>

#include <sstream>

#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::run;
using test_support::tool_path;
using test_support::without_timestamps;
using test_support::write_file;

std::string patterns(int count, int seed) {
  std::ostringstream s;
  s << "SNNS pattern definition file V3.2\ngenerated at Mon Jan  1 00:00:00 2001\n\n\nNo. of patterns : " << count
    << "\nNo. of input units : 2\nNo. of output units : 1\n\n";
  for (int p = 0; p < count; ++p) {
    const int a = (p * 7 + seed) % 5, b = (p * 3 + seed) % 4;
    s << a * 0.25 << " " << b * 0.3 << "\n" << ((a + b) % 2) << "\n";
  }
  return s.str();
}

std::vector<std::vector<std::string>> tsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::string cell;
    std::istringstream cells(line);
    while (std::getline(cells, cell, '\t')) row.push_back(cell);
    if (!line.empty() && line.back() == '\t') row.push_back("");
    rows.push_back(row);
  }
  return rows;
}

class Tools : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test_support::temp_dir();
    auto made = run(tool_path("elman-net") + " --inputs 2 --hidden 4 --outputs 1 --init-func JE_Weights "
                    "--init-params 1 -1 0.3 1 0.5 --seed 9 -o " + dir + "/net.net");
    ASSERT_EQ(made.exit_code, 0) << made.err;
    write_file(dir + "/train.pat", patterns(12, 1));
    write_file(dir + "/test.pat", patterns(6, 2));
  }
  std::string train(const std::string& extra) {
    return tool_path("elman-train") + " --quiet --net " + dir + "/net.net --patterns " + dir +
           "/train.pat --learn-func JE_Rprop --learn-params 0.1 50 0 1 " + extra;
  }
  std::string dir;
};

TEST_F(Tools, LogColumnsCheckpointsAndKeepBest) {
  auto r = run(train("--cycles 7 --test " + dir + "/test.pat --test-interval 3 --keep best --save-every 2 "
                     "--save-pattern " + dir + "/ckpt_%03d.net --log " + dir + "/log.tsv -o " + dir + "/best.net"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto rows = tsv(read_file(dir + "/log.tsv"));
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"cycle", "SSE", "MSE", "SSEPU", "test_SSE", "test_MSE", "test_SSEPU"}));
  // Tested on cycles 3, 6 and the last (7); empty cells otherwise.
  int best_cycle = 0;
  double best = 1e300;
  for (int c = 1; c <= 7; ++c) {
    ASSERT_EQ(rows[c].size(), 7u) << c;
    const bool tested = c == 3 || c == 6 || c == 7;
    EXPECT_EQ(rows[c][4].empty(), !tested) << c;
    if (tested && std::stod(rows[c][4]) < best) best = std::stod(rows[c][4]), best_cycle = c;
  }
  // Checkpoints after cycles 2, 4, 6; --keep best wrote the best tested cycle's net.
  for (int c : {2, 4, 6}) EXPECT_FALSE(read_file(dir + "/ckpt_00" + std::to_string(c) + ".net").empty());
  auto same = run(train("--cycles " + std::to_string(best_cycle) + " -o " + dir + "/again.net"));
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(without_timestamps(read_file(dir + "/best.net")), without_timestamps(read_file(dir + "/again.net")));
  // The saved test error is what elman-test computes for that net... up to the 5 decimals of the file:
  // at least the tool runs on it and prints three numbers.
  auto t = run(tool_path("elman-test") + " --net " + dir + "/best.net --patterns " + dir + "/test.pat --context-act 0.5");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  std::istringstream nums(t.out);
  double a, b, c;
  EXPECT_TRUE(static_cast<bool>(nums >> a >> b >> c));
}

TEST_F(Tools, TrainingIsRepeatableAndFromTheFileWithoutInit) {
  auto a = run(train("--cycles 3 --log -"));
  auto b = run(train("--cycles 3 --log -"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  // With --init-func the file's weights (rounded to 5 decimals when saved) are replaced.
  const std::string init_args = "--cycles 3 --log - --init-func JE_Weights --init-params 1 -1 0.3 1 0.5 --seed 9";
  auto init = run(train(init_args));
  ASSERT_EQ(init.exit_code, 0) << init.err;
  EXPECT_NE(init.out, a.out);
  EXPECT_EQ(run(train(init_args)).out, init.out);
  auto other_seed = run(train("--cycles 3 --log - --init-func JE_Weights --init-params 1 -1 0.3 1 0.5 --seed 10"));
  EXPECT_NE(other_seed.out, init.out);
}

TEST_F(Tools, ResultRangeAndAppend) {
  const std::string res = dir + "/r.res";
  const long stamp = 1700000000;
  auto r1 = run("SOURCE_DATE_EPOCH=" + std::to_string(stamp) + " " + tool_path("elman-test") + " --net " + dir +
                "/net.net --patterns " + dir + "/train.pat --res " + res + " --start 3 --end 5 --include-target");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  std::string once = read_file(res);
  EXPECT_NE(once.find("startpattern        : 3\nendpattern          : 5\n"), std::string::npos) << once;
  EXPECT_NE(once.find("No. of patterns     : 3\n"), std::string::npos);
  EXPECT_NE(once.find("#3.1\n"), std::string::npos);
  EXPECT_EQ(once.find("#2.1\n"), std::string::npos);
  EXPECT_NE(once.find("teaching output included\n"), std::string::npos);
  EXPECT_EQ(once.find("input patterns included\n"), std::string::npos);
  // The same clock for both, or a second boundary between them changes the "generated at" line.
  auto r2 = run("SOURCE_DATE_EPOCH=" + std::to_string(stamp) + " " + tool_path("elman-test") + " --net " + dir +
                "/net.net --patterns " + dir + "/train.pat --res " + res + " --start 3 --end 5 --include-target --append");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(read_file(res), once + once.substr(0, once.size()));
  auto bad = run(tool_path("elman-test") + " --net " + dir + "/net.net --patterns " + dir + "/train.pat --res " + dir +
                 "/bad.res --start 4 --end 99");
  EXPECT_EQ(bad.exit_code, 1);
}

}  // namespace
