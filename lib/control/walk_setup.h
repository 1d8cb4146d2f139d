#pragma once
// The robot, gait, physics and disturbance options that ode-teacher and
// ode-runner share, declared once (walk_setup.cpp's table gives each option
// its field, unit and default), so both tools build the same walk from the
// same flags.
#include <cstdint>

#include "lib/cli/tool.h"
#include "lib/control/disturbances.h"
#include "lib/robot/reflex_teacher.h"
#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"

namespace control {

struct WalkSetup {
  robot::RobotModel model;  // nominal: disturbances are applied to each trial's copy
  robot::TeacherOptions teacher;
  robot::ReflexOptions reflex;  // of the closed-loop teacher ("reflex")
  robot::RunOptions run;  // start_pose is the teacher's; control_steps from --duration or --patterns
  double margin = 0.1;    // gait rule's scaling margin (gait_io.h)
  std::uint64_t seed = 1;
  Disturbances disturbances;
};

// Adds the shared options to `options`.
void add_walk_options(cli::po::options_description& options);

// Builds the setup from parsed options. Throws cli::UsageError for bad values
// and std::invalid_argument (from the library) for an impossible gait.
WalkSetup walk_setup(const cli::po::variables_map& vm);

// The walk options as given, in their options' units: a TSV "option value",
// one row each (for reports and for repeating a run).
std::string walk_settings_tsv(const cli::po::variables_map& vm);

// "IMPULSE[@TIME]" (N·s, s) into `disturbances`; throws cli::UsageError.
void parse_push(const std::string& text, Disturbances& disturbances);

}  // namespace control
