// survival-table on a small merged walk TSV written here: the counts table,
// the Markdown's cells, p-values and goal lines (computed here on their own),
// and the one-line errors for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::run;
using test_support::tool_path;
using test_support::write_file;

struct Cell {
  const char* method;
  const char* disturbance;
  int trials, survived, walked;
  double mean_m;
};

// Listed in the order their first rows appear; the rows of all cells are
// interleaved, so no method's or disturbance's rows come together.
const Cell kCells[] = {
    {"bad", "push 7 N s", 10, 5, 5, 3.0},        {"teacher", "none", 10, 10, 10, 4.1},
    {"good", "rough floor 5 mm", 10, 10, 9, 4.0}, {"partial", "none", 10, 10, 10, 4.1},
    {"teacher", "push 7 N s", 10, 4, 4, 3.2},    {"good", "none", 10, 10, 10, 3.8},
    {"bad", "none", 10, 10, 10, 3.0},            {"teacher", "rough floor 5 mm", 10, 6, 5, 3.5},
    {"good", "push 7 N s", 10, 10, 10, 3.9},     {"bad", "rough floor 5 mm", 10, 5, 3, 2.5},
};

std::string walk_tsv() {
  std::string text = "seed\tdistance_m\tfell\tlateral_drift_m\twalks\tcondition\tcolumn\n";
  for (int row = 0; row < 10; ++row)
    for (const Cell& c : kCells) {
      if (row >= c.trials) continue;
      char distance[32];
      std::snprintf(distance, sizeof distance, "%.3f", c.mean_m + (row % 2 ? 0.25 : -0.25));
      text += std::to_string(row + 1) + "\t" + distance + "\t" + (row < c.survived ? "0" : "1") + "\t0.01\t" +
              (row < c.walked ? "1" : "0") + "\t" + c.disturbance + "\t" + c.method + "\n";
    }
  return text;
}

long double binomial(int n, int k) {
  long double c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// P(A has a or more successes) given the margins, summed table by table.
double upper_tail(int a, int na, int b, int nb) {
  const int k = a + b;
  long double p = 0;
  for (int x = a; x <= std::min(na, k); ++x)
    if (k - x <= nb) p += binomial(na, x) * binomial(nb, k - x) / binomial(na + nb, k);
  return static_cast<double>(p);
}

std::string p_text(double p) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", p);
  return p < 0.05 ? "**" + std::string(text) + "**" : text;
}

// "S/N (lo–hi %), W walk, D m" with the Wilson interval written out at z(0.975).
std::string cell_text(const Cell& c) {
  const double z = 1.959963984540054, n = c.trials, p = c.survived / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  char text[128];
  std::snprintf(text, sizeof text, "%d/%d (%ld\u2013%ld %%), %d walk, %.1f m", c.survived, c.trials,
                std::lround(100 * (centre - half)), std::lround(100 * (centre + half)), c.walked, c.mean_m);
  return text;
}

const Cell& cell(const std::string& method, const std::string& disturbance) {
  for (const Cell& c : kCells)
    if (method == c.method && disturbance == c.disturbance) return c;
  throw std::logic_error("no cell " + method + " / " + disturbance);
}

bool has_line(const std::string& text, const std::string& line) {
  return ("\n" + text + "\n").find("\n" + line + "\n") != std::string::npos;
}

class SurvivalTable : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test_support::temp_dir();
    write_file(dir + "/walks.tsv", walk_tsv());
  }
  void TearDown() override { fs::remove_all(dir); }

  test_support::RunResult table(const std::string& input, const std::string& options) {
    return run(tool_path("survival-table") + " " + input + " --tsv " + dir + "/out.tsv --md " + dir + "/out.md " +
               options);
  }

  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string dir;
};

const char* const kGoalOptions =
    "--methods teacher,good,bad,partial --label 'teacher=Half-ellipse teacher' --label 'good=Good nets' "
    "--goal 'push 7 N s,rough floor 5 mm'";

TEST_F(SurvivalTable, CountsPerMethodAndDisturbanceInTheGivenOrder) {
  const auto r = table(dir + "/walks.tsv", "--methods teacher,good,bad,partial");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir + "/out.tsv"),
            "method\tdisturbance\ttrials\tsurvived\twalked\tmean_distance_m\n"
            "teacher\tpush 7 N s\t10\t4\t4\t3.200\n"
            "teacher\tnone\t10\t10\t10\t4.100\n"
            "teacher\trough floor 5 mm\t10\t6\t5\t3.500\n"
            "good\tpush 7 N s\t10\t10\t10\t3.900\n"
            "good\tnone\t10\t10\t10\t3.800\n"
            "good\trough floor 5 mm\t10\t10\t9\t4.000\n"
            "bad\tpush 7 N s\t10\t5\t5\t3.000\n"
            "bad\tnone\t10\t10\t10\t3.000\n"
            "bad\trough floor 5 mm\t10\t5\t3\t2.500\n"
            "partial\tnone\t10\t10\t10\t4.100\n");
}

