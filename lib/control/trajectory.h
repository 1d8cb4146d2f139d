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
  // Header and rows.
  std::string text() const;
  // The targets of every control step so far (for phase comparisons).
  const std::vector<robot::Angles>& targets() const { return targets_; }

 private:
  bool keep_text_;
  std::string header_;
  std::ostringstream rows_;
  std::vector<robot::Angles> targets_;
};

}  // namespace control
