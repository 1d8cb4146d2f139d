// Every tool has a man page made from its --help at build time, and
// `cmake --install` puts it beside the tools.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;

const char* const kTools[] = {"snns-fmt",    "elman-net",  "elman-train", "elman-test",
                               "elman-export", "ode-teacher", "ode-runner",  "snns-batch"};

std::string man_page(const std::string& tool) { return test_support::tool_path("man/" + tool + ".1"); }

#define REQUIRE_MAN_PAGES()                                                                        \
  do {                                                                                             \
    if (!fs::exists(man_page("snns-fmt"))) GTEST_SKIP() << "built without help2man: no man pages"; \
  } while (0)

TEST(ManPages, EachToolsPageHasItsNameSynopsisAndOptions) {
  REQUIRE_MAN_PAGES();
  for (const std::string tool : kTools) {
    const std::string page = test_support::read_file(man_page(tool));
    EXPECT_NE(page.find(".SH NAME\n" + tool + " \\- "), std::string::npos) << tool;
    EXPECT_NE(page.find(".SH SYNOPSIS"), std::string::npos) << tool;
    EXPECT_NE(page.find("\\fB\\-\\-help\\fR"), std::string::npos) << tool;
    EXPECT_NE(page.find("\\fB\\-\\-version\\fR"), std::string::npos) << tool;
  }
}

TEST(ManPages, InstallPutsThemBesideTheTools) {
  REQUIRE_MAN_PAGES();
  const std::string prefix = test_support::temp_dir();
  const auto r = test_support::run("cmake --install " + test_support::tool_path("..") + " --prefix " + prefix);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string tool : kTools) {
    EXPECT_TRUE(fs::exists(prefix + "/bin/" + tool)) << tool;
    EXPECT_TRUE(fs::exists(prefix + "/share/man/man1/" + tool + ".1")) << tool;
  }
  fs::remove_all(prefix);
}

}  // namespace
