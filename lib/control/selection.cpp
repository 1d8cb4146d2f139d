#include "lib/control/selection.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <utility>

namespace control {

std::vector<ControllerStats> summarise(const std::vector<TrialResult>& results) {
  std::vector<ControllerStats> stats;
  std::map<std::pair<std::string, int>, std::size_t> index;
  for (const TrialResult& r : results) {
    const auto [it, fresh] = index.emplace(std::make_pair(r.controller, r.spec.net), stats.size());
    if (fresh) stats.push_back({r.controller, r.spec.net});
    ControllerStats& s = stats[it->second];
    ++s.trials;
    s.falls += r.summary.fell;
    s.walks += r.walks();
    s.distance_sum += r.summary.distance;
    s.min_distance = std::min(s.min_distance, r.summary.distance);
    s.max_distance = std::max(s.max_distance, r.summary.distance);
    s.rms_sum += r.phase_rms.all_deg;
    s.period_sum += r.summary.gait_period;
  }
  return stats;
}

SelectBy select_by_name(const std::string& name) {
  if (name == "distance") return SelectBy::Distance;
  if (name == "walks") return SelectBy::Walks;
  throw std::invalid_argument("selection must be distance or walks (near \"" + name + "\")");
}

int select_best(const std::vector<ControllerStats>& stats, SelectBy by) {
  if (by == SelectBy::Walks) {
    int best = -1;
    for (std::size_t i = 0; i < stats.size(); ++i) {
      const ControllerStats& s = stats[i];
      if (s.net < 0 || s.walks == 0) continue;
      const ControllerStats* b = best < 0 ? nullptr : &stats[best];
      if (!b || s.walks > b->walks || (s.walks == b->walks && s.falls < b->falls) ||
          (s.walks == b->walks && s.falls == b->falls && s.mean_distance() > b->mean_distance()))
        best = static_cast<int>(i);
    }
    return best;
  }
  int best = -1;
  double best_distance = -1e300;
  for (std::size_t i = 0; i < stats.size(); ++i)
    if (stats[i].net >= 0 && stats[i].falls == 0 && stats[i].mean_distance() > best_distance) {
      best = static_cast<int>(i);
      best_distance = stats[i].mean_distance();
    }
  return best;
}

std::string selection_tsv(const std::vector<ControllerStats>& stats, SelectBy by) {
  const int best = select_best(stats, by);
  std::string tsv = "controller\ttrials\tfalls\twalks\tmean_distance_m\tmin_distance_m\tmax_distance_m\tselected\n";
  for (std::size_t i = 0; i < stats.size(); ++i) {
    const ControllerStats& s = stats[i];
    char row[128];
    std::snprintf(row, sizeof row, "\t%d\t%d\t%d\t%.4f\t%.4f\t%.4f\t%d\n", s.trials, s.falls, s.walks,
                  s.mean_distance(), s.min_distance, s.max_distance, static_cast<int>(i) == best ? 1 : 0);
    tsv += s.controller + row;
  }
  return tsv;
}

}  // namespace control
