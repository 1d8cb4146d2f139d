#pragma once
// What a gait controller sees and returns once per control step: the teacher
// (ellipse + IK) implements it, and so does control::NetGaitController.
#include <array>

#include "lib/robot/robot_model.h"
#include "lib/robot/simulation.h"

namespace robot {

struct Observation {
  long step = 0;     // control step c
  double time = 0;   // gait time t = c · control step, s
  Angles angles{};   // measured joint angles at t, rad
  Bumpers bumpers{}; // paw contact in the last physics step
  Imu imu{};         // body attitude and rates at t
  PawForces paw_forces{};                // N, per leg: normal force in the last physics step
  std::array<double, 3> acceleration{};  // m/s², body axes: specific force over the last control step
};

class GaitController {
 public:
  virtual ~GaitController() = default;
  // The 12 target angles (rad) to hold over [t, t + control step).
  virtual Angles targets(const Observation& observation) = 0;
};

}  // namespace robot
