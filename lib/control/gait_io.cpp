#include "lib/control/gait_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace control {
namespace {

std::string degrees(const robot::Range& r) {
  char text[48];
  std::snprintf(text, sizeof text, "[%g, %g]", std::round(robot::deg(r.lo)), std::round(robot::deg(r.hi)));
  return text;
}

// The model gives front and rear legs their own limits (robot_model.h).
std::string leg_limits(const std::array<robot::Range, robot::kJoints>& limits, int leg) {
  return "hip " + degrees(limits[robot::joint_index(leg, robot::Hip)]) + ", knee " +
         degrees(limits[robot::joint_index(leg, robot::Knee)]) + ", ankle " +
         degrees(limits[robot::joint_index(leg, robot::Ankle)]);
}

void encode_angles(const GaitIo& io, const SensorReading& r, double* u) {
  for (int i = 0; i < robot::kJoints; ++i) u[i] = io.scale(i, r.angles[i]);
}

void encode_bumpers(const GaitIo&, const SensorReading& r, double* u) {
  for (int leg = 0; leg < robot::kLegs; ++leg) u[leg] = r.bumpers[leg] ? 1.0 : -1.0;
}

void encode_imu(const GaitIo&, const SensorReading& r, double* u) {
  u[0] = r.imu.roll / kImuAngleUnit;
  u[1] = r.imu.pitch / kImuAngleUnit;
  u[2] = r.imu.roll_rate / kImuRateUnit;
  u[3] = r.imu.pitch_rate / kImuRateUnit;
}

void encode_contact(const GaitIo& io, const SensorReading& r, double* u) {
  for (int leg = 0; leg < robot::kLegs; ++leg) u[leg] = r.paw_forces[leg] / io.weight();
}

void encode_accel(const GaitIo& io, const SensorReading& r, double* u) {
  for (int k = 0; k < 3; ++k) u[k] = r.acceleration[k] / io.gravity();
}

// clang-format off
const std::vector<SensorGroup> kGroups = {
  {"angles", robot::kJoints,
   "the 12 measured joint angles, in the order FL, FR, RL, RR x (hip, knee,\n"
   "    ankle), scaled as the outputs (below)", encode_angles},
  {"bumpers", robot::kLegs,
   "the 4 bumpers FL, FR, RL, RR (-1 swing, +1 contact of the paw in the\n"
   "    last physics step)", encode_bumpers},
  {"imu", 4,
   "the body's IMU: roll, pitch (1 unit = 0.25 rad) and their rates (1 unit\n"
   "    = 1 rad/s), roll positive left side up, pitch nose up", encode_imu},
  {"contact", robot::kLegs,
   "each paw's normal force FL, FR, RL, RR in the last physics step (1 unit\n"
   "    = the robot's weight: 0 in swing, about 0.25 on four paws)", encode_contact},
  {"accel", 3,
   "the body's accelerometer: specific force a - g over the last control\n"
   "    step along the body's x (back), y (up), z (left) axes (1 unit = g;\n"
   "    standing level reads 0, 1, 0)", encode_accel},
};
// clang-format on

std::string names(const std::vector<const SensorGroup*>& groups) {
  std::string text;
  for (const SensorGroup* g : groups) text += (text.empty() ? "" : ", ") + std::string(g->name);
  return text;
}

}  // namespace

const std::vector<SensorGroup>& sensor_groups() { return kGroups; }

InputLayout InputLayout::through(const std::string& last) {
  InputLayout layout;
  for (const SensorGroup& g : kGroups) {
    layout.groups_.push_back(&g);
    if (g.name == last && layout.has("bumpers")) return layout;
  }
  throw std::invalid_argument("no gait input layout ends at \"" + last + "\" (" + last_groups() + ")");
}

