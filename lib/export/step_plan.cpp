#include "lib/export/step_plan.h"

#include <cmath>
#include <stdexcept>

namespace netexport {
namespace {

void check_finite(float v, const std::string& what, const std::string& name) {
  if (!std::isfinite(v)) throw std::runtime_error(name + ": " + what + " is not finite: cannot export");
}

}  // namespace

StepPlan plan_step(const nets::Network& net, const std::vector<std::string>& unit_names, const std::string& name) {
  if (net.contexts.empty()) throw std::runtime_error(name + ": no context units: elman-export needs a recurrent net");
  StepPlan plan;
  plan.unit_count = net.unit_count;
  plan.unit_names = unit_names;
  plan.input_units = net.inputs;
  for (int u : net.inputs) plan.input_out.push_back(net.out_func[u]);
  const nets::NetState loaded = net.loaded_state();

  // Where each unit's output is read from while the step runs; -1: not yet.
  std::vector<Source> where(net.unit_count, {Source::Kind::Input, -1, 0});
  for (size_t k = 0; k < net.inputs.size(); ++k) where[net.inputs[k]] = {Source::Kind::Input, static_cast<int>(k), net.inputs[k]};
  for (size_t k = 0; k < net.contexts.size(); ++k)
    where[net.contexts[k]] = {Source::Kind::Context, static_cast<int>(k), net.contexts[k]};

  auto planned = [&](int u) {
    const std::string unit_text = "unit " + std::to_string(u + 1);
    PlannedUnit p;
    p.unit = u;
    p.act = net.act_func[u];
    p.out = net.out_func[u];
    p.bias = net.bias[u];
    check_finite(p.bias, unit_text + " bias", name);
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) {
      const Source& s = where[net.link_src[l]];
      if (s.index < 0)
        throw std::logic_error(name + ": unit " + std::to_string(u + 1) + " reads unit " +
                               std::to_string(net.link_src[l] + 1) + " before the step computes it");
      check_finite(net.weight[l], unit_text + " link weight from unit " + std::to_string(net.link_src[l] + 1), name);
      p.links.push_back({s, net.weight[l]});
    }
    return p;
  };
  auto compute = [&](int u) {
    plan.computed.push_back(planned(u));
    where[u] = {Source::Kind::Computed, static_cast<int>(plan.computed.size()) - 1, u};
  };
  for (int u : net.hidden) compute(u);
  for (int u : net.outputs) {
    compute(u);
    plan.output_of.push_back(static_cast<int>(plan.computed.size()) - 1);
  }
  for (int c : net.contexts) {
    plan.contexts.push_back(planned(c));
    check_finite(loaded.out[c], "context unit " + std::to_string(c + 1) + " activation", name);
    plan.context_reset.push_back(loaded.out[c]);
  }
  return plan;
}

}  // namespace netexport
