#pragma once
// The robot, gait, physics and disturbance options that ode-teacher and
// ode-runner share, parsed once into the library's option structs, so both
// tools build the same walk from the same flags.
#include <cstdint>
#include <optional>

#include "lib/cli/tool.h"
#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"

namespace control {

struct WalkSetup {
  robot::RobotModel model;
  robot::TeacherOptions teacher;
  robot::RunOptions run;  // start_pose is the teacher's; control_steps from --duration or --patterns
  double margin = 0.1;    // pattern scaling margin
  std::uint64_t seed = 1;
  // --push IMPULSE[@TIME]: without a time, each trial draws one from its seed.
  std::optional<double> push_impulse;
  std::optional<double> push_time;
};

// Adds the shared options to `options`.
void add_walk_options(cli::po::options_description& options);

// Builds the setup from parsed options. Throws cli::UsageError for bad values
// and std::invalid_argument (from the library) for an impossible gait.
WalkSetup walk_setup(const cli::po::variables_map& vm);

// Puts the push of --push into `run` for a trial with `seed`: at the given
// time, or at one drawn from the seed in the middle half of the walk (the gait
// established, time left to fall). Returns the push time, < 0 for none.
double configure_push(const WalkSetup& setup, std::uint64_t seed, robot::RunOptions& run);

// "IMPULSE[@TIME]" (N·s, s); throws cli::UsageError.
void parse_push(const std::string& text, WalkSetup& setup);

}  // namespace control
