// What can be read of the robot: joint angles, poses, the body's IMU and
// its accelerometer.
#include "lib/robot/simulation.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lib/robot/simulation_ode.h"

namespace robot {

Angles Simulation::joint_angles() const {
  Angles a{};
  for (int i = 0; i < kJoints; ++i) a[i] = dJointGetHingeAngle(ode_->hinges[i]);
  return a;
}

namespace {
Pose pose_of(dBodyID b) {
  Pose p;
  const dReal* pos = dBodyGetPosition(b);
  const dReal* R = dBodyGetRotation(b);  // 3x4, row-major
  for (int i = 0; i < 3; ++i) {
    p.position[i] = pos[i];
    for (int j = 0; j < 3; ++j) p.rotation[3 * i + j] = R[4 * i + j];
  }
  return p;
}
}  // namespace

Pose Simulation::body_pose() const { return pose_of(ode_->body); }

std::array<double, 3> Simulation::body_angular_velocity() const {
  const dReal* w = dBodyGetAngularVel(ode_->body);
  return {w[0], w[1], w[2]};
}

std::array<double, 3> Simulation::accelerometer() const {
  const std::size_t n = velocities_.size();
  const std::array<double, 3>& now = velocities_[steps_ % n];
  const std::array<double, 3>& then = velocities_[(steps_ + 1) % n];  // n - 1 steps before
  const double window = static_cast<double>(n - 1) * options_.physics_step;
  // a - g in world axes (gravity is -y), then into the body's: R is
  // body-to-world, so its transpose.
  std::array<double, 3> f{};
  for (int i = 0; i < 3; ++i) f[i] = (now[i] - then[i]) / window;
  f[1] += model_.gravity;
  const dReal* R = dBodyGetRotation(ode_->body);  // 3x4, row-major
  std::array<double, 3> body{};
  for (int j = 0; j < 3; ++j) body[j] = R[j] * f[0] + R[4 + j] * f[1] + R[8 + j] * f[2];
  return body;
}

std::vector<LinkPose> Simulation::link_poses() const {
  static const char* const link_names[3] = {"thigh", "shin", "paw"};
  std::vector<LinkPose> poses;
  poses.push_back({"body", pose_of(ode_->body)});
  for (int leg = 0; leg < kLegs; ++leg)
    for (int k = 0; k < 3; ++k)
      poses.push_back({std::string(leg_name(leg)) + " " + link_names[k], pose_of(ode_->links[leg][k])});
  return poses;
}

Attitude attitude(const Pose& pose) {
  const auto& R = pose.rotation;
  // Forward axis = body -x, left axis = body +z, as world vectors.
  const double fx = -R[0], fy = -R[3], fz = -R[6];
  const double ly = R[5];
  return {std::asin(std::clamp(ly, -1.0, 1.0)), std::asin(std::clamp(fy, -1.0, 1.0)), std::atan2(fz, -fx)};
}

Imu body_imu(const Simulation& sim) {
  const Pose pose = sim.body_pose();
  const Attitude a = attitude(pose);
  const std::array<double, 3> w = sim.body_angular_velocity();
  const auto& R = pose.rotation;
  // Roll is a right-hand turn about the forward axis (body -x), pitch (nose
  // up) a left-hand one about the left axis (body +z).
  const double roll_rate = -(w[0] * R[0] + w[1] * R[3] + w[2] * R[6]);
  const double pitch_rate = -(w[0] * R[2] + w[1] * R[5] + w[2] * R[8]);
  return {a.roll, a.pitch, roll_rate, pitch_rate, a.yaw};
}

}  // namespace robot
