// One small sweep (samples/robustness.sh: two conditions, the teacher and one
// net, two walks of 3 s each: four jobs) through the engines of
// docs/cluster.md: GNU parallel over ssh to two hosts (sshds of the test's own
// on 127.0.0.1) and a Slurm job array on a one-node Slurm the test starts.
// Each merged table must be the local run's, byte for byte. Where a daemon
// cannot start (no root, no packages) the test says so and skips.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::run;

constexpr int kSkipped = 77;  // the helpers' exit status when a daemon cannot start
const std::string kHelpers = std::string(SOURCE_DIR) + "/tests/cluster";

class ClusterSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test_support::temp_dir();
    // GNU parallel keeps its state here rather than in ~/.parallel.
    env = "PARALLEL_HOME='" + dir + "/parallel' ";
    const auto net = run(test_support::tool_path("elman-net") +
                         " --inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH --output-act "
                         "Act_IdentityPlusBias -o '" + dir + "/paper.net'");
    ASSERT_EQ(net.exit_code, 0) << net.err;
    const auto local = run(env + robustness("local"));
    ASSERT_EQ(local.exit_code, 0) << local.err;
    local_err = local.err;
    local_tsv = read_file(dir + "/local/robustness.tsv");
    local_md = read_file(dir + "/local/robustness.md");
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  // robustness.sh on the small sweep into DIR/OUT, with extra options.
  std::string robustness(const std::string& out, const std::string& extra = "") const {
    return std::string(SOURCE_DIR) + "/samples/robustness.sh " + TOOLS_DIR + " '" + dir + "/" + out +
           "' --nets '" + dir + "/paper.net' --trials 2 --duration 3 --only 'none,push 5 N s' " + extra;
  }

  void expect_local_tables(const std::string& out) const {
    const std::string tsv = read_file(dir + "/" + out + "/robustness.tsv");
    EXPECT_EQ(tsv, local_tsv);
    EXPECT_EQ(read_file(dir + "/" + out + "/robustness.md"), local_md);
  }

  std::string dir, env, local_tsv, local_md, local_err;
};

// Four jobs of two walks, no machine time in the table, and off a terminal
// no progress: stderr says only where the table is.
TEST_F(ClusterSweep, TheLocalRunIsFourJobsOfTwoWalksAndQuietOffATerminal) {
  EXPECT_EQ(std::count(local_tsv.begin(), local_tsv.end(), '\n'), 1 + 4 * 2);
  EXPECT_EQ(local_tsv.find("wall_seconds"), std::string::npos);
  EXPECT_NE(local_md.find("| push 5 N s | 2/2 "), std::string::npos) << local_md;
  const std::string jobs = read_file(dir + "/local/robustness/jobs.txt");
  EXPECT_EQ(std::count(jobs.begin(), jobs.end(), '\n'), 4);
  EXPECT_EQ(local_err, "robustness table: " + dir + "/local/robustness.md\n");
}

// On a terminal (script(1) gives it one) GNU parallel's bar shows the jobs
// done and left with the time left, "100% 4:0=0s" at the end, then blanked.
TEST_F(ClusterSweep, TheLocalRunShowsTheJobsProgressOnATerminal) {
  const auto tty = run(env + "script -qec \"" + robustness("tty") + "\" '" + dir + "/typescript'");
  ASSERT_EQ(tty.exit_code, 0) << tty.out << tty.err;
  EXPECT_NE(tty.out.find("100% 4:0="), std::string::npos) << tty.out;
  const std::size_t table = tty.out.find("robustness table: ");
  ASSERT_NE(table, std::string::npos) << tty.out;
  EXPECT_EQ(tty.out.rfind('\r', table - 1), table - 1) << "the bar is blanked before the last line";
  EXPECT_EQ(read_file(dir + "/tty/robustness.tsv"), local_tsv);
}

TEST_F(ClusterSweep, GnuParallelOverSshToTwoHostsGivesTheLocalTable) {
  const auto written = run(env + robustness("ssh", "--jobs-only"));
  ASSERT_EQ(written.exit_code, 0) << written.err;
  std::filesystem::create_directory(dir + "/sshd");
  const auto ran = run(env + kHelpers + "/with-sshd.sh '" + dir + "/sshd' 2 -- parallel --sshloginfile '" + dir +
                       "/sshd/sshloginfile' --joblog '" + dir + "/joblog.tsv' < '" + dir + "/ssh/robustness/jobs.txt'");
  if (ran.exit_code == kSkipped) GTEST_SKIP() << ran.err;
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  // Both hosts ran jobs: the job log's second column names each job's sshlogin.
  std::istringstream log(read_file(dir + "/joblog.tsv"));
  std::set<std::string> hosts;
  std::string line, seq, host;
  std::getline(log, line);
  while (std::getline(log, line)) {
    std::istringstream cells(line);
    std::getline(cells, seq, '\t');
    std::getline(cells, host, '\t');
    hosts.insert(host);
  }
  EXPECT_EQ(hosts.size(), 2u) << read_file(dir + "/joblog.tsv");
  const auto merged = run(env + robustness("ssh", "--merge-only"));
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  expect_local_tables("ssh");
}

TEST_F(ClusterSweep, SlurmJobArrayGivesTheLocalTable) {
  const auto written = run(env + robustness("slurm", "--jobs-only"));
  ASSERT_EQ(written.exit_code, 0) << written.err;
  const std::string sweep = dir + "/slurm/robustness";
  EXPECT_NE(read_file(sweep + "/jobs.sbatch").find("#SBATCH --array=1-4\n"), std::string::npos);
  std::filesystem::create_directory(dir + "/cluster");
  const auto ran = run(kHelpers + "/with-slurm.sh '" + dir + "/cluster' -- timeout 90 sbatch --wait --quiet '" +
                       sweep + "/jobs.sbatch'");
  if (ran.exit_code == kSkipped) GTEST_SKIP() << ran.err;
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  for (int task = 1; task <= 4; ++task)
    EXPECT_TRUE(std::filesystem::exists(sweep + "/parts/slurm-" + std::to_string(task) + ".out")) << task;
  const auto merged = run(env + robustness("slurm", "--merge-only"));
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  expect_local_tables("slurm");
}

}  // namespace
