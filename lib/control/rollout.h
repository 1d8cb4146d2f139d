#pragma once
// One walk of imitation learning's data collection: an expert (a teacher)
// answers every control step, and what the robot executes is the expert's
// targets, or a learner's (DAgger: the learner's own states), plus noise on
// the command (DART: the expert's states pushed off its path). The expert's
// answer is the label of the step, whatever was executed.
#include <cstdint>

#include "lib/control/gaussian.h"
#include "lib/robot/gait_controller.h"

namespace control {

struct RolloutOptions {
  // Probability per control step that the expert's targets are executed
  // rather than the learner's (DAgger's beta); 1 without a learner.
  double beta = 1;
  double command_noise_deg = 0;  // Gaussian SD added to every executed target
  std::uint64_t seed = 1;        // the trial's: beta draws and noise come from streams of it
};

class ExpertRollout : public robot::GaitController {
 public:
  // `learner` may be null (then beta must be 1). Both controllers are asked
  // every step, so that a recurrent learner's state follows the walk.
  // Throws std::invalid_argument for beta outside [0, 1] or negative noise.
  ExpertRollout(robot::GaitController& expert, robot::GaitController* learner, const RolloutOptions& options);
  robot::Angles targets(const robot::Observation& observation) override;
  // The expert's targets for the last observation.
  const robot::Angles& label() const { return label_; }

 private:
  robot::GaitController& expert_;
  robot::GaitController* learner_;
  RolloutOptions options_;
  std::mt19937_64 choice_;
  Gaussian noise_;
  robot::Angles label_{};
};

}  // namespace control
