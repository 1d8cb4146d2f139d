// ode-runner --sweep: a part's trial rows are exactly those of the
// ode-runner --condition command it stands for (samples/robustness.sh's job
// before the sweep), all parts are each part's rows in order, and what the
// sweep sets is not given twice.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "lib/stats/table.h"
#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;

// The rows of a trial TSV without wall_seconds (how long a walk took here).
std::string rows_without_time(const std::string& path) {
  const stats::Table table(test_support::read_file(path), path);
  std::vector<std::string> kept;
  for (const std::string& name : table.header())
    if (name != "wall_seconds") kept.push_back(name);
  const stats::Table shown = stats::columns(table, kept);
  std::string text;
  for (std::size_t r = 0; r < shown.rows(); ++r)
    for (std::size_t c = 0; c < kept.size(); ++c) text += shown.cell(r, c) + (c + 1 < kept.size() ? "\t" : "\n");
  return text;
}

class SweepPart : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test_support::temp_dir();
    const auto net = run("cd '" + dir + "' && " + tool_path("elman-net") +
                         " --inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH --output-act "
                         "Act_IdentityPlusBias -o a.net");
    ASSERT_EQ(net.exit_code, 0) << net.err;
    test_support::write_file(dir + "/sweep.tsv",
                             "part\tcondition\tcontroller\tnets\ttrials\tseed\tduration\tcontext_init\n"
                             "t\tpush 5 N s\tellipse\t\t2\t4\t3\tfile\n"
                             "n\trough floor 5 mm\tnet\ta.net a.net\t1\t2\t2\t0.2\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  // ode-runner ARGS in the test's folder, its summary in FILE.
  std::string walked(const std::string& args, const std::string& file) const {
    const auto r = run("cd '" + dir + "' && " + tool_path("ode-runner") + " " + args + " --threads 1 --summary " + file);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    return rows_without_time(dir + "/" + file);
  }

  std::string dir;
};

TEST_F(SweepPart, APartWalksAsItsConditionCommand) {
  const std::string teacher = walked("--sweep sweep.tsv --part t", "t.tsv");
  EXPECT_EQ(teacher, walked("--controller ellipse --trials 2 --seed 4 --duration 3 --condition 'push 5 N s'", "t0.tsv"));
  EXPECT_EQ(std::count(teacher.begin(), teacher.end(), '\n'), 2);
  const std::string nets = walked("--sweep sweep.tsv --part n --solver quick", "n.tsv");
  EXPECT_EQ(nets, walked("a.net a.net --trials 1 --seed 2 --duration 2 --condition 'rough floor 5 mm' "
                         "--context-init 0.2 --solver quick",
                         "n0.tsv"));
  EXPECT_NE(nets, walked("--sweep sweep.tsv --part n", "n1.tsv")) << "the setup's options reach the part";
  // Every part: the rows of each, in the sweep's order, under one header.
  const std::string all = walked("--sweep sweep.tsv", "all.tsv");
  EXPECT_EQ(all, teacher + walked("--sweep sweep.tsv --part n", "n2.tsv"));
  const auto names = run(tool_path("ode-runner") + " --sweep '" + dir + "/sweep.tsv' --list-parts");
  EXPECT_EQ(names.out, "t\nn\n");
}

TEST_F(SweepPart, WhatTheSweepSetsIsNotGivenTwice) {
  const std::string runner = "cd '" + dir + "' && " + tool_path("ode-runner");
  auto r = run(runner + " --sweep sweep.tsv --part t --trials 3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "ode-runner: --trials with --sweep: the sweep gives each part's walks, written to --summary (see "
            "ode-runner --help)\n");
  r = run(runner + " --sweep sweep.tsv --seed 2");
  EXPECT_NE(r.err.find("--seed with --sweep"), std::string::npos) << r.err;
  r = run(runner + " --sweep sweep.tsv --part x");
  EXPECT_EQ(r.err, "ode-runner: no part \"x\" in sweep.tsv\n");
  r = run(runner + " --part t");
  EXPECT_EQ(r.err, "ode-runner: --part and --list-parts go with --sweep (see ode-runner --help)\n");
  test_support::write_file(dir + "/bad.tsv", test_support::read_file(dir + "/sweep.tsv") +
                                                 "m\tpush 9 N s\tellipse\t\t1\t1\t3\tfile\n");
  r = run(runner + " --sweep bad.tsv --list-parts");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("bad.tsv:4:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("part m: no condition \"push 9 N s\""), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

}  // namespace
