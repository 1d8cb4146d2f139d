#pragma once
// The robot, gait, physics and disturbance options that ode-teacher and
// ode-runner share, declared once (walk_options.cpp's table gives each option
// its field, unit and default), so both tools build the same walk from the
// same flags.
#include <string>

#include "lib/cli/tool.h"
#include "lib/control/walk_setup.h"

namespace walk_options {

// Adds the shared options to `options`.
void add(cli::po::options_description& options);

// Builds the setup from parsed options. Throws cli::UsageError for bad values
// and std::invalid_argument (from the library) for an impossible gait.
control::WalkSetup setup(const cli::po::variables_map& vm);

// The walk options as given, in their options' units: a TSV "option value",
// one row each (for reports and for repeating a run).
std::string settings_tsv(const cli::po::variables_map& vm);

}  // namespace walk_options
