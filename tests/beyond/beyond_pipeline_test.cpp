// samples/beyond.sh in its reduced form, end to end: every method trains and
// walks, the DAgger rounds grow their data, selection and evaluation use
// disjoint seeds, and beyond.tsv / beyond.md hold every (method, disturbance).
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "support/test_support.h"

namespace {

using test_support::read_file;

std::string out_dir;

class BeyondPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_dir = test_support::temp_dir() + "/out";
    const auto r = test_support::run_reduced_sample("beyond.sh", out_dir);
    exit_code = r.exit_code;
    output = r.out + r.err;
  }
  static int exit_code;
  static std::string output;
};
int BeyondPipeline::exit_code = -1;
std::string BeyondPipeline::output;


std::size_t pattern_count(const std::string& path) {
  return snns::read_pattern_file(read_file(path), path).patterns.size();
}

TEST_F(BeyondPipeline, RunsAndWritesOneRowPerMethodAndDisturbance) {
  ASSERT_EQ(exit_code, 0) << output;
  const auto table = test_support::tsv_rows(read_file(out_dir + "/beyond.tsv"));
  ASSERT_EQ(table.at(0), (std::vector<std::string>{"method", "disturbance", "trials", "survived", "walked",
                                                    "mean_distance_m"}));
  const std::vector<std::string> methods{"teacher", "reflex", "paper", "dart", "reflex-dart", "reflex-dagger"};
  const std::vector<std::string> disturbances{"none",           "push 5 N s",       "push 7 N s",
                                              "rough floor 5 mm", "rough floor 1 cm", "friction 0.2"};
  ASSERT_EQ(table.size(), 1 + methods.size() * disturbances.size());
  for (std::size_t m = 0; m < methods.size(); ++m)
    for (std::size_t d = 0; d < disturbances.size(); ++d) {
      const auto& row = table[1 + m * disturbances.size() + d];
      EXPECT_EQ(row[0], methods[m]);
      EXPECT_EQ(row[1], disturbances[d]);
      EXPECT_GE(std::stoi(row[2]), 2) << "the reduced run's walks per cell";
      EXPECT_LE(std::stoi(row[3]), std::stoi(row[2]));
      EXPECT_LE(std::stoi(row[4]), std::stoi(row[3]));
    }
  const std::string md = read_file(out_dir + "/beyond.md");
  for (const char* part : {"| disturbance | half-ellipse teacher | reflex teacher | paper nets | DART nets |",
                           "Surviving more often than half-ellipse teacher", "Surviving more often than reflex teacher",
                           "## Goal", "Closest to the goal", "## Discussion"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
}

TEST_F(BeyondPipeline, TheReflexMethodsNetsReadTheImuAndTheOthersDoNot) {
  ASSERT_EQ(exit_code, 0) << output;
  // 16 or 20 inputs, 10 hidden, 12 outputs, 10 contexts.
  for (const char* run : {"paper-1", "dart-2"})
    EXPECT_NE(read_file(out_dir + "/runs/" + run + "/selected.net").find("no. of units : 48\n"), std::string::npos)
        << run;
  for (const char* run : {"reflex-dart-1", "reflex-dagger-2"})
    EXPECT_NE(read_file(out_dir + "/runs/" + run + "/selected.net").find("no. of units : 52\n"), std::string::npos)
        << run;
}

TEST_F(BeyondPipeline, DartAndDaggerDataGrowByTheirLabelledWalks) {
  ASSERT_EQ(exit_code, 0) << output;
  for (const char* teacher : {"ellipse", "reflex"}) {
    const std::string t = teacher;
    EXPECT_EQ(pattern_count(out_dir + "/dart_" + t + ".pat"),
              pattern_count(out_dir + "/" + t + ".pat") + pattern_count(out_dir + "/dart_" + t + "_push.pat") +
                  pattern_count(out_dir + "/dart_" + t + "_floor.pat"));
  }
  const std::string dir = out_dir + "/runs/reflex-dagger-1";
  EXPECT_EQ(pattern_count(dir + "/round1.pat"), pattern_count(out_dir + "/dart_reflex.pat") +
                                                    pattern_count(dir + "/round1_push.pat") +
                                                    pattern_count(dir + "/round1_floor.pat"));
  EXPECT_GT(pattern_count(dir + "/round1_push.pat"), 0u);
}

TEST_F(BeyondPipeline, SelectionWalksUseOtherSeedsThanTheTable) {
  ASSERT_EQ(exit_code, 0) << output;
  std::set<std::string> selection, table;
  for (const std::string& s :
       test_support::tsv_column(read_file(out_dir + "/runs/reflex-dart-1/selection_walks.tsv"), "seed"))
    selection.insert(s);
  for (const std::string& s : test_support::tsv_column(read_file(out_dir + "/robustness.tsv"), "seed")) table.insert(s);
  ASSERT_FALSE(selection.empty());
  ASSERT_FALSE(table.empty());
  for (const std::string& s : selection) EXPECT_EQ(table.count(s), 0u) << "seed " << s << " used twice";
}

}  // namespace
