#pragma once
// One JE_Order step (lib/nets/order.cpp) spelled out for code generators:
// which unit is computed when, and where each link's source value comes from
// at that moment. Every exporter follows this plan, so the generated code
// repeats the forward pass's operations in the forward pass's order.
#include <string>
#include <vector>

#include "lib/nets/network.h"

namespace netexport {

// Network::from_file's checks (no dead units, no loop without a
// context, outputs feed only contexts) make every unit a step reads an input,
// a context (last step's value) or a unit computed earlier in the step.
struct Source {
  enum class Kind { Input, Context, Computed };
  Kind kind = Kind::Input;
  int index = 0;  // Input: input number; Context: context number; Computed: position in the plan
  int unit = 0;   // 0-based source unit
};

struct PlannedLink {
  Source source;
  float weight = 0;
};

struct PlannedUnit {
  int unit = 0;  // 0-based unit
  nets::ActFunc act = nets::ActFunc::Identity;
  nets::OutFunc out = nets::OutFunc::Identity;
  float bias = 0;
  std::vector<PlannedLink> links;  // in the forward pass's summation order
};

struct StepPlan {
  int unit_count = 0;
  std::vector<std::string> unit_names;   // as in the .net file, for comments
  std::vector<nets::OutFunc> input_out;  // out function of each input unit
  std::vector<int> input_units;
  // Hidden units, then output units, in update order.
  std::vector<PlannedUnit> computed;
  std::vector<int> output_of;  // output k is computed[output_of[k]]
  // Context units: their new activation from the values after `computed`;
  // they are all updated together at the end of the step.
  std::vector<PlannedUnit> contexts;
  // Each context's output at reset: its out function of the file's activation.
  std::vector<float> context_reset;
};

// Throws std::runtime_error "NAME: what is wrong" for a net that cannot be
// exported: no context unit, or a weight, bias or activation that is not finite.
StepPlan plan_step(const nets::Network& net, const std::vector<std::string>& unit_names, const std::string& name);

}  // namespace netexport
