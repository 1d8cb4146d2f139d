#pragma once
// The one rule between the robot and a gait net, used by both sides: the
// teacher's pattern files (TeacherPatterns) and the net walking the robot
// (NetGaitController).
//
// Inputs: sensor groups in a fixed order (sensor_groups(): the 12 measured
// joint angles, the 4 bumpers, the body's IMU, ...), each with its own
// scaling; a net reads the first groups its input count covers (16 units:
// angles and bumpers, the paper's; 20: with the IMU; 24: with the paws'
// contact forces; 27: with the accelerometer). A new sensor is one more
// group at the end of gait_io.cpp's table.
// Outputs (12 units): the 12 target angles in the same order. Each angle maps
// linearly from [lo - m R, hi + m R] to [-1, 1], where [lo, hi] are the
// joint's limits in the robot model, R = hi - lo and m the margin. Decoded
// targets are clamped to [lo, hi], as a joint cannot be asked for more.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lib/control/gaussian.h"
#include "lib/robot/gait_controller.h"
#include "lib/robot/robot_model.h"
#include "lib/robot/simulation.h"

namespace control {

constexpr int kGaitOutputs = robot::kJoints;  // 12
using GaitInputs = std::vector<double>;
using GaitOutputs = std::array<double, kGaitOutputs>;
// One input unit per this much roll or pitch (rad) and rate (rad/s): a 5 N·s
// push rolls the teacher's body by up to about 0.2 rad at up to about 1 rad/s.
constexpr double kImuAngleUnit = 0.25;
constexpr double kImuRateUnit = 1.0;
// The contact group reads each paw's normal force in units of the robot's
// weight, RobotModel::total_mass() × gravity (153 N by default, payload not
// included: the net is not told of it): 0 in swing, about 0.25 on four
// paws, 0.5 on two. The accel group reads the specific force in units of
// gravity (9.81 m/s² by default) per body axis (x back, y up, z left when
// level), so a body standing level reads (0, 1, 0).

class GaitIo;

// What the sensors read in one control step; a controller or pattern
// writer adds its noise before encoding.
struct SensorReading {
  robot::Angles angles{};
  robot::Bumpers bumpers{};
  robot::Imu imu{};
  robot::PawForces paw_forces{};         // N
  std::array<double, 3> acceleration{};  // m/s², specific force, body axes
};
// The reading of an observation: the one place a new sensor's value is taken.
SensorReading sensor_reading(const robot::Observation& observation);

// A group of input units: what they carry and how they are scaled.
struct SensorGroup {
  const char* name;         // "angles", "bumpers", "imu", "contact", "accel"
  int units;
  const char* description;  // for --help: order and scaling, lines of at most 72 characters
  void (*encode)(const GaitIo& io, const SensorReading& reading, double* units);
};

// Every group, in input order.
const std::vector<SensorGroup>& sensor_groups();

// The input layer of a gait net: the first groups of sensor_groups().
class InputLayout {
 public:
  // The layout of a net with `inputs` input units; throws
  // std::invalid_argument naming `name` when no run of groups adds up to it.
  static InputLayout for_inputs(int inputs, const std::string& name);
  // The groups up to and including `last` ("bumpers": the paper's 16
  // inputs); throws std::invalid_argument unless `last` is bumpers or a
  // group after it (last_groups()).
  static InputLayout through(const std::string& last);
  // "bumpers, imu, contact or accel": the groups a layout can end at.
  static std::string last_groups();
  int inputs() const;
  bool has(const std::string& group) const;
  const std::vector<const SensorGroup*>& groups() const { return groups_; }
  bool operator==(const InputLayout& other) const { return groups_ == other.groups_; }
  // "16 (angles, bumpers) or 20 (angles, bumpers, imu) or ...": every layout.
  static std::string choices();

 private:
  std::vector<const SensorGroup*> groups_;
};

class GaitIo {
 public:
  // Throws std::invalid_argument unless margin >= 0.
  explicit GaitIo(const robot::RobotModel& model, double margin = 0.1,
                  const InputLayout& layout = InputLayout::through("bumpers"));
  double margin() const { return margin_; }
  double weight() const { return weight_; }    // N, the contact group's unit
  double gravity() const { return gravity_; }  // m/s², the accel group's unit
  const InputLayout& layout() const { return layout_; }
  int inputs() const { return layout_.inputs(); }
  double scale(int joint, double angle) const;
  double unscale(int joint, double unit) const;
  // Angle range that maps to [-1, 1].
  robot::Range span(int joint) const { return spans_[joint]; }

  // inputs() units, group by group of the layout.
  GaitInputs encode(const SensorReading& reading) const;
  // The output units that ask for `targets` (the teacher's labels).
  GaitOutputs encode_targets(const robot::Angles& targets) const;
  // The targets that output units ask for, clamped to the joint limits.
  robot::Angles decode(const GaitOutputs& outputs) const;

  // The rule above in words, every group and this model's limits (for --help).
  std::string description() const;

 private:
  double margin_;
  double weight_, gravity_;
  InputLayout layout_;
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

// Seeded Gaussian noise on an accelerometer reading, as an error of its
// direction: an SD of sd_deg tilts gravity's reading by that much, so each
// axis gets rad(sd_deg) × gravity m/s² (the IMU's angles the same SD in
// degrees, ImuNoise). Given the seed of an AngleNoise, it draws from a
// stream of its own.
class AccelNoise {
 public:
  // Throws std::invalid_argument ("WHAT must not be negative") for sd_deg < 0.
  AccelNoise(double sd_deg, double gravity, std::uint64_t seed, const std::string& what);
  std::array<double, 3> operator()(const std::array<double, 3>& measured);

 private:
  double sd_;  // m/s²
  Gaussian gaussian_;
};

}  // namespace control
