#pragma once
// Trials summed up per controller, and the choice of the best net among
// them (ode-runner --best and --selection; paper.sh's walk-based model
// selection reads the selection table).
#include <string>
#include <vector>

#include "lib/control/trials.h"

namespace control {

struct ControllerStats {
  std::string controller;  // "ellipse" or the net's name
  int net = -1;            // index into the nets, -1 for the teacher
  int trials = 0, falls = 0, walks = 0;
  double distance_sum = 0, min_distance = 1e300, max_distance = -1e300;
  double rms_sum = 0, period_sum = 0;
  double mean_distance() const { return distance_sum / trials; }
};

// One entry per controller, in the order the results first name them.
std::vector<ControllerStats> summarise(const std::vector<TrialResult>& results);

// How a net is chosen: by distance (undisturbed walks), or by robustness
// (disturbed walks, where some trials of every net may fall).
enum class SelectBy { Distance, Walks };
// "distance" or "walks"; throws std::invalid_argument otherwise.
SelectBy select_by_name(const std::string& name);

// Distance: the net none of whose trials fell that walked farthest on
// average. Walks: the net with the most walking trials, then the fewest
// falls, then the farthest mean distance. The first of equals; an index into
// `stats`, or -1 when there is none (Distance: every net fell; Walks: no net
// walked in any trial).
int select_best(const std::vector<ControllerStats>& stats, SelectBy by = SelectBy::Distance);

// TSV: controller, trials, falls, walks, mean/min/max distance (m) and
// selected (1 for select_best's choice by `by`, else 0).
std::string selection_tsv(const std::vector<ControllerStats>& stats, SelectBy by = SelectBy::Distance);

}  // namespace control
