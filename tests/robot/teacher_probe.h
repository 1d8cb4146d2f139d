#pragma once
// What the teachers' tests without physics share: a paw's sole read back
// from the angles through the leg kinematics, and an observation at a time.
#include "lib/robot/gait_controller.h"
#include "lib/robot/ik.h"
#include "lib/robot/robot_model.h"

namespace teacher_probe {

inline robot::PawPoint paw_of(const robot::RobotModel& m, const robot::Angles& a, int leg) {
  using robot::joint_index;
  return robot::sole_position(
      m, {a[joint_index(leg, robot::Hip)], a[joint_index(leg, robot::Knee)], a[joint_index(leg, robot::Ankle)]});
}

inline robot::Observation at(double t, const robot::Imu& imu = {}, const robot::Bumpers& bumpers = {}) {
  robot::Observation o;
  o.time = t;
  o.imu = imu;
  o.bumpers = bumpers;
  return o;
}

}  // namespace teacher_probe
