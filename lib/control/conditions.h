#pragma once
// The named disturbances of the robustness tables, one list for every
// experiment (samples/robustness.sh, beyond.sh's selection walks,
// bench/physics_agreement.sh): ode-runner --condition LABEL walks under one,
// --list-conditions prints them. A new condition is a line in conditions.cpp.
#include <string>
#include <vector>

#include "lib/control/disturbances.h"

namespace control {

// Which table a condition belongs to: samples/robustness.sh's (the
// paper's nets against their teacher) or samples/terrain.sh's (issue 23:
// stairs, ramps, higher rough floors, kicks).
enum class ConditionTable { Robustness, Terrain };

struct Condition {
  std::string label;  // e.g. "push 5 N s": the table's row name
  Disturbances disturbances;
  bool quick = false;  // one of the short list (a quick table)
  ConditionTable table = ConditionTable::Robustness;
};

// Every condition, in table order ("none" first, then the robustness
// table's, then the terrain table's).
const std::vector<Condition>& conditions();

// The labels of a list: "all", "quick", "robustness" or "terrain"; throws
// std::invalid_argument naming `list` otherwise.
std::vector<std::string> condition_labels(const std::string& list);

// The condition of `label`; throws std::invalid_argument naming the label.
const Condition& condition_named(const std::string& label);

}  // namespace control
