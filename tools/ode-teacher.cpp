// ode-teacher: walks the simulated quadruped with the paper's teacher (half
// ellipse + IK) and writes SNNS training patterns from the walk.
#include <cstdio>
#include <iostream>
#include <string>

#include "formats/pattern_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/control/gait_io.h"
#include "lib/control/teacher_patterns.h"
#include "lib/control/trials.h"
#include "lib/control/walk_request.h"
#include "tools/walk/walk_options.h"

namespace {

using namespace robot;

const char* const kDetails =
    "Patterns: one per control step c (t = c * dt): the angles measured and the\n"
    "bumpers at t, and the teacher's targets computed at step c and held over\n"
    "[t, t + dt]. Pattern 1 is the settled start pose.\n"
    "With --command-noise the targets executed are the teacher's plus noise and\n"
    "the patterns keep the teacher's targets as outputs (DART). The patterns end\n"
    "where the robot falls.\n"
    "Angles: rotation about the lateral axis (+z = left), right-hand rule, 0 =\n"
    "link straight down with the paw level; a positive hip angle moves the paw\n"
    "backward. The robot walks toward -x (the head).\n"
    "The first --split patterns go to -o and the rest to --test; without\n"
    "--test all patterns go to -o.\n";

std::string pattern_text(const snns::PatternSet& set) {
  return snns::write_pattern_file(set, snns::generated_at_now());
}

void run(const cli::po::variables_map& vm) {
  const long n = vm["patterns"].as<long>();
  const long split = vm["split"].as<long>();
  const bool has_test = vm.count("test") > 0;
  if (n < 1) throw cli::UsageError("--patterns must be at least 1");
  if (n > control::kMaxPatterns)
    throw cli::UsageError("--patterns " + std::to_string(n) + " is more than one walk keeps (" +
                          std::to_string(control::kMaxPatterns) + ")");
  if (has_test && (split < 1 || split >= n))
    throw cli::UsageError("--split must leave patterns for both -o and --test (1 <= K < N)");
  int to_stdout = 0;
  for (const char* o : {"output", "test", "summary", "settings", "log-trajectory", "baselines"})
    if (vm.count(o) && vm[o].as<std::string>() == "-") ++to_stdout;
  if (to_stdout > 1) throw cli::UsageError("only one of -o, --test, --summary, --settings, --log-trajectory can be stdout");
  if (!(vm["input-noise"].as<double>() >= 0)) throw cli::UsageError("--input-noise must not be negative");

  // One teacher trial that labels itself: the walk the runner's trials wire.
  control::WalkSetup setup = walk_options::setup(vm);
  setup.run.control_steps = n;
  const control::TrialSpec spec{control::controller_kind(vm["teacher"].as<std::string>()), -1, 0, setup.seed};
  if (spec.kind == control::ControllerKind::Net) throw cli::UsageError("--teacher must be ellipse, reflex or terrain");
  control::TrialOptions options;
  options.threads = 1;
  options.record = vm.count("log-trajectory") > 0;
  options.label_patterns = true;
  options.labeller = spec.kind;
  std::string sensors = vm["sensors"].as<std::string>();
  if (vm.count("imu")) {
    if (!vm["sensors"].defaulted()) throw cli::UsageError("--imu and --sensors together");
    sensors = "imu";
  }
  try {
    options.label_layout = control::InputLayout::through(sensors);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--sensors: ") + e.what());
  }
  options.input_noise_deg = vm["input-noise"].as<double>();
  options.divergence_ends_walk = false;
  options.measure_reference = false;
  const control::TrialResult walk = control::run_trials(setup, {}, {spec}, options).front();

  std::cerr << summary_text(walk.summary);
  std::fprintf(stderr, "IK: %ld leg solves, %.1f evaluations per solve, max sole error %.3f mm\n", walk.ik.solves,
               walk.ik.solves ? double(walk.ik.evaluations) / walk.ik.solves : 0.0, walk.ik.max_sole_error * 1000);
  snns::PatternSet patterns = control::label_pattern_set({walk}, options.label_layout.inputs());
  const std::size_t count = patterns.patterns.size();
  if (count < static_cast<std::size_t>(n)) {
    std::fprintf(stderr, "the teacher fell at t = %.2f s: %zu patterns, not %ld\n", walk.label_fall_time, count, n);
    if (has_test && static_cast<std::size_t>(split) >= count)
      throw std::runtime_error("the teacher fell before --split patterns; nothing written");
  }
  const std::size_t learn = has_test ? static_cast<std::size_t>(split) : count;
  snns::PatternSet test = patterns;
  test.patterns.assign(patterns.patterns.begin() + learn, patterns.patterns.end());
  patterns.patterns.resize(learn);
  const std::string learn_text = pattern_text(patterns), test_text = has_test ? pattern_text(test) : "";
  if (has_test) cli::write_output(vm["test"].as<std::string>(), test_text);
  cli::write_output(vm["output"].as<std::string>(), learn_text);
  if (vm.count("baselines")) {
    // Of the sets as written, as a reader of the files sees them.
    std::vector<std::string> names{vm["output"].as<std::string>()};
    std::vector<snns::PatternSet> sets{snns::read_pattern_file(learn_text, names[0])};
    if (has_test) names.push_back(vm["test"].as<std::string>()), sets.push_back(snns::read_pattern_file(test_text, names[1]));
    const std::vector<control::PatternBaselines> levels = control::pattern_baselines(sets);
    std::string tsv = "file\tcopy_inputs_mse\tmean_outputs_mse\n";
    char row[64];
    for (std::size_t i = 0; i < levels.size(); ++i) {
      std::snprintf(row, sizeof row, "\t%.6g\t%.6g\n", levels[i].copy_inputs_mse, levels[i].mean_outputs_mse);
      tsv += names[i] + row;
    }
    cli::write_output(vm["baselines"].as<std::string>(), tsv);
  }
  if (options.record) cli::write_output(vm["log-trajectory"].as<std::string>(), walk.trajectory);
  if (vm.count("summary")) cli::write_output(vm["summary"].as<std::string>(), summary_tsv(walk.summary));
  if (vm.count("settings")) cli::write_output(vm["settings"].as<std::string>(), walk_options::settings_tsv(vm));
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = cli::po;
  po::options_description options("Options");
  // clang-format off
  options.add_options()
    ("patterns", po::value<long>()->default_value(6000), "number of patterns = control steps walked")
    ("split", po::value<long>()->default_value(3000), "patterns written to -o; the rest go to --test")
    ("output,o", po::value<std::string>()->default_value("-"), "learning pattern file, - = stdout")
    ("test", po::value<std::string>(), "generalisation pattern file")
    ("log-trajectory", po::value<std::string>(), "full trajectory TSV per control step (see ode-runner --help)")
    ("summary", po::value<std::string>(), "walk summary TSV (- = stdout); always also on stderr")
    ("baselines", po::value<std::string>(),
     "Table 5's reference levels of the sets written, TSV: file, copy_inputs_mse (copying the input angles to "
     "the outputs), mean_outputs_mse (predicting each output's mean over the -o set)")
    ("settings", po::value<std::string>(), "the walk options used, TSV \"option value\" (lengths in cm as given)")
    ("input-noise", po::value<double>()->default_value(0),
     "Gaussian SD (deg) on the angles written as inputs (and, with the imu group, deg and deg/s on the IMU's; "
     "with accel, deg on the accelerometer's direction)")
    ("teacher", po::value<std::string>()->default_value("ellipse"),
     "ellipse (the paper's, open loop), reflex (closed loop: posture reflex and touchdown on contact, "
     "--reflex-*; see ode-runner --help) or terrain (the reflex teacher for uneven ground, --terrain-*)")
    ("sensors", po::value<std::string>()->default_value("bumpers"),
     "the patterns' inputs up to this sensor group: bumpers (16 inputs, the paper's), imu (20: the body's roll, "
     "pitch and their rates), contact (24: each paw's normal force) or accel (27: the body's accelerometer); "
     "the rule below")
    ("imu", "the same as --sensors imu");
  // clang-format on
  walk_options::add(options);
  const std::string details = kDetails + control::GaitIo(robot::RobotModel()).description();
  const cli::ToolInfo info{"ode-teacher", "ode-teacher [options]",
                           "Walks the simulated quadruped (ODE) with the paper's teacher: half-ellipse paw\n"
                           "trajectories turned into joint angles by Powell's method (or the closed-form\n"
                           "IK), tracked by the motor law Vel = -k(theta - theta_d), FMax = tau_max. Writes\n"
                           "the walk as SNNS pattern files (16 inputs or, with --sensors, up to 27; 12\n"
                           "outputs) and prints a summary (distance, drift, roll/pitch, falls, tracking\n"
                           "RMS, bumper duty) on stderr.",
                           details.c_str()};
  return cli::run_tool(info, argc, argv, options, {}, run);
}
