// snns-fmt as a program: options, stdin, atomic -o, --check, errors.
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;

const std::string kNet =
    "SNNS network definition file V1.4-3D\ngenerated at x\n\nnetwork name : t\nsource files :\nno. of units : 2\n"
    "no. of connections : 1\nno. of unit types : 0\nno. of site types : 0\n\n\nlearning function : Std_Backpropagation\n"
    "update function   : Topological_Order\n\n\nunit definition section :\n\n"
    "no. | typeName | unitName | act | bias | st | position | act func | out func | sites\n"
    "----|----|----|----|----|----|----|----|----|----\n"
    "  1 |  | a | 1 | 0 | i | 1,1,0 |||\n  2 |  | b | 0 | 0 | o | 2,1,0 |||\n"
    "----|----|----|----|----|----|----|----|----|----\n"
    "\n\nconnection definition section :\n\ntarget | site | source:weight\n---|---|---\n  2 | | 1: 0.5\n---|---|---\n";
const std::string kBad = "SNNS network definition file V1.4-3D\ngenerated at x\nnetwork name :\n";

std::string fmt() { return tool_path("snns-fmt"); }

TEST(SnnsFmt, HelpAndVersion) {
  auto help = run(fmt() + " --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--keep-order"), std::string::npos);
  EXPECT_NE(help.out.find("reverses"), std::string::npos);
  EXPECT_EQ(run(fmt() + " --version").exit_code, 0);
}

TEST(SnnsFmt, ReadsStdin) {
  auto dash = run(fmt() + " -", kNet);
  auto none = run(fmt(), kNet);
  EXPECT_EQ(dash.exit_code, 0) << dash.err;
  EXPECT_EQ(dash.out.rfind("SNNS network definition file V1.4-3D\ngenerated at ", 0), 0u);
  EXPECT_NE(dash.out.find("     2 |      | 1: 0.50000\n"), std::string::npos) << dash.out;
  EXPECT_EQ(test_support::without_timestamps(dash.out), test_support::without_timestamps(none.out));
}

TEST(SnnsFmt, BadFileGivesTheSpotAndNoOutput) {
  auto r = run(fmt() + " -", kBad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty());
  // file:line:col, the line, a caret under column 1.
  EXPECT_EQ(r.err,
            "<stdin>:3:1: Syntax error: no name after \"network name :\" (near \"network name :\")\n"
            "network name :\n"
            "^\n");
}

TEST(SnnsFmt, CheckOnlyValidates) {
  std::string dir = test_support::temp_dir();
  test_support::write_file(dir + "/good.net", kNet);
  test_support::write_file(dir + "/bad.net", kBad);
  auto good = run(fmt() + " --check " + dir + "/good.net");
  EXPECT_EQ(good.exit_code, 0);
  EXPECT_TRUE(good.out.empty());
  auto bad = run(fmt() + " --check " + dir + "/good.net " + dir + "/bad.net");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_EQ(bad.err.rfind(dir + "/bad.net:3:1: ", 0), 0u) << bad.err;
}

TEST(SnnsFmt, OutputFileIsAtomic) {
  std::string dir = test_support::temp_dir();
  test_support::write_file(dir + "/in.net", kNet);
  test_support::write_file(dir + "/bad.net", kBad);
  EXPECT_EQ(run(fmt() + " -o " + dir + "/out.net " + dir + "/in.net").exit_code, 0);
  std::string written = test_support::read_file(dir + "/out.net");
  EXPECT_NE(written.find("unit definition section"), std::string::npos);
  // A bad input leaves an existing file untouched and creates none.
  EXPECT_EQ(run(fmt() + " -o " + dir + "/out.net " + dir + "/bad.net").exit_code, 1);
  EXPECT_EQ(test_support::read_file(dir + "/out.net"), written);
  EXPECT_EQ(run(fmt() + " -o " + dir + "/new.net " + dir + "/bad.net").exit_code, 1);
  EXPECT_NE(run("test -e " + dir + "/new.net").exit_code, 0);
  // -o takes exactly one input.
  EXPECT_EQ(run(fmt() + " -o " + dir + "/x.net " + dir + "/in.net " + dir + "/in.net").exit_code, 1);
}

TEST(SnnsFmt, RefusesResultFiles) {
  auto r = run(fmt() + " -", "SNNS result file V1.4-3D\ngenerated at x\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("no reader for result files"), std::string::npos) << r.err;
}

TEST(SnnsFmt, KeepOrderIsIdentityOnItsOwnOutput) {
  auto first = run(fmt() + " --keep-order -", kNet);
  ASSERT_EQ(first.exit_code, 0);
  auto second = run(fmt() + " --keep-order -", first.out);
  EXPECT_EQ(test_support::without_timestamps(second.out), test_support::without_timestamps(first.out));
}

}  // namespace
