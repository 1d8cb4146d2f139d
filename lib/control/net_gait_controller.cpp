#include "lib/control/net_gait_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace control {

void check_gait_net(const nets::Network& net, const std::string& name) {
  const int inputs = static_cast<int>(net.inputs.size());
  if (net.outputs.size() != kGaitOutputs)
    throw std::invalid_argument(name + ": a gait net needs " + std::to_string(kGaitOutputs) +
                                " outputs, this one has " + std::to_string(net.outputs.size()));
  InputLayout::for_inputs(inputs, name);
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

NetGaitController::NetGaitController(const nets::Network& net, const GaitIo& io,
                                     const NetGaitControllerOptions& options)
    : net_(net),
      io_(io),
      noise_(options.sensor_noise_deg, options.noise_seed, "sensor noise"),
      imu_noise_(options.imu_noise_deg, options.noise_seed, "IMU noise"),
      accel_noise_(options.imu_noise_deg, io.gravity(), options.noise_seed, "IMU noise"),
      state_(nets::je_order_start(net, options.context_init)),
      inputs_(io.inputs()),
      outputs_(kGaitOutputs) {
  check_gait_net(net, "net");
  if (net.inputs.size() != inputs_.size())
    throw std::invalid_argument("net: " + std::to_string(net.inputs.size()) + " inputs, but the gait rule gives " +
                                std::to_string(inputs_.size()));
}

robot::Angles NetGaitController::targets(const robot::Observation& observation) {
  SensorReading reading = sensor_reading(observation);
  reading.angles = noise_(reading.angles);
  reading.imu = imu_noise_(reading.imu);
  if (io_.layout().has("accel")) reading.acceleration = accel_noise_(reading.acceleration);
  const GaitInputs in = io_.encode(reading);
  std::copy(in.begin(), in.end(), inputs_.begin());
  nets::je_order_step(net_, state_, inputs_.data(), outputs_.data());
  return decode_outputs(io_, outputs_, observation.time);
}

}  // namespace control
