// ode-teacher's option checks: each bad option is one clear line, exit 1,
// and no output file.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>

#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::temp_dir;
using test_support::tool_path;

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

void expect_rejected(const std::string& args, const std::string& words) {
  const std::string dir = temp_dir();
  const auto r = run(tool_path("ode-teacher") + " --patterns 20 -o " + dir + "/l.pat --test " + dir + "/t.pat --split 10 " + args);
  EXPECT_EQ(r.exit_code, 1) << args;
  EXPECT_NE(r.err.find(words), std::string::npos) << args << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(exists(dir + "/l.pat")) << args;
  EXPECT_FALSE(exists(dir + "/t.pat")) << args;
}

TEST(OdeTeacherOptions, BadOptionsExitOneWithOneLine) {
  expect_rejected("--period -4", "period must be positive");
  expect_rejected("--y0 -40", "out of reach");
  expect_rejected("--gait gallop", "unknown gait");
  expect_rejected("--ik newton", "unknown IK method");
  expect_rejected("--paw-contact points", "unknown paw contact");
  expect_rejected("--motor-rows free", "unknown motor rows");
  expect_rejected("--phases 0,0.5,0.5", "--phases");
  expect_rejected("--phases 0,x,0.5,0", "--phases");
  expect_rejected("--split 20", "--split");
  expect_rejected("--patterns 0", "--patterns");
  expect_rejected("--margin -0.1", "margin");
  expect_rejected("--input-noise -1", "noise");
  expect_rejected("--physics-step 0.003", "whole number");
  expect_rejected("--contacts 0", "contact points");
  expect_rejected("--solver euler", "unknown solver");
  expect_rejected("--body-mass 0", "--body-mass");
  expect_rejected("--no-such-option", "no-such-option");
  const auto r = run(tool_path("ode-teacher") + " --patterns 20 -o - --summary -");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("stdout"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(OdeTeacherOptions, HelpDocumentsUnitOrderAndScaling) {
  const auto r = run(tool_path("ode-teacher") + " --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("FL, FR, RL, RR x (hip, knee,"), std::string::npos);
  EXPECT_NE(r.out.find("[lo - m R, hi + m R] to [-1, 1]"), std::string::npos);
  EXPECT_NE(r.out.find("-1 swing, +1 contact"), std::string::npos);
}

}  // namespace