TEST_F(SurvivalTable, MethodsDefaultToTheOrderOfFirstAppearanceAndMethodsLeavesOutTheOthers) {
  auto r = run(tool_path("survival-table") + " --tsv - " + dir + "/walks.tsv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line, order;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) order += line.substr(0, line.find('\t')) + " ";
  EXPECT_EQ(order, "bad bad bad teacher teacher teacher good good good partial ");
  r = run(tool_path("survival-table") + " --tsv - --methods partial,teacher " + dir + "/walks.tsv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "method\tdisturbance\ttrials\tsurvived\twalked\tmean_distance_m\n"
            "partial\tnone\t10\t10\t10\t4.100\n"
            "teacher\tpush 7 N s\t10\t4\t4\t3.200\n"
            "teacher\tnone\t10\t10\t10\t4.100\n"
            "teacher\trough floor 5 mm\t10\t6\t5\t3.500\n");
}

TEST_F(SurvivalTable, MarkdownCellsAreWilsonIntervalsWalksAndDistance) {
  const auto r = table(dir + "/walks.tsv", kGoalOptions);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = read_file(dir + "/out.md");
  EXPECT_TRUE(has_line(md, "| disturbance | Half-ellipse teacher | Good nets | bad | partial |")) << md;
  for (const std::string d : {"push 7 N s", "rough floor 5 mm"})
    EXPECT_TRUE(has_line(md, "| " + d + " | " + cell_text(cell("teacher", d)) + " | " + cell_text(cell("good", d)) +
                             " | " + cell_text(cell("bad", d)) + " | \u2014 |"))
        << md;
  EXPECT_TRUE(has_line(md, "| none | 10/10 (72\u2013100 %), 10 walk, 4.1 m | 10/10 (72\u2013100 %), 10 walk, 3.8 m | "
                           "10/10 (72\u2013100 %), 10 walk, 3.0 m | 10/10 (72\u2013100 %), 10 walk, 4.1 m |"))
      << md;
  EXPECT_TRUE(has_line(md, "| push 7 N s | 4/10 (17\u201369 %), 4 walk, 3.2 m | 10/10 (72\u2013100 %), 10 walk, 3.9 m | "
                           "5/10 (24\u201376 %), 5 walk, 3.0 m | \u2014 |"))
      << md;
}

TEST_F(SurvivalTable, FisherTablesAgainstTheBaselineAndAnother) {
  const auto r = table(dir + "/walks.tsv", std::string(kGoalOptions) + " --also-against bad");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = read_file(dir + "/out.md");
  EXPECT_TRUE(has_line(md, "## Surviving more often than Half-ellipse teacher")) << md;
  EXPECT_TRUE(has_line(md, "| disturbance | Good nets | bad | partial |")) << md;
  EXPECT_TRUE(has_line(md, "| none | 1 | 1 | 1 |")) << md;
  EXPECT_TRUE(has_line(md, "| push 7 N s | " + p_text(upper_tail(10, 10, 4, 10)) + " | " +
                               p_text(upper_tail(5, 10, 4, 10)) + " | \u2014 |"))
      << md;
  EXPECT_TRUE(has_line(md, "| rough floor 5 mm | " + p_text(upper_tail(10, 10, 6, 10)) + " | " +
                               p_text(upper_tail(5, 10, 6, 10)) + " | \u2014 |"))
      << md;
  // 10 of 10 against 4 of 10: one table of C(20, 10) = 184756 ways has 1001.
  EXPECT_TRUE(has_line(md, "| push 7 N s | **0.00542** | 0.5 | \u2014 |")) << md;
  EXPECT_TRUE(has_line(md, "## Surviving more often than bad")) << md;
  EXPECT_TRUE(has_line(md, "| disturbance | Half-ellipse teacher | Good nets | partial |")) << md;
  EXPECT_TRUE(has_line(md, "| rough floor 5 mm | " + p_text(upper_tail(6, 10, 5, 10)) + " | " +
                               p_text(upper_tail(10, 10, 5, 10)) + " | \u2014 |"))
      << md;
}

TEST_F(SurvivalTable, GoalNamesWhatEachMethodMissesAndTheClosest) {
  const auto r = table(dir + "/walks.tsv", kGoalOptions);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = read_file(dir + "/out.md");
  EXPECT_TRUE(has_line(md, "## Goal")) << md;
  EXPECT_TRUE(has_line(md, "- Good nets: meets the goal (6 of 6 parts).")) << md;
  char p_push[16], p_rough[16], p_good[16];
  std::snprintf(p_push, sizeof p_push, "%.3g", upper_tail(5, 10, 4, 10));
  std::snprintf(p_rough, sizeof p_rough, "%.3g", upper_tail(5, 10, 6, 10));
  std::snprintf(p_good, sizeof p_good, "%.3g", upper_tail(10, 10, 6, 10));
  EXPECT_TRUE(has_line(md, std::string("- bad: misses 4 of 6 parts: survival in rough floor 5 mm: 5/10 vs 6/10; "
                                       "push 7 N s: 5/10 vs 4/10, p = ") + p_push +
                               "; rough floor 5 mm: 5/10 vs 6/10, p = " + p_rough +
                               "; pace in none: 3.00 m vs 0.9 \u00d7 4.10 m."))
      << md;
  EXPECT_TRUE(has_line(md, "- partial: meets every part checked (2 of 2); not checked: push 7 N s (no walks of "
                           "partial), rough floor 5 mm (no walks of partial)."))
      << md;
  EXPECT_TRUE(has_line(md, std::string("Closest to the goal: Good nets (0 parts missed, largest p in the goal's "
                                       "disturbances ") + p_good + ")."))
      << md;
  EXPECT_EQ(md.find("- Half-ellipse teacher:"), std::string::npos) << md;
}

TEST_F(SurvivalTable, TheAlsoAgainstMethodIsNotJudged) {
  const auto r = table(dir + "/walks.tsv", std::string(kGoalOptions) + " --also-against good");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = read_file(dir + "/out.md");
  EXPECT_EQ(md.find("- Good nets:"), std::string::npos) << md;
  EXPECT_TRUE(has_line(md, "Closest to the goal: partial (0 parts missed, no goal disturbance tested).")) << md;
}

TEST_F(SurvivalTable, StdoutTakesEitherOutput) {
  const auto tsv = run(tool_path("survival-table") + " --tsv - --methods teacher,good,bad,partial < " + dir + "/walks.tsv");
  ASSERT_EQ(tsv.exit_code, 0) << tsv.err;
  ASSERT_EQ(table(dir + "/walks.tsv", kGoalOptions).exit_code, 0);
  EXPECT_EQ(tsv.out, read_file(dir + "/out.tsv"));
  const auto md = run(tool_path("survival-table") + " --md - " + kGoalOptions + " " + dir + "/walks.tsv");
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_EQ(md.out, read_file(dir + "/out.md"));
}

// Bad input: one line naming the file and line, exit 1, no output file left.
struct BadInput {
  const char* name;
  std::string text;
  std::string message;  // after "PATH:"
};

TEST_F(SurvivalTable, BadInputIsOneLineAndWritesNothing) {
  const std::string head = "condition\tcolumn\tfell\twalks\tdistance_m\n";
  const std::vector<BadInput> cases = {
      {"no-walks-column.tsv", "condition\tcolumn\tfell\tdistance_m\nnone\tteacher\t0\t4.4\n",
       "1: no column \"walks\" in the header (near \"condition\\tcolumn\\tfell\\tdistance_m\")"},
      {"fell-2.tsv", head + "none\tteacher\t0\t1\t4.4\nnone\tteacher\t2\t1\t4.4\n", "3: fell must be 0 or 1 (near \"2\")"},
      {"walks-yes.tsv", head + "none\tteacher\t0\tyes\t4.4\n", "2: walks must be 0 or 1 (near \"yes\")"},
      {"distance-comma.tsv", head + "none\tteacher\t0\t1\t4,4\n", "2: distance_m is not a number (near \"4,4\")"},
      {"distance-nan.tsv", head + "none\tteacher\t0\t1\tnan\n", "2: distance_m is not a number (near \"nan\")"},
      {"short-row.tsv", head + "none\tteacher\t0\t1\t4.4\nnone\tteacher\t0\t1\n",
       "3: 4 fields where the header has 5 (near \"none\\tteacher\\t0\\t1\")"},
      {"no-rows.tsv", head, "1: a header and no walks"},
  };
  for (const BadInput& c : cases) {
    const std::string path = dir + "/" + c.name;
    write_file(path, c.text);
    const auto r = table(path, "");
    EXPECT_EQ(r.exit_code, 1) << c.name;
    EXPECT_EQ(r.err, path + ":" + c.message + "\n") << c.name;
    EXPECT_EQ(r.out, "") << c.name;
    EXPECT_FALSE(fs::exists(dir + "/out.tsv")) << c.name;
    EXPECT_FALSE(fs::exists(dir + "/out.md")) << c.name;
  }
  EXPECT_EQ(files().size(), cases.size() + 1);  // the inputs only: no temporary file left
}

TEST_F(SurvivalTable, OptionsNamingNoMethodOrDisturbanceWriteNothing) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--methods teacher,nobody", "survival-table: no walks of method \"nobody\"\n"},
      {"--baseline nobody", "survival-table: the baseline \"nobody\" is not one of the methods shown\n"},
      {"--also-against nobody",
       "survival-table: the method to test against \"nobody\" is not one of the methods shown\n"},
      {"--also-against teacher", "survival-table: the method to test against \"teacher\" has its table already\n"},
      {"--also-against bad --also-against bad",
       "survival-table: the method to test against \"bad\" has its table already\n"},
      {"--goal 'push 9 N s'", "survival-table: the goal's disturbance \"push 9 N s\" has no walks\n"},
      {"--label nobody=Nobody", "survival-table: a label for method \"nobody\", which has no walks\n"},
      {"--methods teacher,,bad",
       "survival-table: --methods: an empty name in the list \"teacher,,bad\" (see survival-table --help)\n"},
  };
  for (const auto& [options, message] : cases) {
    const auto r = table(dir + "/walks.tsv", options);
    EXPECT_EQ(r.exit_code, 1) << options;
    EXPECT_EQ(r.err, message) << options;
    EXPECT_EQ(files(), std::vector<std::string>{"walks.tsv"}) << options;
  }
}

