#pragma once
// How far a net's joint targets are from the teacher's, compared by gait
// phase rather than clock time: a net's period is a few percent off the
// teacher's, so a clock-time comparison drifts by 20-30 degrees even for a net
// that walks well. Each window of one teacher period is compared with the
// teacher's periodic target table at the cyclic shift that fits it best.
#include <array>
#include <vector>

#include "lib/robot/robot_model.h"

namespace control {

struct PhaseRms {
  std::array<double, 3> joint_deg{};  // hip, knee, ankle
  double all_deg = 0;
  int windows = 0;  // 0: the walk was shorter than one period
};

// `teacher_cycle`: the teacher's targets for one period, one entry per control
// step (gait time 0, dt, 2dt, ...). `targets`: the controller's targets per
// control step.
PhaseRms phase_aligned_rms(const std::vector<robot::Angles>& teacher_cycle, const std::vector<robot::Angles>& targets);

}  // namespace control
