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

}  // namespace

GaitIo::GaitIo(const robot::RobotModel& model, double margin, bool imu) : margin_(margin), imu_(imu) {
  if (!(margin >= 0) || !std::isfinite(margin)) throw std::invalid_argument("scaling margin must not be negative");
  for (int leg = 0; leg < robot::kLegs; ++leg)
    for (int j = 0; j < robot::kJointsPerLeg; ++j) {
      const robot::Range r = model.limit(leg, j);
      const double extra = margin * (r.hi - r.lo);
      limits_[robot::joint_index(leg, j)] = r;
      spans_[robot::joint_index(leg, j)] = {r.lo - extra, r.hi + extra};
    }
}

GaitIo GaitIo::for_inputs(const robot::RobotModel& model, double margin, int inputs, const std::string& name) {
  if (inputs != kGaitInputs && inputs != kGaitImuInputs)
    throw std::invalid_argument(name + ": a gait net needs " + std::to_string(kGaitInputs) + " inputs (or " +
                                std::to_string(kGaitImuInputs) + " with the IMU), this one has " +
                                std::to_string(inputs));
  return GaitIo(model, margin, inputs == kGaitImuInputs);
}

double GaitIo::scale(int joint, double angle) const {
  const robot::Range s = spans_[joint];
  return 2 * (angle - s.lo) / (s.hi - s.lo) - 1;
}

double GaitIo::unscale(int joint, double unit) const {
  const robot::Range s = spans_[joint];
  return s.lo + (unit + 1) / 2 * (s.hi - s.lo);
}

GaitInputs GaitIo::encode(const robot::Angles& measured, const robot::Bumpers& bumpers,
                          const robot::Imu& imu) const {
  GaitInputs u(inputs());
  for (int i = 0; i < robot::kJoints; ++i) u[i] = scale(i, measured[i]);
  for (int leg = 0; leg < robot::kLegs; ++leg) u[robot::kJoints + leg] = bumpers[leg] ? 1.0 : -1.0;
  if (imu_) {
    u[kGaitInputs] = imu.roll / kImuAngleUnit;
    u[kGaitInputs + 1] = imu.pitch / kImuAngleUnit;
    u[kGaitInputs + 2] = imu.roll_rate / kImuRateUnit;
    u[kGaitInputs + 3] = imu.pitch_rate / kImuRateUnit;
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
  return "Inputs (16 units): the 12 measured joint angles, in the order\n"
         "FL, FR, RL, RR x (hip, knee, ankle), then the 4 bumpers FL, FR, RL, RR\n"
         "(-1 swing, +1 contact of the paw in the last physics step). A net with 20\n"
         "inputs also reads the body's IMU: roll, pitch (1 unit = 0.25 rad) and their\n"
         "rates (1 unit = 1 rad/s), roll positive left side up, pitch nose up.\n"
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

}  // namespace control
