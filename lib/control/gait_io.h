#pragma once
// The one rule between the robot and a gait net, used by both sides: the
// teacher's pattern files (TeacherPatterns) and the net walking the robot
// (NetGaitController).
//
// Inputs (16 units): the 12 measured joint angles FL, FR, RL, RR × (hip,
// knee, ankle), then the 4 bumpers FL, FR, RL, RR (-1 swing, +1 contact).
// Optionally (20 units, "with IMU"), then the body's roll, pitch, roll rate
// and pitch rate (robot::Imu), each divided by its unit below. A net reads the
// layout its input count names.
// Outputs (12 units): the 12 target angles in the same order. Each angle maps
// linearly from [lo - m R, hi + m R] to [-1, 1], where [lo, hi] are the
// joint's limits in the robot model, R = hi - lo and m the margin. Decoded
// targets are clamped to [lo, hi], as a joint cannot be asked for more.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lib/control/gaussian.h"
#include "lib/robot/robot_model.h"
#include "lib/robot/simulation.h"

namespace control {

constexpr int kGaitInputs = robot::kJoints + robot::kLegs;  // 16
constexpr int kImuInputs = 4;
constexpr int kGaitImuInputs = kGaitInputs + kImuInputs;    // 20
constexpr int kGaitOutputs = robot::kJoints;                // 12
using GaitInputs = std::vector<double>;
using GaitOutputs = std::array<double, kGaitOutputs>;
// One input unit per this much roll or pitch (rad) and rate (rad/s): a 5 N·s
// push rolls the teacher's body by up to about 0.2 rad at up to about 1 rad/s.
constexpr double kImuAngleUnit = 0.25;
constexpr double kImuRateUnit = 1.0;

class GaitIo {
 public:
  // Throws std::invalid_argument unless margin >= 0.
  explicit GaitIo(const robot::RobotModel& model, double margin = 0.1, bool imu = false);
  // The layout of a net with `inputs` input units; throws std::invalid_argument
  // naming `name` unless it is 16 or 20.
  static GaitIo for_inputs(const robot::RobotModel& model, double margin, int inputs, const std::string& name);
  double margin() const { return margin_; }
  bool imu() const { return imu_; }
  int inputs() const { return imu_ ? kGaitImuInputs : kGaitInputs; }
  double scale(int joint, double angle) const;
  double unscale(int joint, double unit) const;
  // Angle range that maps to [-1, 1].
  robot::Range span(int joint) const { return spans_[joint]; }

  // inputs() units; `imu` is read only with the IMU layout.
  GaitInputs encode(const robot::Angles& measured, const robot::Bumpers& bumpers, const robot::Imu& imu = {}) const;
  // The output units that ask for `targets` (the teacher's labels).
  GaitOutputs encode_targets(const robot::Angles& targets) const;
  // The targets that output units ask for, clamped to the joint limits.
  robot::Angles decode(const GaitOutputs& outputs) const;

  // The rule above in words, with this model's limits (for --help).
  std::string description() const;

 private:
  double margin_;
  bool imu_;
  std::array<robot::Range, robot::kJoints> limits_;
  std::array<robot::Range, robot::kJoints> spans_;
};

// Seeded Gaussian noise on measured angles: what a noisy sensor reports to a
// net, or what noisy pattern inputs contain. An SD of 0 draws nothing.
class AngleNoise {
 public:
  // Throws std::invalid_argument ("WHAT must not be negative") for sd_deg < 0.
  AngleNoise(double sd_deg, std::uint64_t seed, const std::string& what);
  robot::Angles operator()(const robot::Angles& measured);

 private:
  double sd_;  // rad
  Gaussian gaussian_;
};

// Seeded Gaussian noise on an IMU reading: the same SD in degrees on roll and
// pitch and in degrees per second on their rates. Given the seed of an
// AngleNoise, it draws from a stream of its own.
class ImuNoise {
 public:
  // Throws std::invalid_argument ("WHAT must not be negative") for sd_deg < 0.
  ImuNoise(double sd_deg, std::uint64_t seed, const std::string& what);
  robot::Imu operator()(const robot::Imu& measured);

 private:
  double sd_;  // rad, rad/s
  Gaussian gaussian_;
};

}  // namespace control