// --counts-md: the counts alone, robustness.sh's table, each cell
// "S/N (W/N), D m" from the cells written above.
TEST_F(SurvivalTable, CountsMarkdownIsOneTableOfTheCounts) {
  const auto r = run(tool_path("survival-table") + " " + dir + "/walks.tsv --counts-md - --duration 40 --trials 10 " +
                     "--methods teacher,good --label 'teacher=half-ellipse teacher' --note 'A note.'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("Survival (no fall) and, in brackets, walking", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("; 40 s walks, at least 10 trials per column.\n\n"), std::string::npos) << r.out;
  EXPECT_TRUE(has_line(r.out, "| disturbance | half-ellipse teacher | good |")) << r.out;
  EXPECT_TRUE(has_line(r.out, "| push 7 N s | 4/10 (4/10), 3.2 m | 10/10 (10/10), 3.9 m |")) << r.out;
  EXPECT_TRUE(has_line(r.out, "| rough floor 5 mm | 6/10 (5/10), 3.5 m | 10/10 (9/10), 4.0 m |")) << r.out;
  EXPECT_NE(r.out.find("|\n\nA note.\n"), std::string::npos) << r.out;
  const auto missing = run(tool_path("survival-table") + " " + dir + "/walks.tsv --counts-md - --duration 40");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("--trials"), std::string::npos) << missing.err;
}

