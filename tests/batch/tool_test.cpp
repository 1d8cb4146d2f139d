// snns-batch's command line: -f, stdin, -l, -p, -q, -s, -h, and its exit
// statuses and error reports.
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.h"

namespace {

using test_support::RunResult;

std::string tool() { return test_support::tool_path("snns-batch"); }

std::string program_file(const std::string& text) {
  const std::string path = test_support::temp_dir() + "/p.bat";
  test_support::write_file(path, text);
  return path;
}

TEST(SnnsBatchTool, RunsAFileOrStandardInput) {
  const std::string p = program_file("print(\"hello \", 1 + 1)\n");
  RunResult r = test_support::run(tool() + " -f " + p);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "hello 2\n");
  r = test_support::run(tool(), "for i := 1 to 2 do print(i) endfor\n");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "1\n2\n");
  EXPECT_EQ(r.err, "");
}

TEST(SnnsBatchTool, SyntaxErrorsRunNothingAndExit1) {
  const std::string p = program_file("print(1)\na := (2 +\nb := 3 3\n");
  const RunResult r = test_support::run(tool() + " -f " + p);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, p + ":2:10: syntax error: unexpected the end of the statement, expecting a value\n"
                       "a := (2 +\n"
                       "         ^\n" +
                       p + ":3:8: syntax error: unexpected an integer, expecting the end of the statement (near \"3\")\n"
                       "b := 3 3\n"
                       "       ^\n");
}

TEST(SnnsBatchTool, RunTimeErrorsStopAfterWhatRan) {
  const std::string p = program_file("print(1)\nx := 3 == 3.0\nprint(2)\n");
  const RunResult r = test_support::run(tool() + " -f " + p);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "1\n");
  EXPECT_EQ(r.err, p + ":2:8: Invalid operand type(s) for '=='\nx := 3 == 3.0\n       ^\n");
}

TEST(SnnsBatchTool, UnknownCallIsASyntaxError) {
  const RunResult r = test_support::run(tool(), "print(1)\nfrobnicate(2)\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("<stdin>:2:1: Function name invalid"), std::string::npos) << r.err;
}

TEST(SnnsBatchTool, ExitStatus) {
  RunResult r = test_support::run(tool(), "print(1)\nexit(3)\nprint(2)\n");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "1\nExiting with status 3\n");
  r = test_support::run(tool() + " -q", "exit(3)\n");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "");
  r = test_support::run(tool(), "exit(-1)\n");
  EXPECT_EQ(r.exit_code, 255);
}

TEST(SnnsBatchTool, ParseOnly) {
  RunResult r = test_support::run(tool() + " -p", "print(1)\n");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "");
  r = test_support::run(tool() + " -p", "print(1\n");
  EXPECT_EQ(r.exit_code, 1);
}

TEST(SnnsBatchTool, WarningsAndTheirSwitches) {
  const std::string program = "continue\nprint(1)\n";
  RunResult r = test_support::run(tool(), program);
  EXPECT_EQ(r.out, "1\n");
  EXPECT_EQ(r.err, "<stdin>:1:1: warning: Continue found outside of a block; ignored\n");
  EXPECT_EQ(test_support::run(tool() + " -s", program).err, "");
  EXPECT_EQ(test_support::run(tool() + " -q", program).err, "");
  EXPECT_EQ(test_support::run(tool() + " -qs", program).out, "1\n");
}

TEST(SnnsBatchTool, LogIsACopyOfTheOutput) {
  const std::string dir = test_support::temp_dir();
  const RunResult r = test_support::run(tool() + " -l " + dir + "/log.txt", "print(\"a\")\nexit(2)\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "a\nExiting with status 2\n");
  EXPECT_EQ(test_support::read_file(dir + "/log.txt"), r.out);
}

TEST(SnnsBatchTool, BadCommandLines) {
  EXPECT_EQ(test_support::run(tool() + " -f /nonexistent/p.bat").exit_code, 1);
  EXPECT_EQ(test_support::run(tool() + " -x").exit_code, 1);
  EXPECT_EQ(test_support::run(tool() + " extra", "").exit_code, 1);
  EXPECT_EQ(test_support::run(tool() + " -l /nonexistent/dir/log", "print(1)\n").exit_code, 1);
}

TEST(SnnsBatchTool, HelpListsTheLanguageAndEveryCall) {
  for (const char* flag : {" -h", " --help"}) {
    const RunResult r = test_support::run(tool() + flag);
    EXPECT_EQ(r.exit_code, 0);
    for (const char* word : {"endfor", "endwhile", "until", "break", "continue", "div", "mod", "sqrt", "execute",
                             "EXIT_CODE", "SIGNAL", "loadNet(", "saveNet(", "loadPattern(", "setPattern(",
                             "delPattern(", "initNet(", "resetNet(", "trainNet(", "testNet(", "saveResult(",
                             "setInitFunc(", "setLearnFunc(", "setUpdateFunc(", "setShuffle(", "setSubShuffle(",
                             "setSubPattern(", "setSeed(", "setActFunc(", "jogWeights(", "setRemapFunc",
                             "pruneNet", "read-only"})
      EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

}  // namespace
