// ode-runner: walks the simulated quadruped closed loop with a trained Elman
// net (or the teacher, for comparison) and measures the walk.
#include <unistd.h>

#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "formats/error.h"
#include "formats/pattern_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"
#include "lib/cli/progress.h"
#include "lib/cli/tool.h"
#include "lib/control/conditions.h"
#include "lib/control/sweep.h"
#include "lib/control/walk_request.h"
#include "tools/walk/walk_options.h"

namespace {

namespace po = cli::po;

const char* const kDetails =
    "--margin must be the one the training patterns were made with. Trials use\n"
    "seeds S..S+N-1 (--seed, --trials). --label-patterns: see \"Label patterns\";\n"
    "--labels-from names the labelling teacher, --beta mixes in its targets.\n"
    "--condition LABEL (repeatable; --list-conditions prints them): the walks\n"
    "under that named disturbance, every controller's trials in every condition,\n"
    "one trial list, condition by condition; --best and --selection pool them.\n"
    "--sweep FILE (lib/control/sweep.h): its parts' walks (--part: one's), their\n"
    "trial rows to --summary; the other options give the setup every part walks.\n"
    "When stderr is a terminal, it shows the walks done out of all and the time\n"
    "left while they run (nothing of it reaches a file or a pipe).\n";

std::vector<std::string> strings(const po::variables_map& vm, const char* name) {
  return vm.count(name) ? vm[name].as<std::vector<std::string>>() : std::vector<std::string>{};
}

// The options as a request for the library.
control::WalkRequest request(const po::variables_map& vm) {
  control::WalkRequest r;
  r.setup = walk_options::setup(vm);
  r.setup.disturbances.sensor_noise_deg = vm["sensor-noise"].as<double>();
  r.setup.disturbances.imu_noise_deg = vm["imu-noise"].as<double>();
  if (vm.count("controller")) r.controller = vm["controller"].as<std::string>();
  for (const std::string& path : strings(vm, "net")) {
    cli::InputText input = cli::read_input(path);
    r.nets.push_back({input.name, std::move(input.text)});
  }
  r.plugins = strings(vm, "plugin");
  r.duration = vm["duration"].as<double>();
  r.trials = vm["trials"].as<int>();
  r.conditions = strings(vm, "condition");
  const std::string context = vm["context-init"].as<std::string>();
  if (context != "file") r.context_init = static_cast<float>(cli::parse_number(context, "--context-init"));
  r.threads = vm["threads"].as<int>();
  r.label_patterns = vm.count("label-patterns") > 0;
  if (!vm["labels-from"].defaulted()) r.labeller = vm["labels-from"].as<std::string>();
  r.beta = vm["beta"].as<double>();
  r.label_sensors = vm["label-sensors"].as<std::string>();
  if (vm.count("label-imu")) {
    if (!vm["label-sensors"].defaulted()) throw cli::UsageError("--label-imu and --label-sensors together");
    r.label_sensors = "imu";
  }
  r.record = vm.count("record") > 0;
  if (vm.count("filmstrip")) r.filmstrip = control::FilmstripOptions{vm["film-from"].as<double>()};
  r.select_by = control::select_by_name(vm["best-by"].as<std::string>());
  return r;
}

po::options_description own_options();

// The trial rows of a sweep's parts (or of one), one run after another.
void run_sweep(const po::variables_map& vm) try {
  const cli::InputText file = cli::read_input(vm["sweep"].as<std::string>());
  const control::Sweep sweep = control::read_sweep(file.text, file.name);
  if (vm.count("list-parts")) {
    for (const control::SweepPart& part : sweep.parts) std::cout << part.name << "\n";
    return;
  }
  const po::options_description own = own_options();
  for (const auto& [name, value] : vm)  // what the sweep sets, and what it does not write
    if (!value.defaulted() && (name == "seed" || own.find_nothrow(name, false)) &&
        !std::set<std::string>{"sweep", "part", "summary", "threads"}.count(name))
      throw cli::UsageError("--" + name + " with --sweep: the sweep gives each part's walks, written to --summary");
  const auto parts = control::part_requests(sweep, request(vm), [](const std::string& path) {
    return cli::read_input(path).text;
  }, vm.count("part") ? vm["part"].as<std::string>() : "");
  long walks = 0;
  for (const control::WalkRequest& part : parts) walks += part.walks();
  cli::TerminalProgress progress(STDERR_FILENO, "walks", static_cast<std::size_t>(walks));
  const control::SweepReport report = control::run_parts(parts, [&progress](std::size_t done) { progress.update(done); });
  progress.clear();
  std::cerr << report.text;
  if (vm.count("summary")) cli::write_output(vm["summary"].as<std::string>(), report.trials_tsv);
} catch (const stats::TableError& e) {
  throw snns::FileError(e.file(), e.line(), e.message(), e.near());
}

void run(const po::variables_map& vm) {
  if (vm.count("sweep")) return run_sweep(vm);
  if (vm.count("part") || vm.count("list-parts")) throw cli::UsageError("--part and --list-parts go with --sweep");
  if (vm.count("list-conditions")) {
    try {
      for (const std::string& label : control::condition_labels(vm["list-conditions"].as<std::string>()))
        std::cout << label << "\n";
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(std::string("--list-conditions: ") + e.what());
    }
    return;
  }
  const std::string if_none = vm["if-none"].as<std::string>();
  if (if_none != "fail" && if_none != "skip") throw cli::UsageError("--if-none must be fail or skip");
  if (vm.count("record-floor") && !vm.count("record")) throw cli::UsageError("--record-floor goes with --record");
  const control::WalkRequest req = request(vm);
  try {
    req.validate();
  } catch (const control::RequestError& e) {
    throw cli::UsageError(e.what());
  }
  cli::TerminalProgress progress(STDERR_FILENO, "walks", static_cast<std::size_t>(req.walks()));
  const control::WalkReport report = control::run_request(req, [&progress](std::size_t done) { progress.update(done); });
  progress.clear();
  std::cerr << report.text();

  if (vm.count("summary")) cli::write_output(vm["summary"].as<std::string>(), report.trials_tsv());
  if (req.record) cli::write_output(vm["record"].as<std::string>(), report.results.front().trajectory);
  if (vm.count("record-floor")) cli::write_output(vm["record-floor"].as<std::string>(), report.results.front().floor);
  if (req.filmstrip) cli::write_output(vm["filmstrip"].as<std::string>(), report.results.front().filmstrip);
  if (req.label_patterns)
    cli::write_output(vm["label-patterns"].as<std::string>(),
                      snns::write_pattern_file(control::label_patterns(report), snns::generated_at_now()));
  if (vm.count("selection"))
    cli::write_output(vm["selection"].as<std::string>(), control::selection_tsv(report.stats, req.select_by));
  if (!vm.count("best")) return;
  if (report.best < 0) {
    if (if_none == "skip") return;
    throw std::runtime_error(req.select_by == control::SelectBy::Walks ? "--best: no net walked; nothing written"
                                                                       : "--best: every net fell; nothing written");
  }
  const control::ControllerStats& chosen = report.stats[report.best];
  std::fprintf(stderr, "best: %s (%.3f m)\n", chosen.controller.c_str(), chosen.mean_distance());
  cli::write_output(vm["best"].as<std::string>(), req.nets.at(chosen.net).text);
  if (vm.count("best-name")) cli::write_output(vm["best-name"].as<std::string>(), chosen.controller + "\n");
}

po::options_description own_options() {
  po::options_description options("Options");
  // clang-format off
  options.add_options()
    ("net", po::value<std::vector<std::string>>(), "trained Elman net (.net, - = stdin); repeat to compare several")
    ("controller", po::value<std::string>(),
     "net, plugin, ellipse (the paper's teacher), reflex (the closed-loop teacher) or terrain (the reflex teacher "
     "for uneven ground; default: net with --net, "
     "plugin with --plugin)")
    ("plugin", po::value<std::vector<std::string>>(),
     "a net exported by elman-export --format c --name NAME, compiled into NAME.so (repeatable)")
    ("duration", po::value<double>()->default_value(300), "gait seconds per walk (after settling)")
    ("trials", po::value<int>()->default_value(1), "walks per controller, seeds S..S+N-1")
    ("context-init", po::value<std::string>()->default_value("file"),
     "context units start from the net file's activations ('file', as SNNS) or from VALUE (the paper's 0.2)")
    ("sensor-noise", po::value<double>()->default_value(0), "Gaussian SD (deg) on the angles the net sees")
    ("imu-noise", po::value<double>()->default_value(0),
     "Gaussian SD on the IMU a net of 20 or more inputs sees (deg on roll and pitch, deg/s on their rates; "
     "as a tilt of the accelerometer's direction for 27 inputs)")
    ("label-patterns", po::value<std::string>(),
     "write every visited state with the teacher's label as SNNS patterns, all walks in trial order, each up to "
     "a fall (DAgger with a net, DART with a teacher and --command-noise)")
    ("labels-from", po::value<std::string>()->default_value("ellipse"),
     "the teacher that labels a net's walk: ellipse, reflex or terrain (a teacher's walk: itself)")
    ("beta", po::value<double>()->default_value(0),
     "with --label-patterns: probability per control step that the teacher's targets are executed instead of "
     "the net's (DAgger's mixture)")
    ("label-sensors", po::value<std::string>()->default_value("bumpers"),
     "a teacher's --label-patterns up to this sensor group: bumpers (16 inputs), imu (20), contact (24) or "
     "accel (27); see ode-teacher --help")
    ("label-imu", "the same as --label-sensors imu")
    ("summary", po::value<std::string>(), "TSV, one row per trial (- = stdout)")
    ("record", po::value<std::string>(), "full trajectory TSV of the walk (one walk only)")
    ("record-floor", po::value<std::string>(),
     "with --record: the walk's floor boxes (rough floor, stairs, ramp) as TSV for the viewer "
     "(lib/control/floor_tsv.h)")
    ("filmstrip", po::value<std::string>(), "side-view filmstrip of the walk for gnuplot: 9 frames 0.5 s apart "
                                            "(lib/control/filmstrip.h; one walk only)")
    ("film-from", po::value<double>()->default_value(0), "gait time of the filmstrip's first frame (s)")
    ("best", po::value<std::string>(), "write the net --best-by chooses here")
    ("best-name", po::value<std::string>(), "with --best: write the chosen net's name (its path as given) here")
    ("if-none", po::value<std::string>()->default_value("fail"),
     "when no net qualifies for --best: fail (exit 1) or skip (write nothing)")
    ("condition", po::value<std::vector<std::string>>(), "walk under this named disturbance (repeatable)")
    ("list-conditions", po::value<std::string>()->implicit_value("all"),
     "print the condition labels and exit: all, quick (the short list), robustness (samples/robustness.sh's "
     "table) or terrain (none and issue 23's stairs, ramps, rough floors and kicks)")
    ("best-by", po::value<std::string>()->default_value("distance"),
     "distance: the net that walks farthest without falling; walks: the one with the most walking trials, then "
     "the fewest falls, then the farthest (for disturbed walks)")
    ("selection", po::value<std::string>(), "TSV, one row per controller: trials, falls, walks, mean/min/max "
                                            "distance, selected (1 for --best's choice; none when all fell)")
    ("threads", po::value<int>()->default_value(0), "parallel walks (0 = one per core)")
    ("sweep", po::value<std::string>(), "walk the parts of this sweep (TSV, lib/control/sweep.h)")
    ("part", po::value<std::string>(), "with --sweep: only the part of this name")
    ("list-parts", "with --sweep: print its part names and exit");
  // clang-format on
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options = own_options();
  walk_options::add(options);
  po::positional_options_description positional;
  positional.add("net", -1);
  const std::string details =
      kDetails + control::walks_description() + control::GaitIo(robot::RobotModel()).description();
  const cli::ToolInfo info{"ode-runner", "ode-runner [--net FILE|-]... [options]",
                           "Walks the simulated quadruped (ODE) closed loop with trained Elman nets, or with\n"
                           "the half-ellipse teacher (--controller ellipse), under optional disturbances,\n"
                           "and measures the walks: distance, drift, heading, roll/pitch, falls, tracking,\n"
                           "bumper duty, gait period, and the net's phase-aligned difference from the teacher.",
                           details.c_str()};
  return cli::run_tool(info, argc, argv, options, positional, run);
}
