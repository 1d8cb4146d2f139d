#include "lib/control/selection.h"

#include <algorithm>
#include <cstdio>
#include <map>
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

int select_best(const std::vector<ControllerStats>& stats) {
  int best = -1;
  double best_distance = -1e300;
  for (std::size_t i = 0; i < stats.size(); ++i)
    if (stats[i].net >= 0 && stats[i].falls == 0 && stats[i].mean_distance() > best_distance) {
      best = static_cast<int>(i);
      best_distance = stats[i].mean_distance();
    }
  return best;
}

std::string selection_tsv(const std::vector<ControllerStats>& stats) {
  const int best = select_best(stats);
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
