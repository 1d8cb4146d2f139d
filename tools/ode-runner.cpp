// ode-runner: walks the simulated quadruped closed loop with a trained Elman
// net (or the teacher, for comparison) and measures the walk.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lib/cli/io.h"
#include "lib/cli/progress.h"
#include "lib/cli/tool.h"
#include "lib/control/gait_io.h"
#include "lib/control/net_gait_controller.h"
#include "lib/control/plugin_gait_controller.h"
#include "lib/control/selection.h"
#include "lib/control/trials.h"
#include "lib/control/walk_setup.h"
#include "lib/nets/files.h"
#include "formats/pattern_file.h"
#include "formats/timestamp.h"

namespace {

namespace po = cli::po;
using control::ControllerKind;

const char* const kDetails =
    "The net controller: every control step it encodes what the robot measures\n"
    "exactly as ode-teacher writes its patterns (below), runs one JE_Order step\n"
    "of the net (contexts carry over), decodes the outputs into joint targets and\n"
    "holds them as motor targets for the control step. --margin must be the one\n"
    "the training patterns were made with.\n"
    "The plugin controller: the same, with the net exported as C (elman-export\n"
    "--format c --name NAME) and compiled into NAME.so, e.g.\n"
    "cc -std=c99 -O2 -ffp-contract=off -shared -fPIC NAME.c -o NAME.so -lm;\n"
    "it walks exactly as the .net does.\n"
    "The reflex controller: the paper's ellipse with a posture reflex (stance paws\n"
    "higher on the high side and end of the body, by roll and pitch and their\n"
    "rates, --reflex-*) and touchdown on contact (a paw whose bumper closes while\n"
    "it descends stays at that height until its stance; --no-touchdown).\n"
    "--label-patterns: the patterns ode-teacher would write for each visited state\n"
    "(a net's walk: in its input layout), with the outputs the labelling teacher\n"
    "(--labels-from) gives for that state, however the robot was moved: the\n"
    "net's targets (DAgger; --beta mixes in the teacher's), or the teacher's own\n"
    "plus --command-noise (DART). A walk's patterns end where it falls.\n"
    "A walk whose simulation diverges (ODE blowing up, rarely, on a rough floor)\n"
    "ends there and counts as a fall, with a line on stderr.\n"
    "A trial \"walks\" when it does not fall and covers at least 90% of the\n"
    "distance the teacher walks undisturbed under the same robot and gait\n"
    "options (run once for that reference). Trials use seeds S..S+N-1.\n"
    "When stderr is a terminal, it shows the walks done out of all and the time\n"
    "left while they run (nothing of it reaches a file or a pipe).\n"
    "--summary: TSV, one row per trial: the columns of ode-teacher --summary,\n"
    "then controller, trial, seed, push_time_s, phase_rms_*_deg (the net's\n"
    "targets against the teacher's, each gait period compared at its best phase),\n"
    "walks (0/1) and reference_distance_m.\n"
    "--record: TSV per control step, documented in lib/control/trajectory.h:\n"
    "t_s, body x/y/z and roll/pitch/yaw, each link's centre and quaternion,\n"
    "measured and target angles (deg), bumpers.\n";

struct NetFile {
  std::string path;
  std::string text;
};

void print_table(const std::vector<control::ControllerStats>& rows, double reference, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %6s %6s %6s %10s %10s %10s %8s %9s\n", "controller", "trials", "falls",
                "walks", "mean_m", "min_m", "max_m", "period_s", "phase_rms");
  out << line;
  for (const control::ControllerStats& r : rows) {
    std::snprintf(line, sizeof line, "%-28s %6d %6d %6d %10.3f %10.3f %10.3f %8.3f %9.2f\n", r.controller.c_str(),
                  r.trials, r.falls, r.walks, r.distance_sum / r.trials, r.min_distance, r.max_distance,
                  r.period_sum / r.trials, r.rms_sum / r.trials);
    out << line;
  }
  std::snprintf(line, sizeof line, "teacher reference distance %.3f m (walks = no fall and >= %.0f%% of it)\n",
                reference, 100 * control::kWalkFraction);
  out << line;
}

