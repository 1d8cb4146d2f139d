// Bad input to the tools: one clear line on stderr (for a file error followed
// by the line and a caret), exit status 1, no output file.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>

#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;
using test_support::write_file;

std::string pattern_file(int inputs, int outputs, const std::string& values) {
  return "SNNS pattern definition file V3.2\ngenerated at Mon Jan  1 00:00:00 2001\n\n\nNo. of patterns : 1\n"
         "No. of input units : " + std::to_string(inputs) + "\nNo. of output units : " + std::to_string(outputs) +
         "\n\n" + values + "\n";
}

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test_support::temp_dir();
    auto made = run(tool_path("elman-net") + " --inputs 2 --hidden 3 --outputs 1 --init-func JE_Weights "
                    "--init-params 1 -1 0.3 1 0.5 --seed 3 -o " + dir + "/net.net");
    ASSERT_EQ(made.exit_code, 0) << made.err;
    write_file(dir + "/ok.pat", pattern_file(2, 1, "0.5 1\n1"));
  }
  // Runs elman-train with `args`, expects failure with `message` and no output;
  // returns stderr.
  std::string expect_refused(const std::string& args, const std::string& message, int lines = 1) {
    auto r = run(tool_path("elman-train") + " --cycles 3 -o " + dir + "/out.net " + args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), lines) << r.err;
    EXPECT_FALSE(exists(dir + "/out.net")) << args;
    return r.err;
  }
  std::string dir;
};

TEST_F(BadInput, PatternSizesNotMatching) {
  write_file(dir + "/wide.pat", pattern_file(3, 1, "0.5 1 0\n1"));
  expect_refused("--net " + dir + "/net.net --patterns " + dir + "/wide.pat --learn-func JE_Rprop",
                 "patterns have 3 inputs and 1 outputs, the net has 2 input and 1 output units");
}

TEST_F(BadInput, UnknownLearningFunction) {
  expect_refused("--net " + dir + "/net.net --patterns " + dir + "/ok.pat --learn-func Hebbian",
                 "learning function not supported: Hebbian");
  // A feed-forward function on this Elman net.
  expect_refused("--net " + dir + "/net.net --patterns " + dir + "/ok.pat --learn-func Std_Backpropagation",
                 "Std_Backpropagation: the net has context units");
}

TEST_F(BadInput, TooManyParameters) {
  expect_refused("--net " + dir + "/net.net --patterns " + dir + "/ok.pat --learn-func JE_Rprop --learn-params 0.1 50 "
                 "0 1 7", "JE_Rprop takes at most 4 parameters, got 5");
  expect_refused("--net " + dir + "/net.net --patterns " + dir + "/ok.pat --learn-func JE_Rprop --init-func JE_Weights "
                 "--init-params 1 -1 0.3 --seed 1", "JE_Weights takes exactly 5 parameters");
}

TEST_F(BadInput, RpropBlockSizeQuirk) {
  expect_refused("--net " + dir + "/net.net --patterns " + dir + "/ok.pat --learn-func JE_Rprop --learn-params 0.1 50 4",
                 "SNNS would crash");
}

TEST_F(BadInput, NaNInPatterns) {
  write_file(dir + "/nan.pat", pattern_file(2, 1, "nan 1\n1"));
  // The pattern reader's error: file:line:col, the line, a caret under "nan".
  EXPECT_EQ(expect_refused("--net " + dir + "/net.net --patterns " + dir + "/nan.pat --learn-func JE_Rprop", "nan.pat", 3),
            dir + "/nan.pat:9:1: syntax error (near \"nan\")\nnan 1\n^\n");
}

TEST_F(BadInput, UnsupportedActivationFunction) {
  auto made = run(tool_path("elman-net") + " --inputs 2 --hidden 3 --outputs 1 --hidden-act Act_TanH -o -");
  ASSERT_EQ(made.exit_code, 0);
  std::string text = made.out;
  for (size_t at; (at = text.find("Act_TanH    ")) != std::string::npos;) text.replace(at, 12, "Act_HystStep");
  write_file(dir + "/signum.net", text);
  expect_refused("--net " + dir + "/signum.net --patterns " + dir + "/ok.pat --learn-func JE_Rprop",
                 "not supported: Act_HystStep");
}

TEST_F(BadInput, NonElmanNet) {
  // An input unit fed by a context unit.
  std::string text = test_support::read_file(dir + "/net.net");
  text.replace(text.find("     3 |      |"), 0, "     1 |      |  7: 1.00000\n");
  write_file(dir + "/fed.net", text);
  expect_refused("--net " + dir + "/fed.net --patterns " + dir + "/ok.pat --learn-func JE_Rprop",
                 "has incoming links");
}

TEST_F(BadInput, ElmanTestRefusesToo) {
  write_file(dir + "/wide.pat", pattern_file(3, 1, "0.5 1 0\n1"));
  auto r = run(tool_path("elman-test") + " --net " + dir + "/net.net --patterns " + dir + "/wide.pat --res " + dir +
               "/out.res");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(exists(dir + "/out.res"));
  auto bad = run(tool_path("elman-net") + " --inputs 2 --hidden 0 --outputs 1");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("Number of units has to be greater than 0 in line 2!"), std::string::npos) << bad.err;
}

}  // namespace
