#include "lib/robot/walk_metrics.h"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace robot {

namespace {
constexpr double kHalfTurn = boost::math::constants::pi<double>();  // rad
}

WalkMetrics::WalkMetrics(double fall_angle_deg) : fall_angle_(rad(fall_angle_deg)) {}

void WalkMetrics::physics_step(const Simulation& sim, const Angles& targets) {
  const Attitude a = attitude(sim.body_pose());
  max_roll_ = std::max(max_roll_, std::abs(a.roll));
  max_pitch_ = std::max(max_pitch_, std::abs(a.pitch));
  if (!fell_ && (std::abs(a.roll) > fall_angle_ || std::abs(a.pitch) > fall_angle_ || sim.body_floor_contact())) {
    fell_ = true;
    fall_time_ = sim.time();
  }
  if (!started_) return;
  double dyaw = a.yaw - last_yaw_;
  if (dyaw > kHalfTurn) dyaw -= 2 * kHalfTurn;
  if (dyaw < -kHalfTurn) dyaw += 2 * kHalfTurn;
  unwrapped_yaw_ += dyaw;
  last_yaw_ = a.yaw;
  const Angles measured = sim.joint_angles();
  for (int i = 0; i < kJoints; ++i) {
    const double e = measured[i] - targets[i];
    squared_error_[i % kJointsPerLeg] += e * e;
  }
  ++gait_physics_steps_;
}

void WalkMetrics::diverged(double time) {
  diverged_ = true;
  if (!fell_) {
    fell_ = true;
    fall_time_ = time;
  }
}

void WalkMetrics::start(const Simulation& sim) {
  started_ = true;
  const Pose p = sim.body_pose();
  start_position_ = p.position;
  start_yaw_ = last_yaw_ = unwrapped_yaw_ = attitude(p).yaw;
}

void WalkMetrics::control_step(const Observation& observation) {
  for (int leg = 0; leg < kLegs; ++leg) contacts_[leg] += observation.bumpers[leg] ? 1 : 0;
  ++control_steps_;
  hip_times_.push_back(observation.time);
  hip_angles_.push_back(observation.angles[joint_index(FL, Hip)]);
}

WalkSummary WalkMetrics::finish(const Simulation& sim, double wall_seconds) const {
  WalkSummary s;
  const Pose p = sim.body_pose();
  if (started_) {  // a walk that diverged while settling has no gait
    s.distance = -(p.position[0] - start_position_[0]);
    s.lateral_drift = p.position[2] - start_position_[2];
  }
  const double gait_time = std::max(0.0, sim.time());
  s.mean_speed = gait_time > 0 ? s.distance / gait_time : 0;
  s.heading_change = deg(unwrapped_yaw_ - start_yaw_);
  s.max_roll = deg(max_roll_);
  s.max_pitch = deg(max_pitch_);
  s.fell = fell_;
  s.fall_time = fall_time_;
  s.diverged = diverged_;
  s.kicks = sim.kicks();
  s.sim_seconds = sim.steps() * sim.physics_step();
  s.wall_seconds = wall_seconds;
  double total = 0;
  for (int j = 0; j < 3; ++j) {
    const double n = 4.0 * gait_physics_steps_;
    s.tracking_rms[j] = n > 0 ? deg(std::sqrt(squared_error_[j] / n)) : 0;
    total += squared_error_[j];
  }
  s.tracking_rms_all = gait_physics_steps_ > 0 ? deg(std::sqrt(total / (12.0 * gait_physics_steps_))) : 0;
  for (int leg = 0; leg < kLegs; ++leg)
    s.bumper_duty[leg] = control_steps_ > 0 ? double(contacts_[leg]) / control_steps_ : 0;
  s.gait_period = signal_period(hip_times_, hip_angles_);
  s.control_steps = control_steps_;
  s.physics_steps = sim.steps();
  s.solver_messages = sim.solver_messages();
  return s;
}

double signal_period(const std::vector<double>& times, const std::vector<double>& values) {
  if (values.size() < 3) return 0;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double amplitude = (*hi - *lo) / 2;
  if (amplitude < rad(1)) return 0;
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  std::vector<double> crossings;
  bool armed = false;  // has been clearly below the mean since the last crossing
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (values[i - 1] < mean - amplitude / 4) armed = true;
    if (armed && values[i - 1] < mean && values[i] >= mean) {
      const double f = (mean - values[i - 1]) / (values[i] - values[i - 1]);
      crossings.push_back(times[i - 1] + f * (times[i] - times[i - 1]));
      armed = false;
    }
  }
  if (crossings.size() < 2) return 0;
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