void run(const po::variables_map& vm) {
  control::WalkSetup setup = control::walk_setup(vm);
  const double duration = vm["duration"].as<double>();
  if (!(duration > 0)) throw cli::UsageError("--duration must be positive");
  setup.run.control_steps = std::lround(duration / setup.run.control_step);
  const int trials = vm["trials"].as<int>();
  if (trials < 1) throw cli::UsageError("--trials must be at least 1");

  std::vector<NetFile> net_files;
  if (vm.count("net"))
    for (const std::string& path : vm["net"].as<std::vector<std::string>>()) {
      cli::InputText input = cli::read_input(path);
      net_files.push_back({input.name, std::move(input.text)});
    }
  const std::vector<std::string> plugin_files =
      vm.count("plugin") ? vm["plugin"].as<std::vector<std::string>>() : std::vector<std::string>{};
  std::string kind_name = vm.count("controller") ? vm["controller"].as<std::string>()
                          : !net_files.empty()   ? "net"
                          : !plugin_files.empty() ? "plugin"
                                                  : "ellipse";
  if (kind_name != "net" && kind_name != "plugin" && kind_name != "ellipse" && kind_name != "reflex")
    throw cli::UsageError("--controller must be net, plugin, ellipse or reflex (near \"" + kind_name + "\")");
  const bool plugins = kind_name == "plugin";
  const ControllerKind kind = kind_name == "ellipse"  ? ControllerKind::Teacher
                              : kind_name == "reflex" ? ControllerKind::Reflex
                                                      : ControllerKind::Net;
  if (kind_name == "net" && net_files.empty()) throw cli::UsageError("--controller net needs --net FILE");
  if (plugins && plugin_files.empty()) throw cli::UsageError("--controller plugin needs --plugin FILE.so");
  if (kind_name != "net" && !net_files.empty()) throw cli::UsageError("--net is for --controller net");
  if (!plugins && !plugin_files.empty()) throw cli::UsageError("--plugin is for --controller plugin");
  if (vm.count("best") && kind_name != "net") throw cli::UsageError("--best needs --net files");

  control::TrialOptions options;
  const std::string context = vm["context-init"].as<std::string>();
  if (context != "file") options.context_init = static_cast<float>(cli::parse_number(context, "--context-init"));
  if (plugins && options.context_init)
    throw cli::UsageError("--context-init: a plugin starts from the contexts it was exported with");
  setup.disturbances.sensor_noise_deg = vm["sensor-noise"].as<double>();
  if (!(setup.disturbances.sensor_noise_deg >= 0)) throw cli::UsageError("--sensor-noise must not be negative");
  setup.disturbances.imu_noise_deg = vm["imu-noise"].as<double>();
  if (!(setup.disturbances.imu_noise_deg >= 0)) throw cli::UsageError("--imu-noise must not be negative");
  options.threads = vm["threads"].as<int>();
  options.label_patterns = vm.count("label-patterns") > 0;
  const std::string labeller = vm["labels-from"].as<std::string>();
  if (labeller != "ellipse" && labeller != "reflex")
    throw cli::UsageError("--labels-from must be ellipse or reflex (near \"" + labeller + "\")");
  options.labeller = labeller == "reflex" ? ControllerKind::Reflex : ControllerKind::Teacher;
  if (kind != ControllerKind::Net && vm["labels-from"].defaulted()) options.labeller = kind;
  if (kind != ControllerKind::Net && options.labeller != kind)
    throw cli::UsageError("--labels-from: a teacher's walk is labelled by itself (--controller " + kind_name + ")");
  options.beta = vm["beta"].as<double>();
  if (!(options.beta >= 0 && options.beta <= 1)) throw cli::UsageError("--beta must be in [0, 1]");
  if (options.beta > 0 && !options.label_patterns) throw cli::UsageError("--beta needs --label-patterns");
  if (options.beta > 0 && kind != ControllerKind::Net) throw cli::UsageError("--beta is for --controller net or plugin");
  options.label_imu = vm.count("label-imu") > 0;
  if (options.label_imu && kind == ControllerKind::Net)
    throw cli::UsageError("--label-imu is for the teachers: a net's patterns follow its input count");
  const control::SelectBy select_by = control::select_by_name(vm["best-by"].as<std::string>());

  std::vector<control::GaitNet> nets;
  for (const NetFile& f : net_files) {
    nets::LoadedNet loaded = nets::load_net(f.text, f.path);
    control::check_gait_net(loaded.net, f.path);
    nets.push_back({f.path, std::move(loaded.net), nullptr});
  }
  for (const std::string& path : plugin_files) nets.push_back({path, {}, std::make_shared<control::NetPlugin>(path)});

  std::vector<control::TrialSpec> specs;
  const int controllers = kind == ControllerKind::Net ? static_cast<int>(nets.size()) : 1;
  for (int c = 0; c < controllers; ++c)
    for (int t = 0; t < trials; ++t) specs.push_back({kind, kind == ControllerKind::Net ? c : -1, t, setup.seed + t});
  if (options.label_patterns && kind == ControllerKind::Net && nets.size() > 1) {
    for (const control::GaitNet& n : nets)
      if (control::gait_net_inputs(n) != control::gait_net_inputs(nets.front()))
        throw cli::UsageError("--label-patterns: the nets have different input counts (" + n.name + ")");
  }
  options.record = vm.count("record") > 0;
  if (options.record && specs.size() != 1) throw cli::UsageError("--record needs a single walk (one controller, one trial)");

  // The yardstick of "walks": the teacher's distance, undisturbed, under the
  // same robot and gait options (the ellipse walks themselves when they are that).
  const bool is_reference = kind == ControllerKind::Teacher && setup.disturbances.nominal();
  std::future<double> reference_walk;
  if (!is_reference)
    reference_walk = std::async(std::launch::async, [&setup] {
      control::TrialOptions single;
      single.threads = 1;
      return control::run_trials(control::undisturbed(setup), {}, {{ControllerKind::Teacher, -1, 0, setup.seed}},
                                 single)
          .front()
          .summary.distance;
    });
  cli::TerminalProgress progress(STDERR_FILENO, "walks", specs.size());
  options.on_trial_done = [&progress](std::size_t done) { progress.update(done); };
  std::vector<control::TrialResult> results = control::run_trials(setup, nets, specs, options);
  progress.clear();
  const double reference = is_reference ? results.front().summary.distance : reference_walk.get();
  control::set_reference(results, reference);

  for (const control::TrialResult& r : results)
    if (r.summary.diverged)
      std::fprintf(stderr,
                   "ode-runner: %s, trial %d (seed %llu): the simulation diverged; the walk ended there and counts "
                   "as a fall\n",
                   r.controller.c_str(), r.spec.trial + 1, static_cast<unsigned long long>(r.spec.seed));
  const std::vector<control::ControllerStats> rows = control::summarise(results);
  if (results.size() == 1) {
    const control::TrialResult& r = results.front();
    std::cerr << r.controller << ":\n" << robot::summary_text(r.summary);
    if (r.spec.kind == ControllerKind::Net)
      std::fprintf(stderr, "phase-aligned RMS against the teacher: hip %.2f, knee %.2f, ankle %.2f deg\n",
                   r.phase_rms.joint_deg[0], r.phase_rms.joint_deg[1], r.phase_rms.joint_deg[2]);
    std::fprintf(stderr, "%s (teacher undisturbed %.3f m)\n", r.walks() ? "walks" : "does not walk", reference);
  } else {
    print_table(rows, reference, std::cerr);
  }

  if (vm.count("summary")) {
    std::string tsv = control::trials_tsv_header();
    for (const control::TrialResult& r : results) tsv += control::trials_tsv_row(r);
    cli::write_output(vm["summary"].as<std::string>(), tsv);
  }
  if (options.record) cli::write_output(vm["record"].as<std::string>(), results.front().trajectory);
  if (options.label_patterns) {
    const int inputs = kind == ControllerKind::Net ? control::gait_net_inputs(nets.front())
                       : options.label_imu         ? control::kGaitImuInputs
                                                   : control::kGaitInputs;
    const snns::PatternSet set = control::label_pattern_set(results, inputs);
    if (set.patterns.empty()) throw std::runtime_error("--label-patterns: every walk fell at once; nothing written");
    cli::write_output(vm["label-patterns"].as<std::string>(), snns::write_pattern_file(set, snns::generated_at_now()));
  }
  if (vm.count("selection"))
    cli::write_output(vm["selection"].as<std::string>(), control::selection_tsv(rows, select_by));
  if (vm.count("best")) {
    const int best = control::select_best(rows, select_by);
    if (best < 0)
      throw std::runtime_error(select_by == control::SelectBy::Walks ? "--best: no net walked; nothing written"
                                                                     : "--best: every net fell; nothing written");
    const NetFile& chosen = net_files[rows[best].net];
    std::fprintf(stderr, "best: %s (%.3f m)\n", chosen.path.c_str(), rows[best].mean_distance());
    cli::write_output(vm["best"].as<std::string>(), chosen.text);
  }
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  // clang-format off
  options.add_options()
    ("net", po::value<std::vector<std::string>>(), "trained Elman net (.net, - = stdin); repeat to compare several")
    ("controller", po::value<std::string>(),
     "net, plugin, ellipse (the paper's teacher) or reflex (the closed-loop teacher; default: net with --net, "
     "plugin with --plugin)")
    ("plugin", po::value<std::vector<std::string>>(),
     "a net exported by elman-export --format c --name NAME, compiled into NAME.so (repeatable)")
    ("duration", po::value<double>()->default_value(300), "gait seconds per walk (after settling)")
    ("trials", po::value<int>()->default_value(1), "walks per controller, seeds S..S+N-1")
    ("context-init", po::value<std::string>()->default_value("file"),
     "context units start from the net file's activations ('file', as SNNS) or from VALUE (the paper's 0.2)")
    ("sensor-noise", po::value<double>()->default_value(0), "Gaussian SD (deg) on the angles the net sees")
    ("imu-noise", po::value<double>()->default_value(0),
     "Gaussian SD on the IMU a 20-input net sees (deg on roll and pitch, deg/s on their rates)")
    ("label-patterns", po::value<std::string>(),
     "write every visited state with the teacher's label as SNNS patterns, all walks in trial order, each up to "
     "a fall (DAgger with a net, DART with a teacher and --command-noise)")
    ("labels-from", po::value<std::string>()->default_value("ellipse"),
     "the teacher that labels a net's walk: ellipse or reflex (a teacher's walk: itself)")
    ("beta", po::value<double>()->default_value(0),
     "with --label-patterns: probability per control step that the teacher's targets are executed instead of "
     "the net's (DAgger's mixture)")
    ("label-imu", "a teacher's --label-patterns with the 20 IMU inputs")
    ("summary", po::value<std::string>(), "TSV, one row per trial (- = stdout)")
    ("record", po::value<std::string>(), "full trajectory TSV of the walk (one walk only)")
    ("best", po::value<std::string>(), "write the net --best-by chooses here")
    ("best-by", po::value<std::string>()->default_value("distance"),
     "distance: the net that walks farthest without falling; walks: the one with the most walking trials, then "
     "the fewest falls, then the farthest (for disturbed walks)")
    ("selection", po::value<std::string>(), "TSV, one row per controller: trials, falls, walks, mean/min/max "
                                            "distance, selected (1 for --best's choice; none when all fell)")
    ("threads", po::value<int>()->default_value(0), "parallel walks (0 = one per core)");
  // clang-format on
  control::add_walk_options(options);
  po::positional_options_description positional;
  positional.add("net", -1);
  const std::string details = kDetails + control::GaitIo(robot::RobotModel()).description();
  const cli::ToolInfo info{"ode-runner", "ode-runner [--net FILE|-]... [options]",
                           "Walks the simulated quadruped (ODE) closed loop with trained Elman nets, or with\n"
                           "the half-ellipse teacher (--controller ellipse), under optional disturbances,\n"
                           "and measures the walks: distance, drift, heading, roll/pitch, falls, tracking,\n"
                           "bumper duty, gait period, and the net's phase-aligned difference from the teacher.",
                           details.c_str()};
  return cli::run_tool(info, argc, argv, options, positional, run);
}
