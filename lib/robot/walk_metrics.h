#pragma once
// What a walk achieved, measured the same way for every controller.
#include <array>
#include <string>
#include <vector>

#include "lib/robot/gait_controller.h"
#include "lib/robot/simulation.h"

namespace robot {

struct WalkSummary {
  double distance = 0;         // m toward the head (-Δx of the body centre over the gait)
  double mean_speed = 0;       // m/s, distance / gait time
  double lateral_drift = 0;    // m, Δz (left positive)
  double heading_change = 0;   // deg, unwrapped yaw change
  double max_roll = 0;         // deg, |roll| maximum (settling included)
  double max_pitch = 0;        // deg
  bool fell = false;           // roll or pitch past the fall angle, or body-floor contact
  double fall_time = 0;        // s, gait time of the first fall (valid when fell)
  double sim_seconds = 0;      // simulated, settling included
  double wall_seconds = 0;
  std::array<double, 3> tracking_rms{};  // deg, hip, knee, ankle: θ - θd over all gait physics steps
  double tracking_rms_all = 0;           // deg
  std::array<double, 4> bumper_duty{};   // fraction of control steps in contact, FL, FR, RL, RR
  double gait_period = 0;                // s, from the FL hip angle; 0 = no cycle found
  long control_steps = 0;
  long physics_steps = 0;
  long solver_messages = 0;  // ODE warnings such as "LCP internal error"
  // The simulation diverged and the walk ended there (RunOptions::
  // divergence_ends_walk); it then counts as a fall at that time.
  bool diverged = false;
  std::vector<AppliedKick> kicks;  // each kick the body took (SimulationOptions::kicks)
};

class WalkMetrics {
 public:
  explicit WalkMetrics(double fall_angle_deg = 45);
  // Every physics step (settling included), after stepping.
  void physics_step(const Simulation& sim, const Angles& targets);
  // A diverged simulation ends the walk as a fall at `time` (s).
  void diverged(double time);
  // Marks the start of the gait (after settling): the reference pose.
  void start(const Simulation& sim);
  // Every control step of the gait, with the observation the controller got.
  void control_step(const Observation& observation);
  WalkSummary finish(const Simulation& sim, double wall_seconds) const;

 private:
  double fall_angle_;
  bool started_ = false;
  std::array<double, 3> start_position_{};
  double start_yaw_ = 0, last_yaw_ = 0, unwrapped_yaw_ = 0;
  double max_roll_ = 0, max_pitch_ = 0;
  bool fell_ = false;
  bool diverged_ = false;
  double fall_time_ = 0;
  std::array<double, 3> squared_error_{};
  long gait_physics_steps_ = 0;
  std::array<long, 4> contacts_{};
  long control_steps_ = 0;
  std::vector<double> hip_times_, hip_angles_;
};

// TSV: a header line and one row. The first columns are
// distance_m lateral_drift_m heading_change_deg max_roll_deg max_pitch_deg
// fell fall_time_s sim_seconds wall_seconds; fall_time_s is NA without a fall.
// The last two are kicks (how many) and kick_impulse_Ns (their mean impulse
// m·|Δv|, NA without kicks).
std::string summary_tsv(const WalkSummary& summary);
std::string summary_tsv_header();
std::string summary_tsv_row(const WalkSummary& summary);
// A few human-readable lines.
std::string summary_text(const WalkSummary& summary);

// Period of a roughly periodic signal sampled at `times`: mean interval
// between upward crossings of its mean (with hysteresis); 0 when fewer than
// two crossings or no swing.
double signal_period(const std::vector<double>& times, const std::vector<double>& values);

}  // namespace robot
