#pragma once
// The teacher: each control step, the paper's ellipse targets at the gait
// time, turned into joint angles by the leg IK.
#include <unordered_map>

#include "lib/robot/gait_controller.h"
#include "lib/robot/gait.h"
#include "lib/robot/ik.h"

namespace robot {

struct TeacherOptions {
  GaitOptions gait;
  IkOptions ik;
  // A Powell solution further than this from its paw target is an error.
  double max_sole_error = 1e-3;  // m
  // The teacher is periodic: remember the targets of each gait phase (to the
  // microsecond) and solve the IK only the first time a phase comes up.
  // Exact to Powell's own accuracy, and cheaper (docs/physics.md).
  bool tabulate = true;
};

struct IkStatistics {
  long solves = 0;        // leg IK solves (table hits excluded)
  long evaluations = 0;
  double max_sole_error = 0;  // m
};

// The joint angles that put the four paw soles on `paws` (relative to the
// hips) at gait time t, counted into `statistics`. Throws std::runtime_error
// when the IK misses a target by more than max_sole_error (m).
Angles solve_legs(Ik& ik, const std::array<PawPoint, kLegs>& paws, double t, double max_sole_error,
                  IkStatistics& statistics);

class Teacher : public GaitController {
 public:
  // Checks the whole cycle with the closed-form IK first, so an unreachable
  // gait (e.g. y0 too low) fails here: std::invalid_argument naming the leg and
  // the target.
  Teacher(const RobotModel& model, const TeacherOptions& options);
  Angles targets(const Observation& observation) override { return targets_at(observation.time); }
  // Joint targets for gait time t. Throws std::runtime_error when the IK
  // misses the target by more than max_sole_error.
  Angles targets_at(double t);
  // The pose at gait time 0, to hold while settling.
  const Angles& start_pose() const { return start_pose_; }
  const IkStatistics& statistics() const { return statistics_; }
  const Gait& gait() const { return gait_; }

 private:
  RobotModel model_;
  TeacherOptions options_;
  Gait gait_;
  Ik ik_;
  Angles start_pose_{};
  IkStatistics statistics_;
  std::unordered_map<long long, Angles> table_;  // key: gait phase in µs
};

}  // namespace robot
