#pragma once
// Angles and bumpers as network units, shared by the teacher's pattern files
// and the network controller. Each angle maps linearly from
// [lo - m R, hi + m R] to [-1, 1] (R = hi - lo, the joint's limits); bumpers
// are -1 (swing) or +1 (contact). Units: inputs FL, FR, RL, RR × (hip, knee,
// ankle), then the bumpers FL, FR, RL, RR; outputs the 12 angles in the same
// order.
#include <array>

#include "lib/robot/robot_model.h"

namespace robot {

constexpr int kInputUnits = kJoints + kLegs;  // 16
constexpr int kOutputUnits = kJoints;         // 12
using InputUnits = std::array<double, kInputUnits>;
using OutputUnits = std::array<double, kOutputUnits>;

class PatternScaling {
 public:
  // Throws std::invalid_argument unless margin >= 0.
  PatternScaling(const RobotModel& model, double margin = 0.1);
  double margin() const { return margin_; }
  double scale(int joint, double angle) const;
  double unscale(int joint, double unit) const;
  InputUnits inputs(const Angles& measured, const Bumpers& bumpers) const;
  OutputUnits outputs(const Angles& targets) const;
  Angles angles(const OutputUnits& outputs) const;
  // Angle range that maps to [-1, 1].
  Range span(int joint) const { return spans_[joint]; }

 private:
  double margin_;
  std::array<Range, kJoints> spans_;
};

}  // namespace robot
