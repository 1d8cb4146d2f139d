// samples/terrain.sh in its reduced form, end to end: terrain.tsv has a row
// per method and disturbance with crossed a count exactly where the
// disturbance has a flight (stairs, ramp), terrain.md its sections, the
// training data the new conditions, and the table's seeds (read from its
// trial rows) lie apart from every other range seeds.tsv records. The
// numbers are not checked: the reduced walks are too short to mean anything.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "support/test_support.h"

namespace {

using test_support::read_file;

std::string terrain_out;

class TerrainPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work = test_support::temp_dir();
    terrain_out = work + "/out";
    const auto r = test_support::run_reduced_sample("terrain.sh", terrain_out);
    exit_code = r.exit_code;
    output = r.out + r.err;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(work); }
  static std::string work;
  static int exit_code;
  static std::string output;
};
std::string TerrainPipeline::work;
int TerrainPipeline::exit_code = -1;
std::string TerrainPipeline::output;

using Rows = std::vector<std::vector<std::string>>;

using test_support::tsv_column;
using test_support::tsv_rows;

bool has_flight(const std::string& disturbance) {
  return disturbance.rfind("stairs ", 0) == 0 || disturbance.rfind("ramp ", 0) == 0;
}

TEST_F(TerrainPipeline, OneRowPerMethodAndDisturbanceCrossedWhereThereIsAFlight) {
  ASSERT_EQ(exit_code, 0) << output;
  const Rows table = tsv_rows(read_file(terrain_out + "/terrain.tsv"));
  ASSERT_EQ(table.at(0), (std::vector<std::string>{"method", "disturbance", "trials", "survived", "walked",
                                                    "mean_distance_m", "crossed"}));
  const std::vector<std::string> methods{"teacher", "reflex",      "terrain",       "paper",         "dart",
                                         "reflex-dart", "reflex-dagger", "terrain-dart", "terrain-dagger"};
  const std::vector<std::string> disturbances{
      "none",        "push 7 N s",  "rough floor 1 cm", "rough floor 2 cm", "rough floor 3 cm",
      "rough floor 5 cm", "stairs 2 cm", "stairs 4 cm", "stairs 6 cm", "ramp 5 deg",
      "ramp 10 deg", "kick 0.5 m/s", "kick 1.0 m/s",     "kick 1.5 m/s"};
  ASSERT_EQ(table.size(), 1 + methods.size() * disturbances.size());
  for (std::size_t m = 0; m < methods.size(); ++m)
    for (std::size_t d = 0; d < disturbances.size(); ++d) {
      const auto& row = table[1 + m * disturbances.size() + d];
      ASSERT_EQ(row.size(), 7u);
      EXPECT_EQ(row[0], methods[m]);
      EXPECT_EQ(row[1], disturbances[d]);
      EXPECT_GE(std::stoi(row[2]), 2) << "the reduced run's walks per cell";
      if (has_flight(disturbances[d])) {
        ASSERT_NE(row[6], "NA") << row[0] << " / " << row[1];
        EXPECT_GE(std::stoi(row[6]), 0);
        EXPECT_LE(std::stoi(row[6]), std::stoi(row[3])) << "crossed, so survived";
      } else {
        EXPECT_EQ(row[6], "NA") << row[0] << " / " << row[1];
      }
    }
  const std::string md = read_file(terrain_out + "/terrain.md");
  for (const char* part : {"| disturbance | half-ellipse teacher | reflex teacher | terrain teacher | paper nets | DART nets |",
                           "## Crossing the flight", "Surviving more often than half-ellipse teacher",
                           "Surviving more often than reflex teacher", "Crossing more often than reflex teacher",
                           "## Goal", "Best method: ", "## Seeds", "| table | 5001 | 5002 |"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
}

struct SeedRange {
  std::string purpose;
  std::uint64_t first, last;
};

TEST_F(TerrainPipeline, TheTablesSeedsAreApartFromEveryOtherRange) {
  ASSERT_EQ(exit_code, 0) << output;
  std::vector<SeedRange> ranges;
  const SeedRange* table = nullptr;
  const Rows seeds = tsv_rows(read_file(terrain_out + "/seeds.tsv"));
  ASSERT_EQ(seeds.at(0), (std::vector<std::string>{"purpose", "first", "last"}));
  for (std::size_t r = 1; r < seeds.size(); ++r) ranges.push_back({seeds[r].at(0), std::stoull(seeds[r].at(1)),
                                                                   std::stoull(seeds[r].at(2))});
  for (const SeedRange& range : ranges)
    if (range.purpose == "table") table = &range;
  ASSERT_NE(table, nullptr);
  // Seeds 1-100 are the lead's for tuning by hand: recorded, so the checks below keep the table off them.
  bool tuning = false;
  for (const SeedRange& range : ranges)
    tuning = tuning || (range.purpose.rfind("tuning", 0) == 0 && range.first == 1 && range.last >= 100);
  EXPECT_TRUE(tuning) << "seeds.tsv records no tuning range 1-100";
  auto in = [](std::uint64_t seed, const SeedRange& range) { return seed >= range.first && seed <= range.last; };
  std::set<std::uint64_t> walked;  // the table's seeds, from its trial rows
  for (const std::string& s : tsv_column(read_file(terrain_out + "/robustness.tsv"), "seed")) walked.insert(std::stoull(s));
  ASSERT_FALSE(walked.empty());
  for (std::uint64_t seed : walked) {
    EXPECT_TRUE(in(seed, *table)) << "seed " << seed << " outside the table's recorded range";
    for (const SeedRange& range : ranges) {
      if (&range != table) {
        EXPECT_FALSE(in(seed, range)) << "seed " << seed << " also in " << range.purpose;
      }
    }
  }
  for (const SeedRange& range : ranges) {
    if (&range != table) {
      EXPECT_TRUE(range.last < table->first || range.first > table->last) << range.purpose;
    }
  }
  // The selection walked the seeds recorded for it.
  const SeedRange* selection = nullptr;
  for (const SeedRange& range : ranges)
    if (range.purpose == "selection") selection = &range;
  ASSERT_NE(selection, nullptr);
  for (const char* run : {"dart-1", "reflex-dart-2", "reflex-dagger-1"})
    for (const std::string& s : tsv_column(read_file(terrain_out + "/runs/" + run + "/selection_walks.tsv"), "seed"))
      EXPECT_TRUE(in(std::stoull(s), *selection)) << run << ": seed " << s;
}

std::size_t patterns_in(const std::string& path) {
  return snns::read_pattern_file(read_file(path), path).patterns.size();
}

TEST_F(TerrainPipeline, TheTrainingDataIncludeTheNewConditions) {
  ASSERT_EQ(exit_code, 0) << output;
  for (const std::string teacher : {"ellipse", "reflex"}) {
    std::size_t sum = patterns_in(terrain_out + "/" + teacher + ".pat");
    for (const std::string condition : {"push", "floor", "stairs", "ramp", "rough", "kick"})
      sum += patterns_in(terrain_out + "/dart_" + teacher + "_" + condition + ".pat");
    EXPECT_EQ(patterns_in(terrain_out + "/dart_" + teacher + ".pat"), sum) << teacher;
  }
  EXPECT_GT(patterns_in(terrain_out + "/runs/reflex-dagger-1/round1_stairs.pat"), 0u);
  EXPECT_GT(patterns_in(terrain_out + "/runs/reflex-dagger-2/round1_kick.pat"), 0u);
  // The reflex methods' nets read the IMU: 20 inputs, 10 hidden, 12 outputs, 10 contexts.
  EXPECT_NE(read_file(terrain_out + "/runs/reflex-dagger-1/selected.net").find("no. of units : 52\n"),
            std::string::npos);
}

}  // namespace