std::string summary_tsv_header() {
  return "distance_m\tlateral_drift_m\theading_change_deg\tmax_roll_deg\tmax_pitch_deg\tfell\tfall_time_s\t"
         "sim_seconds\twall_seconds\tmean_speed_mps\trms_hip_deg\trms_knee_deg\trms_ankle_deg\trms_all_deg\t"
         "duty_fl\tduty_fr\tduty_rl\tduty_rr\tgait_period_s\tcontrol_steps\tphysics_steps\tsolver_messages\tkicks\t"
         "kick_impulse_Ns\n";
}

std::string summary_tsv_row(const WalkSummary& s) {
  char fall[32] = "NA";
  if (s.fell) std::snprintf(fall, sizeof fall, "%.3f", s.fall_time);
  char impulse[32] = "NA";
  if (!s.kicks.empty()) {
    double sum = 0;
    for (const AppliedKick& k : s.kicks) sum += k.impulse;
    std::snprintf(impulse, sizeof impulse, "%.3f", sum / s.kicks.size());
  }
  char row[512];
  std::snprintf(row, sizeof row,
                "%.4f\t%.4f\t%.3f\t%.3f\t%.3f\t%d\t%s\t%.3f\t%.3f\t%.5f\t%.3f\t%.3f\t%.3f\t%.3f\t%.4f\t%.4f\t%.4f\t"
                "%.4f\t%.4f\t%ld\t%ld\t%ld\t%zu\t%s\n",
                s.distance, s.lateral_drift, s.heading_change, s.max_roll, s.max_pitch, s.fell ? 1 : 0, fall,
                s.sim_seconds, s.wall_seconds, s.mean_speed, s.tracking_rms[0], s.tracking_rms[1],
                s.tracking_rms[2], s.tracking_rms_all, s.bumper_duty[0], s.bumper_duty[1], s.bumper_duty[2],
                s.bumper_duty[3], s.gait_period, s.control_steps, s.physics_steps, s.solver_messages,
                s.kicks.size(), impulse);
  return row;
}

std::string summary_tsv(const WalkSummary& s) { return summary_tsv_header() + summary_tsv_row(s); }

std::string summary_text(const WalkSummary& s) {
  char text[1024];
  char fall[64] = "no fall";
  if (s.fell) std::snprintf(fall, sizeof fall, "FELL at t = %.2f s", s.fall_time);
  std::snprintf(text, sizeof text,
                "distance %.3f m toward the head (mean speed %.4f m/s), lateral drift %.4f m, "
                "heading change %.2f deg\n"
                "max roll %.2f deg, max pitch %.2f deg, %s\n"
                "joint tracking RMS hip %.2f, knee %.2f, ankle %.2f deg (all %.2f)\n"
                "bumper duty FL %.3f, FR %.3f, RL %.3f, RR %.3f; gait period %.3f s\n"
                "simulated %.1f s in %.2f s wall (%.1fx real time), %ld ODE solver messages\n",
                s.distance, s.mean_speed, s.lateral_drift,
                s.heading_change, s.max_roll, s.max_pitch, fall, s.tracking_rms[0], s.tracking_rms[1],
                s.tracking_rms[2], s.tracking_rms_all, s.bumper_duty[0], s.bumper_duty[1], s.bumper_duty[2],
                s.bumper_duty[3], s.gait_period, s.sim_seconds, s.wall_seconds,
                s.wall_seconds > 0 ? s.sim_seconds / s.wall_seconds : 0.0, s.solver_messages);
  std::string out = text;
  for (const AppliedKick& k : s.kicks) {
    std::snprintf(text, sizeof text,
                  "kick at t = %.2f s: velocity set to (%.3f, %.3f) m/s (x, z), delta v (%.3f, %.3f) m/s, "
                  "impulse m dv = %.2f N s\n",
                  k.time, k.velocity[0], k.velocity[1], k.delta_v[0], k.delta_v[1], k.impulse);
    out += text;
  }
  return out;
}

}  // namespace robot