// --agreement A,B: both methods' counts per disturbance and the two-sided
// Fisher test, here against the sum over every table no more probable.
TEST_F(SurvivalTable, AgreementComparesTwoMethodsWithTheTwoSidedFisherTest) {
  const auto r = run(tool_path("survival-table") + " " + dir + "/walks.tsv --agreement teacher,bad --tsv -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto two_sided = [](int a, int na, int b, int nb) {
    const int k = a + b;
    auto prob = [&](int x) { return binomial(na, x) * binomial(nb, k - x) / binomial(na + nb, k); };
    const long double observed = prob(a);
    long double p = 0;
    for (int x = std::max(0, k - nb); x <= std::min(na, k); ++x)
      if (prob(x) <= observed * (1 + 1e-7L)) p += prob(x);
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", static_cast<double>(std::min<long double>(p, 1)));
    return std::string(text);
  };
  EXPECT_EQ(r.out, "condition\tteacher\tteacher_m\tbad\tbad_m\tfisher_p\n"
                   "push 7 N s\t4/10\t3.20\t5/10\t3.00\t" + two_sided(4, 10, 5, 10) + "\n"
                   "none\t10/10\t4.10\t10/10\t3.00\t1.000\n"
                   "rough floor 5 mm\t6/10\t3.50\t5/10\t2.50\t" + two_sided(6, 10, 5, 10) + "\n");
}

// Several walk tables are pooled, as one.
TEST_F(SurvivalTable, SeveralInputsArePooled) {
  const std::string text = walk_tsv();
  const std::size_t half = text.find('\n', text.size() / 2) + 1;
  write_file(dir + "/a.tsv", text.substr(0, half));
  write_file(dir + "/b.tsv", text.substr(0, text.find('\n') + 1) + text.substr(half));
  const auto whole = run(tool_path("survival-table") + " " + dir + "/walks.tsv --tsv -");
  const auto pooled = run(tool_path("survival-table") + " " + dir + "/a.tsv " + dir + "/b.tsv --tsv -");
  ASSERT_EQ(pooled.exit_code, 0) << pooled.err;
  EXPECT_EQ(pooled.out, whole.out);
}

}  // namespace
