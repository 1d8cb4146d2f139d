#pragma once
// The survival table of a merged walk sweep (sweep-merge: one row
// per walk, ode-runner's --summary columns plus "condition" and "column"):
// per method and disturbance the walks, how many survived (fell = 0) and
// walked (walks = 1), the mean distance; as TSV, and as Markdown with Wilson
// intervals, Fisher exact tests against a baseline and an optional goal check.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lib/stats/table.h"

namespace stats {

struct Counts {
  int trials = 0;
  int survived = 0;  // fell == 0
  int walked = 0;    // walks == 1
  double distance_sum = 0;  // m
};

struct Walks {
  std::vector<std::string> methods;       // the "column" values, in order of first appearance
  std::vector<std::string> disturbances;  // the "condition" values, in order of first appearance
  std::map<std::pair<std::string, std::string>, Counts> cells;  // (method, disturbance)

  // Null when the method has no walks in that disturbance.
  const Counts* find(const std::string& method, const std::string& disturbance) const;
};

// Reads a merged walk table (a header row naming at least condition, column,
// fell, walks and distance_m; other columns are ignored; rows in any order).
// Throws TableError ("FILE:LINE: what is wrong (near "text")") for a
// missing or repeated column, an empty condition or column, fell or walks
// other than 0 or 1, a distance that is not a finite number, or no rows.
Walks read_walks(const Table& table);
// The same, added to `walks` (tables of several sweeps pooled).
void add_walks(const Table& table, Walks& walks);

struct TableOptions {
  std::vector<std::string> methods;          // shown, in this order; empty: all, in order of first appearance
  std::map<std::string, std::string> labels;  // method -> display name in the Markdown
  std::string baseline = "teacher";
  std::vector<std::string> also_against;  // more methods to test every other one against
  std::vector<std::string> goal;          // disturbances of the goal check; empty: no goal section
};

// "a,b,c" -> {"a", "b", "c"}; throws std::invalid_argument naming the list
// for an empty list or an empty or repeated item.
std::vector<std::string> parse_list(const std::string& text);
// "name=Display text" -> {"name", "Display text"}; throws std::invalid_argument.
std::pair<std::string, std::string> parse_label(const std::string& text);

// One row per (method, disturbance) with walks: method, disturbance, trials,
// survived, walked, mean_distance_m (%.3f); methods in the shown order,
// disturbances in order of first appearance. Throws std::invalid_argument
// when options.methods names a method without walks.
std::string survival_tsv(const Walks& walks, const TableOptions& options);

// The Markdown report (see survival-table --help). Throws
// std::invalid_argument when an option names a method that is not shown, a
// label a method without walks, or the goal a disturbance without walks.
std::string survival_markdown(const Walks& walks, const TableOptions& options);

// What the counts table says about its walks.
struct CountsCaption {
  double walk_seconds = 0;  // each walk's gait seconds
  int trials = 0;           // the fewest trials of a method in a disturbance
  std::string note;         // a line after the table; empty: none
};

// The counts alone, as Markdown (samples/robustness.sh's table): a row per
// disturbance, a column per method shown, "S/N (W/N), D m" (survived, walked,
// mean distance) or "—" without walks. Throws std::invalid_argument for a
// method without walks or a label of one.
std::string counts_markdown(const Walks& walks, const TableOptions& options, const CountsCaption& caption);

// Two methods' survival side by side per disturbance, as TSV: condition, A
// ("S/N"), A_m (mean distance, %.2f), B, B_m, fisher_p (two-sided Fisher
// exact test, %.3f); NA where one has no walks. Throws std::invalid_argument
// for a method without walks or A = B.
std::string agreement_tsv(const Walks& walks, const std::string& a, const std::string& b);

}  // namespace stats
