// elman-export writes four activation functions: a net that loads with
// another is refused with one line, never exported wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;

TEST(ElmanExport, RefusesActivationFunctionsItCannotWrite) {
  const std::string dir = test_support::temp_dir();
  const auto made = run(tool_path("elman-net") + " --inputs 2 --hidden 3 --outputs 1 --hidden-act Act_Elliott -o " +
                        dir + "/elliott.net");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  for (const char* format : {"c", "onnx"}) {
    const auto r = run(tool_path("elman-export") + " --net " + dir + "/elliott.net --format " + format +
                       " --name n -o " + dir + "/out");
    EXPECT_EQ(r.exit_code, 1) << format;
    // One line naming the unit and the function.
    EXPECT_NE(r.err.find("elliott.net: unit 3: Act_Elliott cannot be exported"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/n.h")) << format;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
