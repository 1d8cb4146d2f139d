#pragma once
// The full trajectory of a walk, one row per control step, as TSV for plots
// and the walk viewer. Columns (tab-separated, header line first):
//   t_s                      gait time
//   x_m y_m z_m              body centre (world: y up, head toward -x, left +z)
//   roll_deg pitch_deg yaw_deg
//   LINK_x LINK_y LINK_z LINK_qw LINK_qx LINK_qy LINK_qz  for each of the 13
//                            links (body, FL_thigh, FL_shin, FL_paw, FR_..., RL_..., RR_...):
//                            centre (m) and orientation (unit quaternion, body to world)
//   measured_LEG_JOINT_deg   the 12 measured angles (FL, FR, RL, RR × hip, knee, ankle)
//   target_LEG_JOINT_deg     the 12 targets the controller returned
//   bumper_LEG               1 contact, 0 swing
//   kick                     kicks applied during this control step, between this row's time
//                            and the next (Disturbances::kick_speed; 1, or 0 for none)
//   kick_dv_x_mps kick_dv_z_mps  their change of the body's velocity (AppliedKick::delta_v;
//                            the sum if more than one), 0 for none
#include <sstream>
#include <string>
#include <vector>

#include "lib/robot/run_walk.h"

namespace control {

class TrajectoryRecorder : public robot::WalkObserver {
 public:
  // Without `keep_text` only the targets are kept.
  explicit TrajectoryRecorder(bool keep_text = true) : keep_text_(keep_text) {}
  void control_step(const robot::Observation& observation, const robot::Angles& targets,
                    const robot::Simulation& sim) override;
  // Counts the kicks of the current control step: a row's kicks happen after
  // it is taken, so it is written out with the next one (or by text()).
  void physics_step(const robot::Simulation& sim, const robot::Angles& targets) override;
  // Header and rows.
  std::string text() const;
  // The targets of every control step so far (for phase comparisons).
  const std::vector<robot::Angles>& targets() const { return targets_; }

 private:
  // The pending row's kick, kick_dv_x_mps and kick_dv_z_mps cells and its newline.
  std::string kick_columns() const;

  bool keep_text_;
  std::string header_;
  std::ostringstream rows_;
  std::string pending_;  // the last row, without its kick columns
  std::size_t kicks_seen_ = 0;  // of Simulation::kicks()
  int kicks_ = 0;  // in the pending row's control step
  double kick_dv_[2] = {0, 0};  // m/s, x and z
  std::vector<robot::Angles> targets_;
};

}  // namespace control
