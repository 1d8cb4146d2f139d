// ode-teacher: walks the simulated quadruped with the paper's teacher (half
// ellipse + IK) and writes SNNS training patterns from the walk.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "formats/pattern_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/control/gait_io.h"
#include "lib/control/rollout.h"
#include "lib/control/teacher_patterns.h"
#include "lib/control/trajectory.h"
#include "lib/control/walk_setup.h"
#include "lib/robot/run_walk.h"
#include "lib/robot/reflex_teacher.h"
#include "lib/robot/teacher.h"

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
  const std::string output = vm["output"].as<std::string>();
  if (n < 1) throw cli::UsageError("--patterns must be at least 1");
  if (has_test && (split < 1 || split >= n))
    throw cli::UsageError("--split must leave patterns for both -o and --test (1 <= K < N)");
  int to_stdout = 0;
  for (const char* o : {"output", "test", "summary", "settings", "log-trajectory"})
    if (vm.count(o) && vm[o].as<std::string>() == "-") ++to_stdout;
  if (to_stdout > 1) throw cli::UsageError("only one of -o, --test, --summary, --settings, --log-trajectory can be stdout");
  const double noise = vm["input-noise"].as<double>();
  if (!(noise >= 0)) throw cli::UsageError("--input-noise must not be negative");

  const control::WalkSetup setup = control::walk_setup(vm);
  RobotModel model = setup.model;
  RunOptions run_options = setup.run;
  run_options.control_steps = n;
  setup.disturbances.apply(setup.seed, model, run_options);
  const std::string teacher_name = vm["teacher"].as<std::string>();
  if (teacher_name != "ellipse" && teacher_name != "reflex")
    throw cli::UsageError("--teacher must be ellipse or reflex (near \"" + teacher_name + "\")");
  Teacher teacher(model, setup.teacher);
  run_options.start_pose = teacher.start_pose();
  std::optional<ReflexTeacher> reflex;
  if (teacher_name == "reflex") reflex.emplace(model, setup.teacher, setup.reflex);
  GaitController& expert = reflex ? static_cast<GaitController&>(*reflex) : teacher;
  control::RolloutOptions rollout_options;
  rollout_options.command_noise_deg = setup.disturbances.command_noise_deg;
  rollout_options.seed = setup.seed;
  control::ExpertRollout rollout(expert, nullptr, rollout_options);

  control::TeacherPatterns patterns(control::GaitIo(model, setup.margin, vm.count("imu") > 0), noise, setup.seed,
                                    &rollout, run_options.fall_angle);
  control::TrajectoryRecorder trajectory;
  std::vector<WalkObserver*> observers{&patterns};
  if (vm.count("log-trajectory")) observers.push_back(&trajectory);
  ObserverList observer(observers);
  const WalkSummary summary = run_walk(model, run_options, rollout, &observer);

  std::cerr << summary_text(summary);
  const IkStatistics& ik = reflex ? reflex->statistics() : teacher.statistics();
  std::fprintf(stderr, "IK: %ld leg solves, %.1f evaluations per solve, max sole error %.3f mm\n", ik.solves,
               ik.solves ? double(ik.evaluations) / ik.solves : 0.0, ik.max_sole_error * 1000);

  if (patterns.fall_time() >= 0) {
    std::fprintf(stderr, "the teacher fell at t = %.2f s: %zu patterns, not %ld\n", patterns.fall_time(),
                 patterns.size(), n);
    if (has_test && static_cast<std::size_t>(split) >= patterns.size())
      throw std::runtime_error("the teacher fell before --split patterns; nothing written");
  }
  const std::size_t learn = has_test ? static_cast<std::size_t>(split) : patterns.size();
  if (has_test) cli::write_output(vm["test"].as<std::string>(), pattern_text(patterns.pattern_set(learn, patterns.size())));
  cli::write_output(output, pattern_text(patterns.pattern_set(0, learn)));
  if (vm.count("log-trajectory")) cli::write_output(vm["log-trajectory"].as<std::string>(), trajectory.text());
  if (vm.count("summary")) cli::write_output(vm["summary"].as<std::string>(), summary_tsv(summary));
  if (vm.count("settings")) cli::write_output(vm["settings"].as<std::string>(), control::walk_settings_tsv(vm));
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
    ("settings", po::value<std::string>(), "the walk options used, TSV \"option value\" (lengths in cm as given)")
    ("input-noise", po::value<double>()->default_value(0),
     "Gaussian SD (deg) on the angles written as inputs (and, with --imu, deg and deg/s on the IMU's)")
    ("teacher", po::value<std::string>()->default_value("ellipse"),
     "ellipse (the paper's, open loop) or reflex (closed loop: posture reflex and touchdown on contact, "
     "--reflex-*; see ode-runner --help)")
    ("imu", "patterns with 20 inputs: the body's roll, pitch and their rates after the bumpers");
  // clang-format on
  control::add_walk_options(options);
  const std::string details = kDetails + control::GaitIo(robot::RobotModel()).description();
  const cli::ToolInfo info{"ode-teacher", "ode-teacher [options]",
                           "Walks the simulated quadruped (ODE) with the paper's teacher: half-ellipse paw\n"
                           "trajectories turned into joint angles by Powell's method (or the closed-form\n"
                           "IK), tracked by the motor law Vel = -k(theta - theta_d), FMax = tau_max. Writes\n"
                           "the walk as SNNS pattern files (16 inputs, 12 outputs) and prints a summary\n"
                           "(distance, drift, roll/pitch, falls, tracking RMS, bumper duty) on stderr.",
                           details.c_str()};
  return cli::run_tool(info, argc, argv, options, {}, run);
}
