// survival-table on walks over stairs (the trial rows' crossed column): the
// crossed counts in the TSV and the Markdown, and the goal as requirements
// (--require, --at-least-as, --significant, --pace), each met or missed with
// its numbers, and the best method.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::run;
using test_support::tool_path;
using test_support::write_file;

struct TerrainCell {
  const char* method;
  const char* disturbance;
  int survived, crossed;  // of 10; crossed < 0: no flight (NA)
  double mean_m;
};

const int kTrials = 10;
const TerrainCell kTerrainCells[] = {
    {"teacher", "none", 10, -1, 4.0},       {"teacher", "stairs 4 cm", 6, 3, 2.0},
    {"teacher", "kick 1.0 m/s", 4, -1, 2.5}, {"reflex", "none", 10, -1, 3.8},
    {"reflex", "stairs 4 cm", 8, 5, 2.4},   {"reflex", "kick 1.0 m/s", 6, -1, 3.0},
    {"slow", "none", 10, -1, 3.0},          {"slow", "stairs 4 cm", 9, 4, 2.2},
    {"slow", "kick 1.0 m/s", 6, -1, 2.4},   {"good", "none", 10, -1, 3.9},
    {"good", "stairs 4 cm", 10, 10, 3.6},   {"good", "kick 1.0 m/s", 10, -1, 3.7},
};

std::string terrain_tsv() {
  std::string text = "seed\tcondition\tcolumn\tfell\twalks\tdistance_m\tcrossed\n";
  for (const TerrainCell& c : kTerrainCells)
    for (int row = 0; row < kTrials; ++row) {
      char distance[32];
      std::snprintf(distance, sizeof distance, "%.3f", c.mean_m + (row % 2 ? 0.1 : -0.1));
      const std::string crossed = c.crossed < 0 ? "NA" : row < c.crossed ? "1" : "0";
      text += std::to_string(row + 1) + "\t" + c.disturbance + "\t" + c.method + "\t" +
              (row < c.survived ? "0" : "1") + "\t" + (row < c.survived ? "1" : "0") + "\t" + distance + "\t" +
              crossed + "\n";
    }
  return text;
}

long double choose(int n, int k) {
  long double c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// One-sided Fisher: P(A has a or more) given the margins.
std::string p_of(int a, int na, int b, int nb) {
  const int k = a + b;
  long double p = 0;
  for (int x = a; x <= std::min(na, k); ++x)
    if (k - x <= nb) p += choose(na, x) * choose(nb, k - x) / choose(na + nb, k);
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", static_cast<double>(p));
  return text;
}

bool has(const std::string& text, const std::string& line) {
  return ("\n" + text + "\n").find("\n" + line + "\n") != std::string::npos;
}

const char* const kRequirements =
    "--methods teacher,reflex,slow,good --baseline teacher --also-against reflex "
    "--require 'crossed:stairs 4 cm>=9' --require 'survived:kick 1.0 m/s>=9' --at-least-as reflex "
    "--significant 2 --significant-in 'stairs 4 cm,kick 1.0 m/s' --pace 0.95";

class TerrainGoal : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test_support::temp_dir();
    write_file(dir + "/walks.tsv", terrain_tsv());
  }
  void TearDown() override { fs::remove_all(dir); }

  test_support::RunResult md(const std::string& options) {
    return run(tool_path("survival-table") + " " + dir + "/walks.tsv --md - " + options);
  }

  std::string dir;
};

TEST_F(TerrainGoal, TheTsvCountsCrossedWhereThereIsAFlightAndNaElsewhere) {
  const auto r = run(tool_path("survival-table") + " " + dir + "/walks.tsv --tsv - --methods good,teacher");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "method\tdisturbance\ttrials\tsurvived\twalked\tmean_distance_m\tcrossed\n"
            "good\tnone\t10\t10\t10\t3.900\tNA\n"
            "good\tstairs 4 cm\t10\t10\t10\t3.600\t10\n"
            "good\tkick 1.0 m/s\t10\t10\t10\t3.700\tNA\n"
            "teacher\tnone\t10\t10\t10\t4.000\tNA\n"
            "teacher\tstairs 4 cm\t10\t6\t6\t2.000\t3\n"
            "teacher\tkick 1.0 m/s\t10\t4\t4\t2.500\tNA\n");
}

TEST_F(TerrainGoal, WithoutAFlightShownTheTsvHasNoCrossedColumn) {
  // beyond.tsv's walks have the trial rows' crossed column, all NA: its table keeps its six columns.
  auto r = run(tool_path("survival-table") + " " + dir + "/walks.tsv --tsv - --methods good");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n') + 1), "method\tdisturbance\ttrials\tsurvived\twalked\tmean_distance_m\tcrossed\n");
  std::string flat = "condition\tcolumn\tfell\twalks\tdistance_m\tcrossed\n";
  flat += "none\tteacher\t0\t1\t4.0\tNA\nkick 1.0 m/s\tteacher\t1\t0\t1.5\tNA\n";
  write_file(dir + "/flat.tsv", flat);
  r = run(tool_path("survival-table") + " " + dir + "/flat.tsv --tsv -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "method\tdisturbance\ttrials\tsurvived\twalked\tmean_distance_m\n"
            "teacher\tnone\t1\t1\t1\t4.000\n"
            "teacher\tkick 1.0 m/s\t1\t0\t0\t1.500\n");
}

