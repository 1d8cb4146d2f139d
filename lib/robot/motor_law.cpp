#include "lib/robot/motor_law.h"

#include <cmath>
#include <stdexcept>

#include "lib/robot/simulation.h"

namespace robot {

MotorLaw::MotorLaw(const MotorOptions& options) : options_(options) {
  if (!(options.gain >= 0) || !std::isfinite(options.gain)) throw std::invalid_argument("motor gain must not be negative");
  if (!(options.max_torque >= 0) || !std::isfinite(options.max_torque))
    throw std::invalid_argument("maximum torque must not be negative");
}

void MotorLaw::apply(Simulation& sim) const {
  const Angles measured = sim.joint_angles();
  for (int i = 0; i < kJoints; ++i)
    sim.set_motor(i, -options_.gain * (measured[i] - targets_[i]), options_.max_torque);
}

}  // namespace robot
