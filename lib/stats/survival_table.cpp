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

std::string fraction(const Counts& c) { return std::to_string(c.survived) + "/" + std::to_string(c.trials); }
double mean_distance(const Counts& c) { return c.distance_sum / c.trials; }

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
  }

  std::string text() const {
    std::string out = survival_section();
    out += fisher_section(options_.baseline);
    for (const std::string& other : options_.also_against) out += fisher_section(other);
    if (!options_.goal.empty()) out += goal_section();
    return out;
  }

 private:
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

  static std::string survival_cell(const Counts* c) {
    if (!c) return kDash;
    const Interval ci = wilson_interval(c->survived, c->trials);
    return fraction(*c) + " (" + std::to_string(std::lround(100 * ci.lo)) + "\u2013" +
           std::to_string(std::lround(100 * ci.hi)) + " %), " + std::to_string(c->walked) + " walk, " +
           format("%.1f", mean_distance(*c)) + " m";
  }

  std::string survival_section() const {
    std::string out =
        "## Survival under disturbances\n\n"
        "Each cell: the walks that survived (no fall) of all, the 95 % Wilson score interval of the survival "
        "rate in whole percent, the walks that walked (no fall and at least 90 % of the undisturbed teacher's "
        "distance) and the mean distance.\n\n";
    out += table_head("disturbance", labels(methods_));
    for (const std::string& d : walks_.disturbances) {
      out += "| " + cell_text(d) + " |";
      for (const std::string& m : methods_) out += " " + survival_cell(walks_.find(m, d)) + " |";
      out += "\n";
    }
    return out;
  }

  std::string fisher_section(const std::string& against) const {
    const std::string name = cell_text(label(against));
    std::string out = "\n## Surviving more often than " + name +
                      "\n\n"
                      "One-sided Fisher exact test: the p-value of \"the method survives more often than " +
                      name + "\" per disturbance, in bold below 0.05.\n\n";
    const std::vector<std::string> list = others(against);
    out += table_head("disturbance", labels(list));
    for (const std::string& d : walks_.disturbances) {
      out += "| " + cell_text(d) + " |";
      const Counts* base = walks_.find(against, d);
      for (const std::string& m : list) {
        const Counts* c = walks_.find(m, d);
        if (!c || !base) {
          out += std::string(" ") + kDash + " |";
          continue;
        }
        const double p = fisher_greater(c->survived, c->trials, base->survived, base->trials);
        const std::string text = format("%.3g", p);
        out += " " + (p < kLevel ? "**" + text + "**" : text) + " |";
      }
      out += "\n";
    }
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
    if (!contains(walks.methods, method)) walks.methods.push_back(method);
    if (!contains(walks.disturbances, condition)) walks.disturbances.push_back(condition);
    Counts& c = walks.cells[{method, condition}];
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

std::pair<std::string, std::string> parse_label(const std::string& text) {
  const size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw std::invalid_argument("a label is NAME=Display text, not \"" + text + "\"");
  return {text.substr(0, equals), text.substr(equals + 1)};
}

std::string survival_tsv(const Walks& walks, const TableOptions& options) {
  std::string out = "method\tdisturbance\ttrials\tsurvived\twalked\tmean_distance_m\n";
  for (const std::string& m : shown_methods(walks, options))
    for (const std::string& d : walks.disturbances)
      if (const Counts* c = walks.find(m, d))
        out += m + "\t" + d + "\t" + std::to_string(c->trials) + "\t" + std::to_string(c->survived) + "\t" +
               std::to_string(c->walked) + "\t" + format("%.3f", mean_distance(*c)) + "\n";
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
             format("%.1f", mean_distance(*c)) + " m |";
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