TEST_F(TerrainGoal, TheMarkdownShowsCrossingForTheFlightsRowsOnly) {
  const auto r = md("--methods teacher,reflex,good --also-against reflex");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "## Crossing the flight")) << r.out;
  EXPECT_TRUE(has(r.out, "| stairs 4 cm | 3/10 (11\u201360 %) | 5/10 (24\u201376 %) | 10/10 (72\u2013100 %) |")) << r.out;
  EXPECT_EQ(r.out.find("| kick 1.0 m/s | 4/10 (17\u201369 %) |"), std::string::npos) << r.out;
  EXPECT_TRUE(has(r.out, "## Crossing more often than teacher")) << r.out;
  EXPECT_TRUE(has(r.out, "| stairs 4 cm | " + p_of(5, 10, 3, 10) + " | **" + p_of(10, 10, 3, 10) + "** |")) << r.out;
  EXPECT_TRUE(has(r.out, "## Crossing more often than reflex")) << r.out;
  // The crossing tables have the flight's rows alone.
  const std::string crossing = r.out.substr(r.out.find("## Crossing the flight"));
  EXPECT_EQ(crossing.find("| none |"), std::string::npos) << crossing;
  const auto plain = run(tool_path("survival-table") + " " + dir + "/walks.tsv --counts-md - --duration 60 --trials 10 "
                         "--methods teacher,good");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_TRUE(has(plain.out, "| stairs 4 cm | 6/10 (6/10), 2.0 m, 3/10 crossed | 10/10 (10/10), 3.6 m, 10/10 crossed |"))
      << plain.out;
  EXPECT_TRUE(has(plain.out, "| none | 10/10 (10/10), 4.0 m | 10/10 (10/10), 3.9 m |")) << plain.out;
}

TEST_F(TerrainGoal, EachRequirementIsMetOrMissedWithItsNumbers) {
  const auto r = md(kRequirements);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "## Goal")) << r.out;
  EXPECT_EQ(r.out.find("- teacher:"), std::string::npos) << "the teachers are not judged";
  EXPECT_EQ(r.out.find("- reflex:"), std::string::npos);
  EXPECT_TRUE(has(r.out, "- good: meets 5 of 5 requirements; fell in 0 of 30 walks")) << r.out;
  EXPECT_TRUE(has(r.out, "  - met: crossed in stairs 4 cm at least 9 times: 10/10 (72\u2013100 %)")) << r.out;
  EXPECT_TRUE(has(r.out, "  - met: survived in kick 1.0 m/s at least 9 times: 10/10 (72\u2013100 %)")) << r.out;
  EXPECT_TRUE(has(r.out, "  - met: at least as often as reflex in every disturbance (survived, and crossed over a "
                         "flight): so"))
      << r.out;
  EXPECT_TRUE(has(r.out, "  - met: more often than teacher and reflex with one-sided Fisher p < 0.05 in at least 2 of "
                         "stairs 4 cm, kick 1.0 m/s: 2, stairs 4 cm (crossed 10/10, p " +
                             p_of(10, 10, 3, 10) + ", " + p_of(10, 10, 5, 10) + "); kick 1.0 m/s (survived 10/10, p " +
                             p_of(10, 10, 4, 10) + ", " + p_of(10, 10, 6, 10) + ")"))
      << r.out;
  EXPECT_TRUE(has(r.out, "  - met: undisturbed pace at least 0.95 \u00d7 teacher's: 3.90 m in none vs 0.95 \u00d7 4.00 m "
                         "= 3.80 m"))
      << r.out;
  EXPECT_TRUE(has(r.out, "- slow: meets 0 of 5 requirements; fell in 5 of 30 walks")) << r.out;
  EXPECT_TRUE(has(r.out, "  - missed: crossed in stairs 4 cm at least 9 times: 4/10 (17\u201369 %)")) << r.out;
  EXPECT_TRUE(has(r.out, "  - missed: at least as often as reflex in every disturbance (survived, and crossed over a "
                         "flight): less often: crossed in stairs 4 cm 4/10 vs 5/10"))
      << r.out;
  EXPECT_TRUE(has(r.out, "  - missed: more often than teacher and reflex with one-sided Fisher p < 0.05 in at least 2 "
                         "of stairs 4 cm, kick 1.0 m/s: 0; not in stairs 4 cm (crossed 4/10, p " +
                             p_of(4, 10, 3, 10) + ", " + p_of(4, 10, 5, 10) + "); kick 1.0 m/s (survived 6/10, p " +
                             p_of(6, 10, 4, 10) + ", " + p_of(6, 10, 6, 10) + ")"))
      << r.out;
  EXPECT_TRUE(has(r.out, "  - missed: undisturbed pace at least 0.95 \u00d7 teacher's: 3.00 m in none vs 0.95 \u00d7 "
                         "4.00 m = 3.80 m"))
      << r.out;
  EXPECT_TRUE(has(r.out, "Best method: good (meets 5 of 5 requirements, 0 falls): it reaches the goal.")) << r.out;
}

