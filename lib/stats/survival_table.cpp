#include "lib/stats/survival_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "lib/stats/survival.h"
#include "lib/stats/table.h"

namespace stats {
namespace {

const char* const kDash = "\u2014";  // a cell without walks
const char* const kRequired[] = {"condition", "column", "fell", "walks", "distance_m"};
constexpr double kLevel = 0.05;  // significance of the Fisher tests
constexpr double kPace = 0.9;    // undisturbed distance the goal asks for, as a share of the baseline's

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

int count(const Counts& c, Measure m) { return m == Measure::Crossed ? c.crossed : c.survived; }
std::string fraction(const Counts& c, Measure m = Measure::Survived) {
  return std::to_string(count(c, m)) + "/" + std::to_string(c.trials);
}
double mean_distance(const Counts& c) { return c.distance_sum / c.trials; }
int falls(const Counts& c) { return c.trials - c.survived; }
const char* measure_name(Measure m) { return m == Measure::Crossed ? "crossed" : "survived"; }
// The measure of a column: crossing where there is a flight to cross.
Measure column_measure(const Walks& walks, const std::string& disturbance) {
  return walks.has_flight(disturbance) ? Measure::Crossed : Measure::Survived;
}
// a's rate of m below b's (cross-multiplied: columns of other sizes compare fairly).
bool lower_rate(const Counts& a, const Counts& b, Measure m) {
  return static_cast<long>(count(a, m)) * b.trials < static_cast<long>(count(b, m)) * a.trials;
}
double fisher(const Counts& a, const Counts& b, Measure m) {
  return fisher_greater(count(a, m), a.trials, count(b, m), b.trials);
}
std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

// "|" would end a Markdown table cell.
std::string cell_text(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

std::string table_head(const std::string& first, const std::vector<std::string>& names) {
  std::string head = "| " + first + " |", rule = "| --- |";
  for (const std::string& name : names) {
    head += " " + cell_text(name) + " |";
    rule += " --- |";
  }
  return head + "\n" + rule + "\n";
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

// The methods shown, checked against the walks.
std::vector<std::string> shown_methods(const Walks& walks, const TableOptions& options) {
  if (options.methods.empty()) return walks.methods;
  for (const std::string& m : options.methods)
    if (!contains(walks.methods, m)) throw std::invalid_argument("no walks of method \"" + m + "\"");
  return options.methods;
}

class Report {
 public:
  Report(const Walks& walks, const TableOptions& options)
      : walks_(walks), options_(options), methods_(shown_methods(walks, options)) {
    auto require_shown = [&](const std::string& method, const std::string& role) {
      if (!contains(methods_, method))
        throw std::invalid_argument(role + " \"" + method + "\" is not one of the methods shown");
    };
    require_shown(options.baseline, "the baseline");
    for (size_t i = 0; i < options.also_against.size(); ++i) {
      const std::string& m = options.also_against[i];
      require_shown(m, "the method to test against");
      if (m == options.baseline || contains({options.also_against.begin(), options.also_against.begin() + i}, m))
        throw std::invalid_argument("the method to test against \"" + m + "\" has its table already");
    }
    for (const auto& [method, label] : options.labels)
      if (!contains(walks.methods, method))
        throw std::invalid_argument("a label for method \"" + method + "\", which has no walks");
    for (const std::string& d : options.goal)
      if (!contains(walks.disturbances, d))
        throw std::invalid_argument("the goal's disturbance \"" + d + "\" has no walks");
    check_requirements();
  }

  std::string text() const {
    std::string out = survival_section();
    out += fisher_section(options_.baseline, Measure::Survived);
    for (const std::string& other : options_.also_against) out += fisher_section(other, Measure::Survived);
    if (!flights().empty()) {
      out += crossing_section();
      out += fisher_section(options_.baseline, Measure::Crossed);
      for (const std::string& other : options_.also_against) out += fisher_section(other, Measure::Crossed);
    }
    if (!options_.goal.empty()) out += goal_section();
    if (!options_.requirements.empty()) out += requirements_section();
    return out;
  }

 private:
  void check_requirements() const {
    const GoalOptions& g = options_.requirements;
    if (g.empty()) return;
    if (!options_.goal.empty())
      throw std::invalid_argument("the goal is either --goal's or the requirements (--require, ...), not both");
    auto require_walks = [&](const std::string& d, const std::string& role) {
      if (!contains(walks_.disturbances, d))
        throw std::invalid_argument(role + " \"" + d + "\" has no walks");
    };
    for (const Requirement& r : g.require) {
      require_walks(r.disturbance, "the requirement's disturbance");
      if (r.measure == Measure::Crossed && !walks_.has_flight(r.disturbance))
        throw std::invalid_argument("the requirement's disturbance \"" + r.disturbance + "\" has no flight to cross");
    }
    if (!g.at_least_as.empty() && !contains(methods_, g.at_least_as))
      throw std::invalid_argument("the method to match \"" + g.at_least_as + "\" is not one of the methods shown");
    for (const std::string& d : g.significant_in) require_walks(d, "the disturbance to be significant in");
    if (g.significant < 0 || g.significant > static_cast<int>(g.significant_in.size()))
      throw std::invalid_argument("significant in " + std::to_string(g.significant) + " of " +
                                  std::to_string(g.significant_in.size()) + " disturbances");
    if (g.pace) {
      if (!(*g.pace > 0 && *g.pace <= 1)) throw std::invalid_argument("the pace share must be in (0, 1]");
      require_walks("none", "the pace's disturbance");
    }
  }

  // The disturbances with a flight, in order.
  std::vector<std::string> flights() const {
    std::vector<std::string> list;
    for (const std::string& d : walks_.disturbances)
      if (walks_.has_flight(d)) list.push_back(d);
    return list;
  }

  std::string label(const std::string& method) const {
    const auto it = options_.labels.find(method);
    return it == options_.labels.end() ? method : it->second;
  }

  std::vector<std::string> labels(const std::vector<std::string>& methods) const {
    std::vector<std::string> names;
    for (const std::string& m : methods) names.push_back(label(m));
    return names;
  }

  std::vector<std::string> others(const std::string& against) const {
    std::vector<std::string> list;
    for (const std::string& m : methods_)
      if (m != against) list.push_back(m);
    return list;
  }

  // "(lo–hi %)": the 95 % Wilson interval of k in n, in whole percent.
  static std::string interval_text(int k, int n) {
    const Interval ci = wilson_interval(k, n);
    return "(" + std::to_string(std::lround(100 * ci.lo)) + "\u2013" + std::to_string(std::lround(100 * ci.hi)) +
           " %)";
  }

  // One row per disturbance of `rows`, a cell per method.
  template <typename Cell>
  std::string method_rows(const std::vector<std::string>& rows, Cell cell) const {
    std::string out = table_head("disturbance", labels(methods_));
    for (const std::string& d : rows) {
      out += "| " + cell_text(d) + " |";
      for (const std::string& m : methods_) out += " " + cell(walks_.find(m, d)) + " |";
      out += "\n";
    }
    return out;
  }

  static std::string survival_cell(const Counts* c) {
    if (!c) return kDash;
    return fraction(*c) + " " + interval_text(c->survived, c->trials) + ", " + std::to_string(c->walked) +
           " walk, " + format("%.1f", mean_distance(*c)) + " m";
  }

  std::string survival_section() const {
    std::string out =
        "## Survival under disturbances\n\n"
        "Each cell: the walks that survived (no fall) of all, the 95 % Wilson score interval of the survival "
        "rate in whole percent, the walks that walked (no fall and at least 90 % of the undisturbed teacher's "
        "distance) and the mean distance.\n\n";
    return out + method_rows(walks_.disturbances, survival_cell);
  }

  std::string fisher_section(const std::string& against, Measure measure) const {
    const std::string name = cell_text(label(against));
    const bool crossing = measure == Measure::Crossed;
    std::string out = std::string("\n## ") + (crossing ? "Crossing" : "Surviving") + " more often than " + name +
                      "\n\n"
                      "One-sided Fisher exact test: the p-value of \"the method " +
                      (crossing ? "crosses" : "survives") + " more often than " + name +
                      "\" per disturbance, in bold below 0.05.\n\n";
    const std::vector<std::string> list = others(against);
    out += table_head("disturbance", labels(list));
    for (const std::string& d : crossing ? flights() : walks_.disturbances) {
      out += "| " + cell_text(d) + " |";
      const Counts* base = walks_.find(against, d);
      for (const std::string& m : list) {
        const Counts* c = walks_.find(m, d);
        if (!c || !base || (crossing && !(c->has_flight && base->has_flight))) {
          out += std::string(" ") + kDash + " |";
          continue;
        }
        const double p = fisher(*c, *base, measure);
        const std::string text = format("%.3g", p);
        out += " " + (p < kLevel ? "**" + text + "**" : text) + " |";
      }
      out += "\n";
    }
    return out;
  }

  static std::string crossing_cell(const Counts* c) {
    if (!c || !c->has_flight) return kDash;
    return fraction(*c, Measure::Crossed) + " " + interval_text(c->crossed, c->trials);
  }

  std::string crossing_section() const {
    std::string out =
        "\n## Crossing the flight\n\n"
        "Each cell: the walks that crossed the stairs or ramp (no fall, and the body centre past the flight's end "
        "by the rear paws' trail, so the whole robot is back on the floor) of all, and the 95 % Wilson score "
        "interval of the crossing rate in whole percent.\n\n";
    return out + method_rows(flights(), crossing_cell);
  }

  // The methods the requirements judge and test against.
  bool judged(const std::string& method) const {
    return method != options_.baseline && !contains(options_.also_against, method);
  }
  std::vector<std::string> teachers() const {
    std::vector<std::string> list{options_.baseline};
    list.insert(list.end(), options_.also_against.begin(), options_.also_against.end());
    return list;
  }

  struct Check {
    bool met = false;
    std::string text;  // the requirement and its numbers
  };

  Check require_check(const std::string& method, const Requirement& r) const {
    const Counts* c = walks_.find(method, r.disturbance);
    Check check;
    check.text = std::string(measure_name(r.measure)) + " in " + r.disturbance + " at least " +
                 std::to_string(r.at_least) + " times: ";
    if (!c || (r.measure == Measure::Crossed && !c->has_flight)) {
      check.text += "no walks over it";
      return check;
    }
    check.met = count(*c, r.measure) >= r.at_least;
    check.text += fraction(*c, r.measure) + " " + interval_text(count(*c, r.measure), c->trials);
    return check;
  }

  Check at_least_as_check(const std::string& method) const {
    const std::string& other = options_.requirements.at_least_as;
    std::vector<std::string> lower, unchecked;
    for (const std::string& d : walks_.disturbances) {
      const Counts* c = walks_.find(method, d);
      const Counts* o = walks_.find(other, d);
      if (!c || !o) {
        unchecked.push_back(d);
        continue;
      }
      for (Measure m : {Measure::Survived, Measure::Crossed}) {
        if (m == Measure::Crossed && !(c->has_flight && o->has_flight)) continue;
        if (lower_rate(*c, *o, m))
          lower.push_back(std::string(measure_name(m)) + " in " + d + " " + fraction(*c, m) + " vs " + fraction(*o, m));
      }
    }
    Check check;
    check.met = lower.empty();
    check.text = "at least as often as " + label(other) + " in every disturbance (survived, and crossed over a "
                 "flight): " + (lower.empty() ? "so" : "less often: " + join(lower, ", "));
    if (!unchecked.empty()) check.text += "; not checked (no walks of one): " + join(unchecked, ", ");
    return check;
  }

  Check significant_check(const std::string& method) const {
    const GoalOptions& g = options_.requirements;
    std::vector<std::string> names, yes, no;
    for (const std::string& t : teachers()) names.push_back(label(t));
    for (const std::string& d : g.significant_in) {
      const Measure m = column_measure(walks_, d);
      const Counts* c = walks_.find(method, d);
      std::vector<std::string> ps;
      bool all = c != nullptr && (m == Measure::Survived || c->has_flight);
      for (const std::string& t : teachers()) {
        const Counts* base = walks_.find(t, d);
        if (!c || !base || (m == Measure::Crossed && !(c->has_flight && base->has_flight))) {
          ps.push_back(std::string("no walks of ") + (c ? label(t) : label(method)));
          all = false;
          continue;
        }
        const double p = fisher(*c, *base, m);
        ps.push_back(format("%.3g", p));
        all = all && p < kLevel;
      }
      const std::string text = d + " (" + measure_name(m) + (c ? " " + fraction(*c, m) : "") + ", p " +
                               join(ps, ", ") + ")";
      (all ? yes : no).push_back(text);
    }
    Check check;
    check.met = static_cast<int>(yes.size()) >= g.significant;
    check.text = "more often than " + join(names, " and ") + " with one-sided Fisher p < 0.05 in at least " +
                 std::to_string(g.significant) + " of " + join(g.significant_in, ", ") + ": " +
                 std::to_string(yes.size()) + (yes.empty() ? "" : ", " + join(yes, "; ")) +
                 (no.empty() ? "" : "; not in " + join(no, "; "));
    return check;
  }

  Check pace_check(const std::string& method) const {
    const double share = *options_.requirements.pace;
    const Counts* c = walks_.find(method, "none");
    const Counts* base = walks_.find(options_.baseline, "none");
    Check check;
    check.text = "undisturbed pace at least " + format("%g", share) + " \u00d7 " + label(options_.baseline) + "'s: ";
    if (!c || !base) {
      check.text += std::string("no walks of ") + (c ? label(options_.baseline) : label(method)) + " in none";
      return check;
    }
    check.met = mean_distance(*c) >= share * mean_distance(*base);
    check.text += format("%.2f", mean_distance(*c)) + " m in none vs " + format("%g", share) + " \u00d7 " +
                  format("%.2f", mean_distance(*base)) + " m = " + format("%.2f", share * mean_distance(*base)) + " m";
    return check;
  }

  std::vector<Check> checks(const std::string& method) const {
    const GoalOptions& g = options_.requirements;
    std::vector<Check> list;
    for (const Requirement& r : g.require) list.push_back(require_check(method, r));
    if (!g.at_least_as.empty()) list.push_back(at_least_as_check(method));
    if (g.significant > 0) list.push_back(significant_check(method));
    if (g.pace) list.push_back(pace_check(method));
    return list;
  }

  std::string requirements_section() const {
    std::string out =
        "\n## Goal\n\nEach method but " + join(labels(teachers()), " and ") +
        " against the goal's requirements, each met or missed with its numbers (counts of walks; Wilson "
        "intervals as above). The best method meets the most requirements; of equals, the one that fell least "
        "often over all disturbances.\n\n";
    std::string best;
    int best_met = -1, best_falls = 0, requirements = 0;
    for (const std::string& m : methods_) {
      if (!judged(m)) continue;
      const std::vector<Check> list = checks(m);
      requirements = static_cast<int>(list.size());
      int met = 0, fell = 0, walks = 0;
      for (const Check& c : list) met += c.met;
      for (const std::string& d : walks_.disturbances)
        if (const Counts* c = walks_.find(m, d)) {
          fell += falls(*c);
          walks += c->trials;
        }
      out += "- " + label(m) + ": meets " + std::to_string(met) + " of " + std::to_string(list.size()) +
             " requirements; fell in " + std::to_string(fell) + " of " + std::to_string(walks) + " walks\n";
      for (const Check& c : list) out += std::string("  - ") + (c.met ? "met" : "missed") + ": " + c.text + "\n";
      if (met > best_met || (met == best_met && fell < best_falls)) {
        best = m;
        best_met = met;
        best_falls = fell;
      }
    }
    if (best.empty()) return out + "No method other than " + join(labels(teachers()), " and ") + " to judge.\n";
    out += "\nBest method: " + label(best) + " (meets " + std::to_string(best_met) + " of " +
           std::to_string(requirements) + " requirements, " + std::to_string(best_falls) + " falls)" +
           (best_met == requirements ? ": it reaches the goal.\n" : ": the goal is not reached.\n");
    return out;
  }

  struct Verdict {
    int parts = 0;
    std::vector<std::string> failed;
    std::vector<std::string> skipped;
    double largest_p = -1;  // over the goal's disturbances; -1: none tested
  };

  Verdict judge(const std::string& method) const {
    const std::string& baseline = options_.baseline;
    Verdict v;
    auto missing = [&](const std::string& d, const Counts* c) {
      return d + " (no walks of " + label(c ? baseline : method) + ")";
    };
    for (const std::string& d : walks_.disturbances) {
      const Counts* c = walks_.find(method, d);
      const Counts* base = walks_.find(baseline, d);
      if (!c || !base) {
        v.skipped.push_back(missing(d, c));
        continue;
      }
      ++v.parts;
      // Rates, so that columns of different sizes compare fairly.
      if (static_cast<long>(c->survived) * base->trials < static_cast<long>(base->survived) * c->trials)
        v.failed.push_back("survival in " + d + ": " + fraction(*c) + " vs " + fraction(*base));
    }
    for (const std::string& d : options_.goal) {
      const Counts* c = walks_.find(method, d);
      const Counts* base = walks_.find(baseline, d);
      if (!c || !base) continue;  // listed among the skipped above
      ++v.parts;
      const double p = fisher_greater(c->survived, c->trials, base->survived, base->trials);
      v.largest_p = std::max(v.largest_p, p);
      if (!(p < kLevel))
        v.failed.push_back(d + ": " + fraction(*c) + " vs " + fraction(*base) + ", p = " + format("%.3g", p));
    }
    const Counts* c = walks_.find(method, "none");
    const Counts* base = walks_.find(baseline, "none");
    if (c && base) {
      ++v.parts;
      if (mean_distance(*c) < kPace * mean_distance(*base))
        v.failed.push_back("pace in none: " + format("%.2f", mean_distance(*c)) + " m vs 0.9 \u00d7 " +
                           format("%.2f", mean_distance(*base)) + " m");
    }
    return v;
  }

  std::string goal_section() const {
    const std::string base = label(options_.baseline);
    std::string goal_list;
    for (const std::string& d : options_.goal) goal_list += (goal_list.empty() ? "" : ", ") + d;
    std::string out = "\n## Goal\n\nA method meets the goal when it survives at least as often as " + base +
                      " in every disturbance, survives more often than " + base +
                      " with one-sided Fisher p < 0.05 in " + goal_list + ", and walks at least 0.9 \u00d7 " +
                      base + "'s mean distance in none (its undisturbed pace). A disturbance without walks of " +
                      "one of the two is not checked.\n\n";
    if (!contains(walks_.disturbances, "none"))
      out += "There is no disturbance \"none\": the pace is not checked.\n\n";
    std::string closest;
    int closest_failed = 0;
    double closest_p = 0;
    for (const std::string& m : methods_) {
      if (m == options_.baseline || contains(options_.also_against, m)) continue;
      const Verdict v = judge(m);
      const int failed = static_cast<int>(v.failed.size());
      out += "- " + label(m) + ": ";
      if (failed == 0 && v.skipped.empty()) {
        out += "meets the goal (" + std::to_string(v.parts) + " of " + std::to_string(v.parts) + " parts)";
      } else if (failed == 0) {
        out += "meets every part checked (" + std::to_string(v.parts) + " of " + std::to_string(v.parts) + ")";
      } else {
        out += "misses " + std::to_string(failed) + " of " + std::to_string(v.parts) + " parts: ";
        for (size_t i = 0; i < v.failed.size(); ++i) out += (i ? "; " : "") + v.failed[i];
      }
      if (!v.skipped.empty()) {
        out += "; not checked: ";
        for (size_t i = 0; i < v.skipped.size(); ++i) out += (i ? ", " : "") + v.skipped[i];
      }
      out += ".\n";
      // No p-value at all ranks after any p-value.
      const double p = v.largest_p < 0 ? 2 : v.largest_p;
      if (closest.empty() || failed < closest_failed || (failed == closest_failed && p < closest_p)) {
        closest = m;
        closest_failed = failed;
        closest_p = p;
      }
    }
    if (closest.empty()) return out + "No method other than the baselines to judge.\n";
    out += "\nClosest to the goal: " + label(closest) + " (" + std::to_string(closest_failed) +
           (closest_failed == 1 ? " part" : " parts") + " missed, " +
           (closest_p > 1 ? std::string("no goal disturbance tested")
                          : "largest p in the goal's disturbances " + format("%.3g", closest_p)) +
           ").\n";
    return out;
  }

  const Walks& walks_;
  const TableOptions& options_;
  const std::vector<std::string> methods_;
};

}  // namespace

bool Walks::has_flight(const std::string& disturbance) const {
  for (const std::string& m : methods)
    if (const Counts* c = find(m, disturbance); c && c->has_flight) return true;
  return false;
}

const Counts* Walks::find(const std::string& method, const std::string& disturbance) const {
  const auto it = cells.find({method, disturbance});
  return it == cells.end() ? nullptr : &it->second;
}

Walks read_walks(const Table& table) {
  Walks walks;
  add_walks(table, walks);
  return walks;
}

void add_walks(const Table& table, Walks& walks) {
  size_t index[5];
  for (int k = 0; k < 5; ++k) index[k] = table.column(kRequired[k]);
  // Without the column (tables from before it), no walk has a flight.
  const bool has_crossed = table.has_column("crossed");
  const size_t crossed_index = has_crossed ? table.column("crossed") : 0;
  if (table.rows() == 0) throw TableError(table.file(), 1, "a header and no walks");
  for (size_t r = 0; r < table.rows(); ++r) {
    const int line = table.line(r);
    const std::vector<std::string>& fields = table.row(r);
    const std::string& condition = fields[index[0]];
    const std::string& method = fields[index[1]];
    if (condition.empty()) throw TableError(table.file(), line, "empty condition");
    if (method.empty()) throw TableError(table.file(), line, "empty column (the method)");
    auto flag = [&](int k) {
      const std::string& value = fields[index[k]];
      if (value != "0" && value != "1")
        throw TableError(table.file(), line, std::string(kRequired[k]) + " must be 0 or 1", value);
      return value == "1";
    };
    const bool fell = flag(2), walked = flag(3);
    const std::string& distance_text = fields[index[4]];
    char* end = nullptr;
    const double distance = std::strtod(distance_text.c_str(), &end);
    if (distance_text.empty() || end != distance_text.c_str() + distance_text.size() || !std::isfinite(distance))
      throw TableError(table.file(), line, "distance_m is not a number", distance_text);
    const std::string crossed = has_crossed ? fields[crossed_index] : "NA";
    if (crossed != "0" && crossed != "1" && crossed != "NA")
      throw TableError(table.file(), line, "crossed must be 0, 1 or NA", crossed);
    if (crossed == "1" && fell) throw TableError(table.file(), line, "crossed is 1 for a walk that fell", crossed);
    const auto cell = walks.cells.find({method, condition});
    if (cell != walks.cells.end() && cell->second.has_flight != (crossed != "NA"))
      throw TableError(table.file(), line,
                       "crossed is NA in some walks of " + method + " in " + condition + " and not in others",
                       crossed);
    if (!contains(walks.methods, method)) walks.methods.push_back(method);
    if (!contains(walks.disturbances, condition)) walks.disturbances.push_back(condition);
    Counts& c = walks.cells[{method, condition}];
    c.has_flight = crossed != "NA";
    c.crossed += crossed == "1";
    ++c.trials;
    c.survived += !fell;
    c.walked += walked;
    c.distance_sum += distance;
  }
}

std::vector<std::string> parse_list(const std::string& text) {
  std::vector<std::string> items = split(text, ',');
  std::set<std::string> seen;
  for (const std::string& item : items) {
    if (item.empty()) throw std::invalid_argument("an empty name in the list \"" + text + "\"");
    if (!seen.insert(item).second) throw std::invalid_argument("\"" + item + "\" twice in the list \"" + text + "\"");
  }
  return items;
}

Requirement parse_requirement(const std::string& text) {
  const auto bad = [&] {
    return std::invalid_argument("a requirement is survived:DISTURBANCE>=N or crossed:DISTURBANCE>=N, not \"" +
                                 text + "\"");
  };
  const size_t colon = text.find(':'), at = text.rfind(">=");
  if (colon == std::string::npos || at == std::string::npos || at <= colon + 1) throw bad();
  Requirement r;
  const std::string measure = text.substr(0, colon), number = text.substr(at + 2);
  if (measure == "crossed") r.measure = Measure::Crossed;
  else if (measure != "survived") throw bad();
  r.disturbance = text.substr(colon + 1, at - colon - 1);
  if (number.empty() || number.size() > 6 || number.find_first_not_of("0123456789") != std::string::npos) throw bad();
  r.at_least = std::stoi(number);
  return r;
}

std::pair<std::string, std::string> parse_label(const std::string& text) {
  const size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw std::invalid_argument("a label is NAME=Display text, not \"" + text + "\"");
  return {text.substr(0, equals), text.substr(equals + 1)};
}

std::string survival_tsv(const Walks& walks, const TableOptions& options) {
  const std::vector<std::string> methods = shown_methods(walks, options);
  bool crossing = false;
  for (const std::string& m : methods)
    for (const std::string& d : walks.disturbances)
      if (const Counts* c = walks.find(m, d)) crossing = crossing || c->has_flight;
  std::string out = std::string("method\tdisturbance\ttrials\tsurvived\twalked\tmean_distance_m") +
                    (crossing ? "\tcrossed\n" : "\n");
  for (const std::string& m : methods)
    for (const std::string& d : walks.disturbances)
      if (const Counts* c = walks.find(m, d))
        out += m + "\t" + d + "\t" + std::to_string(c->trials) + "\t" + std::to_string(c->survived) + "\t" +
               std::to_string(c->walked) + "\t" + format("%.3f", mean_distance(*c)) +
               (crossing ? "\t" + (c->has_flight ? std::to_string(c->crossed) : std::string("NA")) : "") + "\n";
  return out;
}

std::string survival_markdown(const Walks& walks, const TableOptions& options) {
  return Report(walks, options).text();
}

std::string counts_markdown(const Walks& walks, const TableOptions& options, const CountsCaption& caption) {
  if (!(caption.walk_seconds > 0)) throw std::invalid_argument("the walks' duration must be positive");
  if (caption.trials < 1) throw std::invalid_argument("the trials per column must be at least 1");
  const std::vector<std::string> methods = shown_methods(walks, options);
  for (const auto& [method, label] : options.labels)
    if (!contains(walks.methods, method))
      throw std::invalid_argument("a label for method \"" + method + "\", which has no walks");
  std::string out =
      "Survival (no fall) and, in brackets, walking (no fall and at least 90% of the undisturbed teacher's\n"
      "distance), then the mean distance; " +
      format("%g", caption.walk_seconds) + " s walks, at least " + std::to_string(caption.trials) +
      " trials per column.\n\n";
  std::vector<std::string> names;
  for (const std::string& m : methods) {
    const auto it = options.labels.find(m);
    names.push_back(it == options.labels.end() ? m : it->second);
  }
  out += table_head("disturbance", names);
  for (const std::string& d : walks.disturbances) {
    out += "| " + cell_text(d) + " |";
    for (const std::string& m : methods) {
      const Counts* c = walks.find(m, d);
      if (!c) {
        out += std::string(" ") + kDash + " |";
        continue;
      }
      out += " " + fraction(*c) + " (" + std::to_string(c->walked) + "/" + std::to_string(c->trials) + "), " +
             format("%.1f", mean_distance(*c)) + " m" +
             (c->has_flight ? ", " + fraction(*c, Measure::Crossed) + " crossed" : "") + " |";
    }
    out += "\n";
  }
  if (!caption.note.empty()) out += "\n" + caption.note + "\n";
  return out;
}

std::string agreement_tsv(const Walks& walks, const std::string& a, const std::string& b) {
  for (const std::string& m : {a, b})
    if (!contains(walks.methods, m)) throw std::invalid_argument("no walks of method \"" + m + "\"");
  if (a == b) throw std::invalid_argument("method \"" + a + "\" compared with itself");
  std::string out = "condition\t" + a + "\t" + a + "_m\t" + b + "\t" + b + "_m\tfisher_p\n";
  for (const std::string& d : walks.disturbances) {
    const Counts* x = walks.find(a, d);
    const Counts* y = walks.find(b, d);
    out += d;
    for (const Counts* c : {x, y}) out += c ? "\t" + fraction(*c) + "\t" + format("%.2f", mean_distance(*c)) : "\tNA\tNA";
    out += x && y ? "\t" + format("%.3f", fisher_two_sided(x->survived, x->trials, y->survived, y->trials)) : "\tNA";
    out += "\n";
  }
  return out;
}

}  // namespace stats
