// snns-batch on batchman's five golden programs (../shared/golden/batchman),
// each run in a fresh copy of its folder: stdout with and without -q,
// stderr and exit status byte for byte, and every file batchman wrote
// (nets, result files) byte for byte but for their `generated at` lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::without_timestamps;

class GoldenProgram : public testing::TestWithParam<const char*> {};

std::string copy_case(const fs::path& from) {
  const std::string dir = test_support::temp_dir();
  for (const fs::directory_entry& e : fs::directory_iterator(from))
    if (e.is_regular_file()) fs::copy_file(e.path(), fs::path(dir) / e.path().filename());
  return dir;
}

TEST_P(GoldenProgram, AsBatchmanRanIt) {
  REQUIRE_SHARED();
  const fs::path golden = test_support::shared_path(std::string("golden/batchman/") + GetParam());
  const fs::path expected = golden / "expected";
  const std::string tool = test_support::tool_path("snns-batch");
  for (bool quiet : {false, true}) {
    const std::string dir = copy_case(golden);
    const test_support::RunResult r =
        test_support::run("cd " + dir + " && " + tool + (quiet ? " -q" : "") + " -f run.bat");
    EXPECT_EQ(r.out, read_file((expected / (quiet ? "stdout-q.txt" : "stdout.txt")).string())) << "quiet " << quiet;
    EXPECT_EQ(std::to_string(r.exit_code) + "\n", read_file((expected / "exit.txt").string()));
    EXPECT_EQ(r.err, read_file((expected / "stderr.txt").string()));
    int files = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(expected)) {
      const std::string name = e.path().filename().string();
      if (name.size() < 4 || (name.substr(name.size() - 4) != ".net" && name.substr(name.size() - 4) != ".res"))
        continue;
      ++files;
      const fs::path ours = fs::path(dir) / name;
      ASSERT_TRUE(fs::exists(ours)) << name;
      EXPECT_EQ(without_timestamps(read_file(ours.string())), without_timestamps(read_file(e.path().string())))
          << name;
    }
    if (std::string(GetParam()) != "language") {
      EXPECT_GT(files, 0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Batchman, GoldenProgram,
                         testing::Values("language", "example1", "validate", "rprop-shuffle", "paper"),
                         [](const testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
