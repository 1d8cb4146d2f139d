// The TSV table every tool reads: cells by column name, the one-line errors,
// the row picks and summaries tsv-select offers, and its printf-like format.
#include "lib/stats/table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "lib/stats/summary.h"
#include "lib/stats/table_format.h"

namespace {

using stats::Table;
using stats::TableError;

const char* const kLog =
    "cycle\tMSE\ttest_SSE\tkind\n"
    "1\t0.5\t\tpaper\n"
    "2\t0.25\t3.5\tnoise\n"
    "3\t0.125\t2.5\tpaper\n"
    "4\t0.0625\t2.5\tpaper\n";

std::string error_of(const std::string& text) {
  try {
    Table(text, "t.tsv");
  } catch (const TableError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Table, CellsByColumnName) {
  const Table t(kLog, "log.tsv");
  ASSERT_EQ(t.rows(), 4u);
  EXPECT_EQ(t.cell(2, t.column("MSE")), "0.125");
  EXPECT_EQ(t.line(2), 4);
  EXPECT_TRUE(t.has_column("kind"));
  EXPECT_FALSE(t.has_column("SSE"));
  try {
    t.column("SSE");
    FAIL();
  } catch (const TableError& e) {
    EXPECT_EQ(std::string(e.what()), "log.tsv:1: no column \"SSE\" in the header (near \"cycle\\tMSE\\ttest_SSE\\tkind\")");
  }
}

TEST(Table, BadTextIsOneLineNamingFileAndLine) {
  EXPECT_EQ(error_of(""), "t.tsv:1: empty file: no header");
  EXPECT_EQ(error_of("a\tb\n1\t2\n3\n"), "t.tsv:3: 1 fields where the header has 2 (near \"3\")");
  try {
    Table("a\ta\n1\t2\n", "t.tsv").column("a");
    FAIL();
  } catch (const TableError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.message(), "column \"a\" appears twice");
  }
}

TEST(Table, WhereSmallestAndColumnsKeepTheRowsLines) {
  const Table t(kLog, "log.tsv");
  const Table paper = stats::where(t, "kind", "paper");
  ASSERT_EQ(paper.rows(), 3u);
  EXPECT_EQ(paper.line(1), 4);
  // The smallest test_SSE, the first of equals, the empty cell left out.
  const Table best = stats::smallest(t, "test_SSE");
  ASSERT_EQ(best.rows(), 1u);
  EXPECT_EQ(best.cell(0, best.column("cycle")), "3");
  const Table picked = stats::columns(best, {"test_SSE", "cycle"});
  EXPECT_EQ(picked.header(), (std::vector<std::string>{"test_SSE", "cycle"}));
  EXPECT_EQ(picked.row(0), (std::vector<std::string>{"2.5", "3"}));
  EXPECT_EQ(stats::smallest(stats::where(t, "cycle", "1"), "test_SSE").rows(), 0u);
  try {
    stats::smallest(t, "kind");
    FAIL();
  } catch (const TableError& e) {
    EXPECT_EQ(std::string(e.what()), "log.tsv:2: kind is not a number (near \"paper\")");
  }
}

// Mean, sample SD and the Student-t interval, against values worked out by
// hand: 1, 2, 3, 4, 5 have mean 3, SD sqrt(2.5), t(0.975, 4) = 2.776445105.
// What make-viewer.sh relies on: every cell a number, time increasing, each
// refusal at the row's own line.
TEST(Table, NumbersAndIncreasingColumnChecked) {
  const Table good("t\tx\n0\t1.5\n0.5\t-2e3\n", "walk.tsv");
  EXPECT_NO_THROW(stats::check_numbers(good));
  EXPECT_NO_THROW(stats::check_increasing(good, "t"));
  try {
    stats::check_numbers(Table("t\tx\n0\t1\n1\tnan\n", "walk.tsv"));
    FAIL() << "a cell that is not a number was accepted";
  } catch (const TableError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.message(), "x is not a number");
  }
  try {
    stats::check_increasing(Table("t\tx\n0\t1\n1\t1\n1\t2\n", "walk.tsv"), "t");
    FAIL() << "a time that repeats was accepted";
  } catch (const TableError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.message(), "t does not increase");
  }
}

TEST(Summary, MeanSampleSdAndStudentInterval) {
  const stats::Summary s = stats::summarise({1, 2, 3, 4, 5});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(2.5));
  EXPECT_NEAR(s.hi - s.mean, 2.7764451051977987 * std::sqrt(2.5) / std::sqrt(5.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.mean - s.lo, s.hi - s.mean);
  const stats::Summary one = stats::summarise({7});
  EXPECT_EQ(one.sd, 0);
  EXPECT_EQ(one.lo, 7);
  EXPECT_THROW(stats::summarise({}), std::invalid_argument);
  const Table row = stats::summary(stats::where(Table(kLog, "log.tsv"), "kind", "paper"), {"MSE"});
  EXPECT_EQ(row.header(), (std::vector<std::string>{"n", "df", "MSE_mean", "MSE_sd", "MSE_ci_lo", "MSE_ci_hi"}));
  EXPECT_EQ(row.cell(0, 0), "3");
  EXPECT_EQ(row.cell(0, 1), "2");
  EXPECT_EQ(std::stod(row.cell(0, 2)), (0.5 + 0.125 + 0.0625) / 3);
}

TEST(TableFormat, ConversionsTakeTheCellsInOrder) {
  const Table t = stats::columns(Table(kLog, "log.tsv"), {"kind", "cycle", "MSE"});
  EXPECT_EQ(stats::format_rows(stats::where(t, "cycle", "4"), "| %s | %03d | %.2f | 100%% |\\t"),
            "| paper | 004 | 0.06 | 100% |\t\n");
  EXPECT_EQ(stats::format_rows(stats::where(t, "kind", "paper"), "%s %s %s"),
            "paper 1 0.5\npaper 3 0.125\npaper 4 0.0625\n");
  EXPECT_THROW(stats::format_rows(t, "%s %s"), std::invalid_argument);
  EXPECT_THROW(stats::format_rows(t, "%s %s %x"), std::invalid_argument);
  try {
    stats::format_rows(t, "%d %s %s");
    FAIL();
  } catch (const TableError& e) {
    EXPECT_EQ(std::string(e.what()), "log.tsv:2: kind is not a number (near \"paper\")");
  }
}

}  // namespace
