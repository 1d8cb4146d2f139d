#include "lib/control/net_gait_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace control {

void check_gait_net(const elman::ElmanNetwork& net, const std::string& name) {
  if (net.inputs.size() != kGaitInputs || net.outputs.size() != kGaitOutputs)
    throw std::invalid_argument(name + ": a gait net needs " + std::to_string(kGaitInputs) + " inputs and " +
                                std::to_string(kGaitOutputs) + " outputs, this one has " +
                                std::to_string(net.inputs.size()) + " and " + std::to_string(net.outputs.size()));
}

robot::Angles decode_outputs(const GaitIo& io, const std::vector<float>& outputs, double time) {
  GaitOutputs out{};
  for (int i = 0; i < kGaitOutputs; ++i) {
    if (!std::isfinite(outputs[i]))
      throw std::runtime_error("net output " + std::to_string(i + 1) + " is not finite at t = " +
                               std::to_string(time) + " s");
    out[i] = outputs[i];
  }
  return io.decode(out);
}

NetGaitController::NetGaitController(const elman::ElmanNetwork& net, const GaitIo& io,
                                     const NetGaitControllerOptions& options)
    : net_(net),
      io_(io),
      noise_(options.sensor_noise_deg, options.noise_seed, "sensor noise"),
      state_(elman::je_order_start(net, options.context_init)),
      inputs_(kGaitInputs),
      outputs_(kGaitOutputs) {
  check_gait_net(net, "net");
}

robot::Angles NetGaitController::targets(const robot::Observation& observation) {
  const GaitInputs in = io_.encode(noise_(observation.angles), observation.bumpers);
  std::copy(in.begin(), in.end(), inputs_.begin());
  elman::je_order_step(net_, state_, inputs_.data(), outputs_.data());
  return decode_outputs(io_, outputs_, observation.time);
}

}  // namespace control
