#pragma once
// The trained Elman net as a gait controller: each control step it builds
// the 16 inputs exactly as ode-teacher writes them (same scaling and unit
// order), runs one JE_Order step (contexts carry over between steps), maps
// the 12 outputs back to angles and clamps them to the joint limits.
#include <cstdint>
#include <optional>
#include <vector>

#include "lib/control/gaussian.h"
#include "lib/elman/order.h"
#include "lib/robot/controller.h"
#include "lib/robot/pattern_scaling.h"

namespace control {

struct NetControllerOptions {
  // Context units start from the net file's activations (as SNNS would), or
  // from this value (the paper's 0.2, the value every training epoch starts from).
  std::optional<float> context_init;
  double sensor_noise_deg = 0;  // Gaussian SD added to the measured angles the net sees
  std::uint64_t noise_seed = 1;
};

class NetController : public robot::Controller {
 public:
  // Throws std::invalid_argument unless the net has 16 inputs and 12 outputs.
  NetController(const elman::ElmanNetwork& net, const robot::RobotModel& model,
                const robot::PatternScaling& scaling, const NetControllerOptions& options);
  // Throws std::runtime_error when the net's outputs are not finite.
  robot::Angles targets(const robot::Observation& observation) override;

 private:
  const elman::ElmanNetwork& net_;
  robot::RobotModel model_;
  const robot::PatternScaling& scaling_;
  double noise_;  // rad
  Gaussian gaussian_;
  elman::JeOrderState state_;
  std::vector<float> inputs_, outputs_;
};

// Checks the shape a gait net needs; throws std::invalid_argument naming `name`.
void check_gait_net(const elman::ElmanNetwork& net, const std::string& name);

}  // namespace control
