#include "lib/control/sweep.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <set>

namespace control {
namespace {

const std::vector<std::string> kColumns = {"part",   "condition", "controller", "nets",
                                           "trials", "seed",      "duration",   "context_init"};

template <class T>
bool parse(const std::string& cell, T& value) {
  const char* end = cell.data() + cell.size();
  const auto [stop, error] = std::from_chars(cell.data(), end, value);
  return error == std::errc() && stop == end && !cell.empty();
}

template <class T>
std::string shortest(T value) {
  char text[64];
  return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

// The part's walks with the names of its nets (no text yet).
WalkRequest request_of(const SweepPart& part, WalkRequest base) {
  base.controller = part.controller;
  base.nets.clear();
  for (const std::string& path : part.nets) base.nets.push_back({path, {}});
  base.plugins.clear();
  base.trials = part.trials;
  base.setup.seed = part.seed;
  base.duration = part.duration;
  base.conditions = {part.condition};
  base.context_init = part.context_init;
  return base;
}

void check(const Sweep& sweep, const SweepPart& part, const WalkRequest& request) {
  try {
    request.validate();
  } catch (const RequestError& e) {
    throw stats::TableError(sweep.file, part.line, "part " + part.name + ": " + e.what());
  }
}

}  // namespace

void Sweep::validate() const {
  if (parts.empty()) throw stats::TableError(file, 1, "no parts");
  std::set<std::string> names;
  for (const SweepPart& part : parts) {
    std::string fields = part.name + part.condition + part.controller;
    for (const std::string& path : part.nets) fields += path;
    if (fields.find_first_of("\t\n") != std::string::npos)
      throw stats::TableError(file, part.line, "a tab or line break in a field of part " + part.name);
    if (part.name.empty()) throw stats::TableError(file, part.line, "a part without a name");
    if (!names.insert(part.name).second)
      throw stats::TableError(file, part.line, "part " + part.name + " twice", part.name);
    for (const std::string& path : part.nets)
      if (path.empty() || path.find(' ') != std::string::npos)
        throw stats::TableError(file, part.line, "part " + part.name + ": a net path with a space or none", path);
    if (part.controller != "net" && !is_teacher_name(part.controller))
      throw stats::TableError(file, part.line,
                              "no controller \"" + part.controller + "\" (net, ellipse, reflex or terrain)",
                              part.controller);
    check(*this, part, request_of(part, {}));
  }
}

Sweep read_sweep(const std::string& text, const std::string& file) {
  const stats::Table table(text, file);
  for (const std::string& name : table.header())
    if (std::find(kColumns.begin(), kColumns.end(), name) == kColumns.end())
      throw stats::TableError(file, 1, "unknown column \"" + name + "\"", name);
  std::vector<std::size_t> at;
  for (const std::string& name : kColumns) at.push_back(table.column(name));
  Sweep sweep{file, {}};
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const auto cell = [&](int c) -> const std::string& { return table.cell(r, at[c]); };
    const auto bad = [&](int c, const std::string& what) {
      return stats::TableError(file, table.line(r), kColumns[c] + " " + what, cell(c));
    };
    SweepPart part;
    part.name = cell(0);
    part.condition = cell(1);
    part.controller = cell(2);
    for (const std::string& path : stats::split(cell(3), ' '))
      if (!path.empty()) part.nets.push_back(path);
    long long trials = 0;
    if (!parse(cell(4), trials)) throw bad(4, "is not a whole number");
    if (trials > INT_MAX) trials = INT_MAX;  // refused by validate() as more walks than one run takes
    part.trials = static_cast<int>(trials);
    if (!parse(cell(5), part.seed)) throw bad(5, "is not a whole number from 0 to 2^64 - 1");
    if (!parse(cell(6), part.duration)) throw bad(6, "is not a number");
    double context = 0;
    if (cell(7) != "file") {
      if (!parse(cell(7), context)) throw bad(7, "is neither \"file\" nor a number");
      part.context_init = static_cast<float>(context);
    }
    part.line = table.line(r);
    sweep.parts.push_back(std::move(part));
  }
  sweep.validate();
  return sweep;
}

std::string write_sweep(const Sweep& sweep) {
  std::string text;
  for (const std::string& name : kColumns) text += (text.empty() ? "" : "\t") + name;
  text += "\n";
  for (const SweepPart& p : sweep.parts) {
    std::string nets;
    for (const std::string& path : p.nets) nets += (nets.empty() ? "" : " ") + path;
    text += p.name + "\t" + p.condition + "\t" + p.controller + "\t" + nets + "\t" + std::to_string(p.trials) + "\t" +
            std::to_string(p.seed) + "\t" + shortest(p.duration) + "\t" +
            (p.context_init ? shortest(*p.context_init) : "file") + "\n";
  }
  return text;
}

std::vector<WalkRequest> part_requests(const Sweep& sweep, const WalkRequest& base, const NetReader& read,
                                       const std::string& only) {
  std::vector<WalkRequest> requests;
  for (const SweepPart& part : sweep.parts) {
    if (!only.empty() && part.name != only) continue;
    requests.push_back(request_of(part, base));
    check(sweep, part, requests.back());
    for (NetText& net : requests.back().nets) net.text = read(net.name);
  }
  if (requests.empty()) throw RequestError("no part \"" + only + "\" in " + sweep.file);
  return requests;
}

SweepReport run_parts(const std::vector<WalkRequest>& parts, const std::function<void(std::size_t)>& on_trial_done) {
  SweepReport sweep{trials_tsv_header(), {}};
  std::size_t before = 0;  // walks of the parts run so far
  for (const WalkRequest& part : parts) {
    const WalkReport report = run_request(part, [&](std::size_t done) {
      if (on_trial_done) on_trial_done(before + done);
    });
    before += report.results.size();
    for (const TrialResult& r : report.results) sweep.trials_tsv += trials_tsv_row(r);
    if (parts.size() > 1) sweep.text += "under " + part.conditions.front() + ":\n";
    sweep.text += report.text();
  }
  return sweep;
}

}  // namespace control
