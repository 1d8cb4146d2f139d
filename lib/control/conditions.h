#pragma once
// The named disturbances of the robustness tables, one list for every
// experiment (samples/robustness.sh, beyond.sh's selection walks,
// bench/physics_agreement.sh): ode-runner --condition LABEL walks under one,
// --list-conditions prints them. A new condition is a line in conditions.cpp.
#include <string>
#include <vector>

#include "lib/control/disturbances.h"

namespace control {

struct Condition {
  std::string label;  // e.g. "push 5 N s": the table's row name
  Disturbances disturbances;
  bool quick = false;  // one of the short list (a quick table)
};

// Every condition, in table order ("none" first).
const std::vector<Condition>& conditions();

// The condition of `label`; throws std::invalid_argument naming the label.
const Condition& condition_named(const std::string& label);

}  // namespace control
