#pragma once
// The survival table of a merged walk sweep (sweep-merge: one row
// per walk, ode-runner's --summary columns plus "condition" and "column"):
// per method and disturbance the walks, how many survived (fell = 0) and
// walked (walks = 1), the mean distance; as TSV, and as Markdown with Wilson
// intervals, Fisher exact tests against a baseline and an optional goal check.
// Walks over stairs or a ramp also count as crossing it or not (the trial
// rows' "crossed": 1, 0, or NA without a flight).
#include <map>
#include <optional>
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
  // The walks' terrain has a flight (stairs or a ramp): their crossed is 0
  // or 1, not NA (or no column); `crossed` counts the 1s.
  bool has_flight = false;
  int crossed = 0;  // did not fall and got the whole robot past the flight
};

struct Walks {
  std::vector<std::string> methods;       // the "column" values, in order of first appearance
  std::vector<std::string> disturbances;  // the "condition" values, in order of first appearance
  std::map<std::pair<std::string, std::string>, Counts> cells;  // (method, disturbance)

  // Null when the method has no walks in that disturbance.
  const Counts* find(const std::string& method, const std::string& disturbance) const;
  // Some method's walks in it have a flight.
  bool has_flight(const std::string& disturbance) const;
};

// Reads a merged walk table (a header row naming at least condition, column,
// fell, walks and distance_m, and optionally crossed; other columns are
// ignored; rows in any order). Throws TableError ("FILE:LINE: what is wrong
// (near "text")") for a missing or repeated column, an empty condition or
// column, fell or walks other than 0 or 1, crossed other than 0, 1 or NA, NA
// in some walks of a (method, disturbance) and not in others, crossed 1 for
// a walk that fell, a distance that is not a finite number, or no rows.
Walks read_walks(const Table& table);
// The same, added to `walks` (tables of several sweeps pooled).
void add_walks(const Table& table, Walks& walks);

// What a goal requirement counts in a cell.
enum class Measure { Survived, Crossed };

// At least `at_least` walks of a judged method survived (or crossed) in one
// disturbance: "survived:DISTURBANCE>=N" or "crossed:DISTURBANCE>=N".
struct Requirement {
  Measure measure = Measure::Survived;
  std::string disturbance;
  int at_least = 0;  // walks, not a share: the goals are "36 of 40"
};

// The goal as requirements that each judged method (every one shown but the
// baseline and the also_against methods) meets or misses. Each field is
// one requirement at most, each of `require` one.
struct GoalOptions {
  std::vector<Requirement> require;
  // Surviving at least as often as this method in every disturbance both
  // have walks in, and crossing at least as often where it has a flight
  // (rates, so that columns of other sizes compare fairly); empty: none.
  std::string at_least_as;
  // A one-sided Fisher p < 0.05 against the baseline and every also_against
  // method in at least `significant` of the disturbances `significant_in`,
  // by crossed where the disturbance has a flight, else by survived; 0: none.
  int significant = 0;
  std::vector<std::string> significant_in;
  // The mean distance in "none" at least this share of the baseline's (the
  // undisturbed pace); nullopt: none.
  std::optional<double> pace;

  bool empty() const { return require.empty() && at_least_as.empty() && significant == 0 && !pace; }
};

struct TableOptions {
  std::vector<std::string> methods;          // shown, in this order; empty: all, in order of first appearance
  std::map<std::string, std::string> labels;  // method -> display name in the Markdown
  std::string baseline = "teacher";
  std::vector<std::string> also_against;  // more methods to test every other one against
  std::vector<std::string> goal;          // disturbances of the goal check; empty: no goal section
  GoalOptions requirements;  // the goal as requirements instead (not with `goal`); empty: none
};

// "crossed:stairs 4 cm>=36" -> {Crossed, "stairs 4 cm", 36}; throws
// std::invalid_argument naming the text for any other form.
Requirement parse_requirement(const std::string& text);

// "a,b,c" -> {"a", "b", "c"}; throws std::invalid_argument naming the list
// for an empty list or an empty or repeated item.
std::vector<std::string> parse_list(const std::string& text);
// "name=Display text" -> {"name", "Display text"}; throws std::invalid_argument.
std::pair<std::string, std::string> parse_label(const std::string& text);

// One row per (method, disturbance) with walks: method, disturbance, trials,
// survived, walked, mean_distance_m (%.3f), and when some shown walks have a
// flight crossed (the count, NA for walks without one: a table of mixed
// columns reads as one in R; without flights no column, so tables from
// before it are unchanged); methods in the shown order, disturbances in
// order of first appearance. Throws std::invalid_argument when
// options.methods names a method without walks.
std::string survival_tsv(const Walks& walks, const TableOptions& options);

// The Markdown report (see survival-table --help). Throws
// std::invalid_argument when an option names a method that is not shown, a
// label a method without walks, the goal a disturbance without walks, a
// crossed requirement one without a flight, both goals are given, or a
// requirement cannot be judged (--significant more than its disturbances,
// a pace without "none" or not in (0, 1]).
std::string survival_markdown(const Walks& walks, const TableOptions& options);

// What the counts table says about its walks.
struct CountsCaption {
  double walk_seconds = 0;  // each walk's gait seconds
  int trials = 0;           // the fewest trials of a method in a disturbance
  std::string note;         // a line after the table; empty: none
};

// The counts alone, as Markdown (samples/robustness.sh's table): a row per
// disturbance, a column per method shown, "S/N (W/N), D m" (survived, walked,
// mean distance), then ", C/N crossed" over a flight, or "—" without walks. Throws std::invalid_argument for a
// method without walks or a label of one.
std::string counts_markdown(const Walks& walks, const TableOptions& options, const CountsCaption& caption);

// Two methods' survival side by side per disturbance, as TSV: condition, A
// ("S/N"), A_m (mean distance, %.2f), B, B_m, fisher_p (two-sided Fisher
// exact test, %.3f); NA where one has no walks. Throws std::invalid_argument
// for a method without walks or A = B.
std::string agreement_tsv(const Walks& walks, const std::string& a, const std::string& b);

}  // namespace stats
