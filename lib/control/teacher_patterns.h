#pragma once
// A walk as SNNS training patterns, encoded by the gait rule (gait_io.h): per
// control step c, inputs = the angles measured at t = c·dt (optionally with
// seeded Gaussian noise, in the patterns only, never in the control), the
// bumpers and the further groups of the layout (IMU, contact forces,
// accelerometer); outputs = the targets
// computed at step c and held over [t, t + dt], i.e. the angles to reach at
// t + dt. (Pairing the inputs with the command of step c + 1 instead makes
// trained nets walk 1.5 times too fast.) The targets are the walk's own, or
// with an ExpertRollout the expert's label for the state, whatever was
// executed. Recording stops at a fall: what follows is no gait to learn.
#include <cstdint>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/control/gait_io.h"
#include "lib/control/rollout.h"
#include "lib/robot/run_walk.h"

namespace control {

class TeacherPatterns : public robot::WalkObserver {
 public:
  // input_noise_deg: SD on the angles, and in deg/s on the IMU rates and deg
  // on its angles and the accelerometer's direction (AccelNoise); the
  // contact forces, like the bumpers, carry none. fall_angle_deg: roll or
  // pitch past it ends the recording.
  TeacherPatterns(const GaitIo& io, double input_noise_deg, std::uint64_t seed,
                  const ExpertRollout* labels = nullptr, double fall_angle_deg = 45);
  void control_step(const robot::Observation& observation, const robot::Angles& targets,
                    const robot::Simulation& sim) override;
  // Patterns [first, last) as a pattern set of io.inputs() inputs and 12 outputs.
  snns::PatternSet pattern_set(std::size_t first, std::size_t last) const;
  std::size_t size() const { return patterns_.size(); }
  // The gait time of the fall that ended the recording, < 0 for none.
  double fall_time() const { return fall_time_; }

 private:
  GaitIo io_;
  AngleNoise noise_;
  ImuNoise imu_noise_;
  AccelNoise accel_noise_;
  const ExpertRollout* labels_;
  double fall_angle_;  // rad
  double fall_time_ = -1;
  std::vector<snns::Pattern> patterns_;
};

// Table 5's reference levels of gait pattern sets: the MSE (the SSE over the
// 12 outputs per pattern, as batchman) of copying the input angles to the
// outputs, and of predicting each output's mean over the first set.
struct PatternBaselines {
  double copy_inputs_mse = 0;
  double mean_outputs_mse = 0;
};
// Throws std::invalid_argument for no sets, an empty set or one that is no
// gait pattern set (12 outputs, the angles first among the inputs).
std::vector<PatternBaselines> pattern_baselines(const std::vector<snns::PatternSet>& sets);

}  // namespace control
