// Bad options are one line and exit 1, whatever text they hold: Boost's
// messages have placeholders (%value%, %canonical_option%, ...) that used to
// make it loop forever when the offending argument contained one.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "lib/cli/tool.h"
#include "support/test_support.h"

namespace {

TEST(OptionErrors, PlaceholdersInArgumentsAreReportedNotLoopedOn) {
  for (const char* args : {"--%canonical_option%", "--cycles=%value%", "--cycles %original_token%",
                           "--cycles=%prefix%", "--%option%=1"}) {
    const auto r = test_support::run("timeout 20 " + test_support::tool_path("elman-train") + " " + std::string(args));
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("elman-train: ", 0), 0u) << r.err;
  }
}

TEST(OptionErrors, APercentInAValueIsKeptWhenNothingIsWrong) {
  const auto r = test_support::run(test_support::tool_path("elman-net") +
                                   " --inputs 1 --hidden 1 --outputs 1 --name 'a%value%b' -o -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("a%value%b"), std::string::npos);
}

TEST(OptionErrors, NotANumberAndInfinityAreRefusedInEveryNumberOption) {
  const std::string net = test_support::tool_path("elman-net") + " --inputs 1 --hidden 1 --outputs 1 --init-func JE_Weights ";
  for (const std::string params : {"nan 1 0 0 0", "1 -inf 0 0 0"}) {
    const auto r = test_support::run(net + "--init-params " + params + " -o -");
    EXPECT_EQ(r.exit_code, 1) << params;
    EXPECT_EQ(r.err, "elman-net: --init-params: not a finite number (see elman-net --help)\n") << params;
    EXPECT_EQ(r.out, "");
  }
}

TEST(ParseNumber, AcceptsWhatStrtodReadsWholeAndFinite) {
  EXPECT_EQ(cli::parse_number("1e-310", "--x"), 1e-310);  // below the smallest normal double
  EXPECT_EQ(cli::parse_number("0x1p-2", "--x"), 0.25);
  EXPECT_EQ(cli::parse_number("-3.5", "--x"), -3.5);
  for (const char* bad : {"", "1x", "nan", "inf", "1e400", "1 "})
    EXPECT_THROW(cli::parse_number(bad, "--x"), cli::UsageError) << bad;
}

}  // namespace