std::string InputLayout::last_groups() {
  std::vector<std::string> names;
  InputLayout layout;
  for (const SensorGroup& g : kGroups) {
    layout.groups_.push_back(&g);
    if (layout.has("bumpers")) names.push_back(g.name);
  }
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

InputLayout InputLayout::for_inputs(int inputs, const std::string& name) {
  InputLayout layout;
  for (const SensorGroup& g : kGroups) {
    layout.groups_.push_back(&g);
    // The angles and bumpers are every layout's: the gait needs them.
    if (layout.inputs() == inputs && layout.has("bumpers")) return layout;
  }
  throw std::invalid_argument(name + ": a gait net needs " + choices() + " inputs, this one has " +
                              std::to_string(inputs));
}

std::string InputLayout::choices() {
  std::string text;
  InputLayout layout;
  for (const SensorGroup& g : kGroups) {
    layout.groups_.push_back(&g);
    if (!layout.has("bumpers")) continue;
    text += (text.empty() ? "" : " or ") + std::to_string(layout.inputs()) + " (" + names(layout.groups_) + ")";
  }
  return text;
}

int InputLayout::inputs() const {
  int n = 0;
  for (const SensorGroup* g : groups_) n += g->units;
  return n;
}

bool InputLayout::has(const std::string& group) const {
  for (const SensorGroup* g : groups_)
    if (g->name == group) return true;
  return false;
}

GaitIo::GaitIo(const robot::RobotModel& model, double margin, const InputLayout& layout)
    : margin_(margin), weight_(model.total_mass() * model.gravity), gravity_(model.gravity), layout_(layout) {
  if (!(margin >= 0) || !std::isfinite(margin)) throw std::invalid_argument("scaling margin must not be negative");
  if (!(weight_ > 0) || !std::isfinite(weight_)) throw std::invalid_argument("the robot's weight must be positive");
  for (int leg = 0; leg < robot::kLegs; ++leg)
    for (int j = 0; j < robot::kJointsPerLeg; ++j) {
      const robot::Range r = model.limit(leg, j);
      const double extra = margin * (r.hi - r.lo);
      limits_[robot::joint_index(leg, j)] = r;
      spans_[robot::joint_index(leg, j)] = {r.lo - extra, r.hi + extra};
    }
}

double GaitIo::scale(int joint, double angle) const {
  const robot::Range s = spans_[joint];
  return 2 * (angle - s.lo) / (s.hi - s.lo) - 1;
}

double GaitIo::unscale(int joint, double unit) const {
  const robot::Range s = spans_[joint];
  return s.lo + (unit + 1) / 2 * (s.hi - s.lo);
}

SensorReading sensor_reading(const robot::Observation& observation) {
  return {observation.angles, observation.bumpers, observation.imu, observation.paw_forces, observation.acceleration};
}

GaitInputs GaitIo::encode(const SensorReading& reading) const {
  GaitInputs u(inputs());
  double* next = u.data();
  for (const SensorGroup* g : layout_.groups()) {
    g->encode(*this, reading, next);
    next += g->units;
  }
  return u;
}

GaitOutputs GaitIo::encode_targets(const robot::Angles& targets) const {
  GaitOutputs u{};
  for (int i = 0; i < robot::kJoints; ++i) u[i] = scale(i, targets[i]);
  return u;
}

robot::Angles GaitIo::decode(const GaitOutputs& outputs) const {
  robot::Angles a{};
  for (int i = 0; i < robot::kJoints; ++i) a[i] = std::clamp(unscale(i, outputs[i]), limits_[i].lo, limits_[i].hi);
  return a;
}

std::string GaitIo::description() const {
  std::string inputs = "Inputs: sensor groups in this order; a net reads the first ones its input\n"
                       "count covers (" + InputLayout::choices() + "):\n";
  int first = 1;
  for (const SensorGroup& g : kGroups) {
    inputs += "  " + std::string(g.name) + " (units " + std::to_string(first) + "-" +
              std::to_string(first + g.units - 1) + "): " + g.description + ".\n";
    first += g.units;
  }
  return inputs +
         "Outputs (12 units): the target angles, same joint order.\n"
         "Scaling: each angle maps linearly from [lo - m R, hi + m R] to [-1, 1],\n"
         "where [lo, hi] are the joint's limits, R = hi - lo and m = --margin; a\n"
         "net's outputs are clamped to [lo, hi]. Limits (deg):\n"
         "  front legs: " + leg_limits(limits_, robot::FL) + "\n"
         "  rear legs:  " + leg_limits(limits_, robot::RL) + "\n";
}

AngleNoise::AngleNoise(double sd_deg, std::uint64_t seed, const std::string& what)
    : sd_(robot::rad(sd_deg)), gaussian_(seed) {
  if (!(sd_deg >= 0)) throw std::invalid_argument(what + " must not be negative");
}

robot::Angles AngleNoise::operator()(const robot::Angles& measured) {
  robot::Angles noisy = measured;
  if (sd_ > 0)
    for (double& a : noisy) a += sd_ * gaussian_();
  return noisy;
}

ImuNoise::ImuNoise(double sd_deg, std::uint64_t seed, const std::string& what)
    : sd_(robot::rad(sd_deg)), gaussian_(seed ^ 0x5bd1e9955bd1e995ULL) {
  if (!(sd_deg >= 0)) throw std::invalid_argument(what + " must not be negative");
}

robot::Imu ImuNoise::operator()(const robot::Imu& measured) {
  robot::Imu noisy = measured;
  if (sd_ > 0)
    for (double* v : {&noisy.roll, &noisy.pitch, &noisy.roll_rate, &noisy.pitch_rate}) *v += sd_ * gaussian_();
  return noisy;
}

AccelNoise::AccelNoise(double sd_deg, double gravity, std::uint64_t seed, const std::string& what)
    : sd_(robot::rad(sd_deg) * gravity), gaussian_(seed ^ 0x9e3779b97f4a7c15ULL) {
  if (!(sd_deg >= 0)) throw std::invalid_argument(what + " must not be negative");
}

std::array<double, 3> AccelNoise::operator()(const std::array<double, 3>& measured) {
  std::array<double, 3> noisy = measured;
  if (sd_ > 0)
    for (double& v : noisy) v += sd_ * gaussian_();
  return noisy;
}

}  // namespace control
