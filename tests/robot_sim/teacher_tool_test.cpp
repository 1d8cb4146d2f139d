// ode-teacher end to end: pattern files, reproducibility, errors.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <sstream>

#include "formats/pattern_file.h"
#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::run;
using test_support::temp_dir;
using test_support::tool_path;

std::string teacher(const std::string& args) {
  return "SOURCE_DATE_EPOCH=1700000000 " + tool_path("ode-teacher") + " " + args;
}

TEST(OdeTeacher, SameSeedGivesTheSameFilesByteForByte) {
  const std::string dir = temp_dir();
  const std::string common = " --patterns 120 --split 80 --input-noise 1 --seed 7 ";
  for (const char* name : {"a", "b"}) {
    const auto r = run(teacher(common + "-o " + dir + "/" + name + ".pat --test " + dir + "/" + name + "_t.pat"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(read_file(dir + "/a.pat"), read_file(dir + "/b.pat"));
  EXPECT_EQ(read_file(dir + "/a_t.pat"), read_file(dir + "/b_t.pat"));
  const auto r = run(teacher(" --patterns 120 --split 80 --input-noise 1 --seed 8 -o " + dir + "/c.pat --test " + dir +
                             "/c_t.pat"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_file(dir + "/a.pat"), read_file(dir + "/c.pat"));  // the seed reaches the noise
}

TEST(OdeTeacher, PatternFilesHold16InputsAnd12OutputsSplitAtK) {
  const std::string dir = temp_dir();
  const auto r = run(teacher("--patterns 100 --split 60 -o " + dir + "/l.pat --test " + dir + "/t.pat --summary " +
                             dir + "/s.tsv --log-trajectory " + dir + "/traj.tsv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_file(dir + "/l.pat");
  EXPECT_NE(text.find("No. of input units : 16\n"), std::string::npos);
  EXPECT_NE(text.find("No. of output units : 12\n"), std::string::npos);
  EXPECT_EQ(text.rfind("SNNS pattern definition file V4.2\ngenerated at ", 0), 0u);
  const snns::PatternSet learn = snns::read_pattern_file(text, "l.pat");
  const snns::PatternSet test = snns::read_pattern_file(read_file(dir + "/t.pat"), "t.pat");
  ASSERT_EQ(learn.patterns.size(), 60u);
  ASSERT_EQ(test.patterns.size(), 40u);
  EXPECT_EQ(learn.input_units, 16);
  EXPECT_EQ(learn.output_units, 12);
  // Pattern 1 is the settled start pose: inputs about equal the outputs, all bumpers on.
  const snns::Pattern& first = learn.patterns[0];
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(first.input[i], first.output[i], 0.01) << i;
  for (int i = 12; i < 16; ++i) EXPECT_EQ(first.input[i], 1.0f);
  // In the trot FR and RL lift first: their bumpers go off within the first second.
  bool fr_off = false;
  for (int c = 1; c < 20; ++c) fr_off = fr_off || learn.patterns[c].input[13] == -1.0f;
  EXPECT_TRUE(fr_off);
  for (const auto& p : learn.patterns)
    for (float v : p.output) EXPECT_LE(std::abs(v), 0.84f);  // inside the margin
  // Summary TSV: header and one row; trajectory: header and 100 rows.
  std::istringstream summary(read_file(dir + "/s.tsv"));
  std::string header, row, extra;
  std::getline(summary, header);
  std::getline(summary, row);
  EXPECT_EQ(header.rfind("distance_m\tlateral_drift_m", 0), 0u);
  EXPECT_FALSE(row.empty());
  EXPECT_FALSE(std::getline(summary, extra));
  const std::string traj = read_file(dir + "/traj.tsv");
  EXPECT_EQ(std::count(traj.begin(), traj.end(), '\n'), 101);
  EXPECT_NE(r.err.find("distance"), std::string::npos);
  EXPECT_NE(r.err.find("bumper duty"), std::string::npos);
}

TEST(OdeTeacher, WithoutTestFileAllPatternsGoToOutput) {
  const auto r = run(teacher("--patterns 30 -o -"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(snns::read_pattern_file(r.out, "stdout").patterns.size(), 30u);
}

TEST(OdeTeacher, DivergedSimulationIsAnErrorWithoutPatternFile) {
  const std::string dir = temp_dir();
  const auto r = run(teacher("--patterns 40 --physics-step 0.05 --gain 1e6 --max-torque 1e12 -o " + dir + "/l.pat"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("physics step"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  struct stat st {};
  EXPECT_NE(stat((dir + "/l.pat").c_str(), &st), 0);
}

}  // namespace
