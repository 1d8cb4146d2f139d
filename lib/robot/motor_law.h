#pragma once
// The paper's motor law (Eq. 5), applied every physics step: an ODE angular
// motor with target velocity -k(θ - θd) and maximum force τmax, which is
// τ = clamp(I(ω - k(θ - θd)), τmax) as ODE's motor realises it.
#include "lib/robot/robot_model.h"

namespace robot {

class Simulation;

struct MotorOptions {
  double gain = 20;        // k, 1/s
  double max_torque = 30;  // τmax, N·m
};

class MotorLaw {
 public:
  // Throws std::invalid_argument for a negative gain or torque.
  explicit MotorLaw(const MotorOptions& options);
  void set_targets(const Angles& targets) { targets_ = targets; }
  const Angles& targets() const { return targets_; }
  // Sets every motor from the measured angles.
  void apply(Simulation& sim) const;

 private:
  MotorOptions options_;
  Angles targets_{};
};

}  // namespace robot
