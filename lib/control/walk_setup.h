#pragma once
// Everything that defines a walk of the quadruped before a controller is
// chosen: the robot, the teacher's gait, the physics, the scaling margin, the
// seed and the disturbances. The tools fill it from their shared options
// (tools/walk/walk_options.cpp); trials copy what they change.
#include <cstdint>

#include "lib/control/disturbances.h"
#include "lib/robot/reflex_teacher.h"
#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"
#include "lib/robot/terrain_teacher.h"

namespace control {

struct WalkSetup {
  robot::RobotModel model;  // nominal: disturbances are applied to each trial's copy
  robot::TeacherOptions teacher;
  robot::ReflexOptions reflex;  // of the closed-loop teacher ("reflex")
  robot::TerrainReflexOptions terrain_reflex;  // of the terrain teacher ("terrain")
  robot::RunOptions run;  // start_pose is the teacher's; control_steps from the walk's duration
  double margin = 0.1;    // gait rule's scaling margin (gait_io.h)
  std::uint64_t seed = 1;
  Disturbances disturbances;
};

}  // namespace control
