// sweep-merge on parts made here: the table follows the manifest,
// not the order the parts were written in, carries the header once plus the
// labels, leaves out wall_seconds, and refuses a missing or different part
// with one line and no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::run;
using test_support::write_file;

class SweepMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test_support::temp_dir();
    std::filesystem::create_directory(dir + "/parts");
    write_file(dir + "/parts.tsv",
               "part\tcondition\tcolumn\n"
               "parts/0001.tsv\tnone\tellipse\n"
               "parts/0002.tsv\tpush 5 N s\tpaper\n");
    // The second job finished first.
    write_file(dir + "/parts/0002.tsv", "distance_m\twall_seconds\tseed\n2.5\t9.1\t1\n2.25\t8.7\t2\n");
    write_file(dir + "/parts/0001.tsv", "distance_m\twall_seconds\tseed\n4.5\t3.2\t1\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  test_support::RunResult merge() const {
    return run(test_support::tool_path("sweep-merge") + " '" + dir + "' '" + dir + "/merged.tsv'");
  }

  std::string dir;
};

TEST_F(SweepMerge, FollowsTheManifestWithTheHeaderOnceAndNoWallTime) {
  const auto r = merge();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(read_file(dir + "/merged.tsv"),
            "distance_m\tseed\tcondition\tcolumn\n"
            "4.5\t1\tnone\tellipse\n"
            "2.5\t1\tpush 5 N s\tpaper\n"
            "2.25\t2\tpush 5 N s\tpaper\n");
}

TEST_F(SweepMerge, AMissingPartIsOneLineAndNoTable) {
  write_file(dir + "/merged.tsv", "an older table\n");
  std::filesystem::remove(dir + "/parts/0002.tsv");
  const auto r = merge();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            dir + "/parts.tsv:3: parts/0002.tsv is missing (its job failed or has not run; its log is beside it)\n");
  EXPECT_EQ(read_file(dir + "/merged.tsv"), "an older table\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/merged.tsv.tmp"));
}

TEST_F(SweepMerge, APartWithAnotherHeaderIsRefused) {
  write_file(dir + "/parts/0002.tsv", "distance_m\tseed\n2.5\t1\n");
  const auto r = merge();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, dir + "/parts/0002.tsv:1: another header than parts/0001.tsv's (near \"distance_m\\tseed\")\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/merged.tsv"));
}

TEST_F(SweepMerge, AManifestRowWithTheWrongColumnsIsRefused) {
  write_file(dir + "/parts.tsv", "part\tcondition\tcolumn\nparts/0001.tsv\tnone\n");
  const auto r = merge();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, dir + "/parts.tsv:2: 2 fields where the header has 3 (near \"parts/0001.tsv\\tnone\")\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/merged.tsv"));
}

}  // namespace