// slow and good both meet the one requirement; good fell less often.
TEST_F(TerrainGoal, OfEqualMethodsTheOneThatFellLeastIsBest) {
  const auto r = md("--methods teacher,reflex,slow,good --also-against reflex --require 'survived:none>=10'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "- slow: meets 1 of 1 requirements; fell in 5 of 30 walks")) << r.out;
  EXPECT_TRUE(has(r.out, "Best method: good (meets 1 of 1 requirements, 0 falls): it reaches the goal.")) << r.out;
  const auto missed = md("--methods teacher,reflex,slow --also-against reflex --require 'crossed:stairs 4 cm>=9'");
  ASSERT_EQ(missed.exit_code, 0) << missed.err;
  EXPECT_TRUE(has(missed.out, "Best method: slow (meets 0 of 1 requirements, 5 falls): the goal is not reached."))
      << missed.out;
}

TEST_F(TerrainGoal, BadCrossedValuesAreOneLineErrors) {
  const std::string head = "condition\tcolumn\tfell\twalks\tdistance_m\tcrossed\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "stairs 4 cm\tteacher\t0\t1\t4.4\tyes\n", "2: crossed must be 0, 1 or NA (near \"yes\")"},
      {head + "stairs 4 cm\tteacher\t1\t0\t1.4\t1\n", "2: crossed is 1 for a walk that fell (near \"1\")"},
      {head + "stairs 4 cm\tteacher\t0\t1\t4.4\t1\nstairs 4 cm\tteacher\t0\t1\t4.4\tNA\n",
       "3: crossed is NA in some walks of teacher in stairs 4 cm and not in others (near \"NA\")"},
  };
  for (const auto& [text, message] : cases) {
    write_file(dir + "/bad.tsv", text);
    const auto r = run(tool_path("survival-table") + " " + dir + "/bad.tsv --tsv " + dir + "/out.tsv");
    EXPECT_EQ(r.exit_code, 1) << message;
    EXPECT_EQ(r.err, dir + "/bad.tsv:" + message + "\n");
    EXPECT_FALSE(fs::exists(dir + "/out.tsv"));
  }
}

TEST_F(TerrainGoal, RequirementsThatCannotBeJudgedAreRefused) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--require 'crossed:kick 1.0 m/s>=9'",
       "survival-table: the requirement's disturbance \"kick 1.0 m/s\" has no flight to cross\n"},
      {"--require 'survived:stairs 9 cm>=9'",
       "survival-table: the requirement's disturbance \"stairs 9 cm\" has no walks\n"},
      {"--require 'crossed stairs 4 cm>=9'",
       "survival-table: --require: a requirement is survived:DISTURBANCE>=N or crossed:DISTURBANCE>=N, not "
       "\"crossed stairs 4 cm>=9\" (see survival-table --help)\n"},
      {"--require 'fell:none>=1'",
       "survival-table: --require: a requirement is survived:DISTURBANCE>=N or crossed:DISTURBANCE>=N, not "
       "\"fell:none>=1\" (see survival-table --help)\n"},
      {"--require 'survived:none>=many'",
       "survival-table: --require: a requirement is survived:DISTURBANCE>=N or crossed:DISTURBANCE>=N, not "
       "\"survived:none>=many\" (see survival-table --help)\n"},
      {"--significant 3 --significant-in 'none,kick 1.0 m/s'",
       "survival-table: significant in 3 of 2 disturbances\n"},
      {"--significant 1", "survival-table: --significant N and --significant-in LIST come together (see "
                          "survival-table --help)\n"},
      {"--at-least-as nobody", "survival-table: the method to match \"nobody\" is not one of the methods shown\n"},
      {"--pace 1.5", "survival-table: --pace: a share of the baseline's distance, in (0, 1] (see survival-table "
                     "--help)\n"},
      {"--pace 0.9 --goal none", "survival-table: the goal is either --goal's or the requirements (--require, ...), "
                                 "not both\n"},
  };
  for (const auto& [options, message] : cases) {
    const auto r = md(options);
    EXPECT_EQ(r.exit_code, 1) << options;
    EXPECT_EQ(r.err, message) << options;
    EXPECT_EQ(r.out, "") << options;
  }
}

}  // namespace
