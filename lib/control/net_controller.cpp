#include "lib/control/net_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace control {

void check_gait_net(const elman::ElmanNetwork& net, const std::string& name) {
  if (net.inputs.size() != robot::kInputUnits || net.outputs.size() != robot::kOutputUnits)
    throw std::invalid_argument(name + ": a gait net needs " + std::to_string(robot::kInputUnits) + " inputs and " +
                                std::to_string(robot::kOutputUnits) + " outputs, this one has " +
                                std::to_string(net.inputs.size()) + " and " + std::to_string(net.outputs.size()));
}

NetController::NetController(const elman::ElmanNetwork& net, const robot::RobotModel& model,
                             const robot::PatternScaling& scaling, const NetControllerOptions& options)
    : net_(net),
      model_(model),
      scaling_(scaling),
      noise_(robot::rad(options.sensor_noise_deg)),
      gaussian_(options.noise_seed),
      state_(elman::je_order_start(net, options.context_init)),
      inputs_(robot::kInputUnits),
      outputs_(robot::kOutputUnits) {
  check_gait_net(net, "net");
  if (!(options.sensor_noise_deg >= 0)) throw std::invalid_argument("sensor noise must not be negative");
}

robot::Angles NetController::targets(const robot::Observation& observation) {
  robot::Angles measured = observation.angles;
  if (noise_ > 0)
    for (double& a : measured) a += noise_ * gaussian_();
  const robot::InputUnits in = scaling_.inputs(measured, observation.bumpers);
  std::copy(in.begin(), in.end(), inputs_.begin());
  elman::je_order_step(net_, state_, inputs_.data(), outputs_.data());
  robot::OutputUnits out{};
  for (int i = 0; i < robot::kOutputUnits; ++i) {
    if (!std::isfinite(outputs_[i]))
      throw std::runtime_error("net output " + std::to_string(i + 1) + " is not finite at t = " +
                               std::to_string(observation.time) + " s");
    out[i] = outputs_[i];
  }
  robot::Angles targets = scaling_.angles(out);
  for (int leg = 0; leg < robot::kLegs; ++leg)
    for (int j = 0; j < robot::kJointsPerLeg; ++j) {
      const robot::Range r = model_.limit(leg, j);
      double& t = targets[robot::joint_index(leg, j)];
      t = std::clamp(t, r.lo, r.hi);
    }
  return targets;
}

}  // namespace control
