#pragma once
// The trained Elman net as a gait controller: each control step it encodes
// the observation by the gait rule (gait_io.h), runs one JE_Order step
// (contexts carry over between steps) and decodes the outputs into targets.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lib/control/gait_io.h"
#include "lib/nets/order.h"
#include "lib/robot/gait_controller.h"

namespace control {

struct NetGaitControllerOptions {
  // Context units start from the net file's activations (as SNNS would), or
  // from this value (the paper's 0.2, the value every training epoch starts from).
  std::optional<float> context_init;
  double sensor_noise_deg = 0;  // Gaussian SD added to the measured angles the net sees
  // Gaussian SD on the IMU it sees (deg, and deg/s on the rates), and on
  // its accelerometer's direction (AccelNoise); none on the contact forces.
  double imu_noise_deg = 0;
  std::uint64_t noise_seed = 1;
};


class NetGaitController : public robot::GaitController {
 public:
  // Throws std::invalid_argument unless the net's inputs are a gait layout (InputLayout) and it has 12 outputs.
  NetGaitController(const nets::Network& net, const GaitIo& io, const NetGaitControllerOptions& options);
  // Throws std::runtime_error when the net's outputs are not finite.
  robot::Angles targets(const robot::Observation& observation) override;

 private:
  const nets::Network& net_;
  GaitIo io_;
  AngleNoise noise_;
  ImuNoise imu_noise_;
  AccelNoise accel_noise_;
  nets::JeOrderState state_;
  std::vector<float> inputs_, outputs_;
};

// Checks the shape a gait net needs; throws std::invalid_argument naming `name`.
void check_gait_net(const nets::Network& net, const std::string& name);

// A gait net's 12 outputs as joint targets (GaitIo::decode), for every net
// controller; throws std::runtime_error when one is not finite at `time` (s).
robot::Angles decode_outputs(const GaitIo& io, const std::vector<float>& outputs, double time);

}  // namespace control
