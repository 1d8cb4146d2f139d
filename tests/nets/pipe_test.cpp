// The training tools compose in a shell pipeline: '-' is stdin/stdout, and
// elman-train's net goes to stdout unless another output takes it.
#include <gtest/gtest.h>

#include <sstream>

#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;

const char* const kPatterns =
    "SNNS pattern definition file V3.2\ngenerated at now\n\nNo. of patterns : 3\nNo. of input units : 2\n"
    "No. of output units : 1\n0 0 0\n0 1 1\n1 0 1\n";

TEST(TrainingPipe, NetToTrainerToTesterThroughStdinAndStdout) {
  const std::string dir = test_support::temp_dir();
  test_support::write_file(dir + "/p.pat", kPatterns);
  const auto r = run(tool_path("elman-net") + " --inputs 2 --hidden 3 --outputs 1 | " + tool_path("elman-train") +
                     " --net - --patterns " + dir + "/p.pat --learn-func JE_Rprop --learn-params 0.1 50 0 1"
                     " --init-func JE_Weights --init-params 1 -1 0.3 1 0.5 --seed 3 --cycles 20 --quiet | " +
                     tool_path("elman-test") + " --net - --patterns " + dir + "/p.pat");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  double sse = -1, mse = -1, ssepu = -1;
  in >> sse >> mse >> ssepu;
  ASSERT_TRUE(in) << r.out;
  EXPECT_GE(sse, 0);
  EXPECT_NEAR(mse, sse / 3, 1e-5 * (1 + sse));
  EXPECT_NEAR(ssepu, sse, 1e-5 * (1 + sse));
}

TEST(TrainingPipe, OnlyOneOutputMayBeStdout) {
  const std::string dir = test_support::temp_dir();
  test_support::write_file(dir + "/p.pat", kPatterns);
  ASSERT_EQ(run(tool_path("elman-net") + " --inputs 2 --hidden 3 --outputs 1 -o " + dir + "/n.net").exit_code, 0);
  const std::string base = tool_path("elman-train") + " --net " + dir + "/n.net --patterns " + dir +
                           "/p.pat --learn-func JE_BP --learn-params 0.2 --cycles 2 --quiet";
  const auto both = run(base + " -o - --log -");
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_TRUE(both.out.empty());
  EXPECT_NE(both.err.find("stdout"), std::string::npos) << both.err;
  const auto log_only = run(base + " --log -");  // the log takes stdout, the net is not written
  ASSERT_EQ(log_only.exit_code, 0) << log_only.err;
  EXPECT_EQ(log_only.out.rfind("cycle\tSSE\tMSE\tSSEPU", 0), 0u) << log_only.out;
  EXPECT_EQ(log_only.out.find("SNNS network definition file"), std::string::npos);
}

}  // namespace
