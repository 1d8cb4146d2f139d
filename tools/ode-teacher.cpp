// ode-teacher: walks the simulated quadruped with the paper's teacher (half
// ellipse + IK) and writes SNNS training patterns from the walk.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "formats/pattern_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/robot/pattern_scaling.h"
#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"

namespace {

using namespace robot;

const char* const kDetails =
    "Patterns: one per control step c (t = c * dt). Inputs (16 units): the 12\n"
    "joint angles measured at t, in the order FL, FR, RL, RR x (hip, knee,\n"
    "ankle), then the 4 bumpers FL, FR, RL, RR (-1 swing, +1 contact of the paw\n"
    "in the last physics step). Outputs (12 units): the teacher's targets\n"
    "computed at step c and held over [t, t + dt], same joint order. Pattern 1\n"
    "is the settled start pose.\n"
    "Scaling: each angle maps linearly from [lo - m R, hi + m R] to [-1, 1],\n"
    "where [lo, hi] are the joint's limits (deg: front hip [-30, 90], knee\n"
    "[-120, 0], ankle [-15, 60]; rear hip [-90, 30], knee [0, 120], ankle\n"
    "[-60, 15]), R = hi - lo and m = --margin.\n"
    "Angles: rotation about the lateral axis (+z = left), right-hand rule, 0 =\n"
    "link straight down with the paw level; a positive hip angle moves the paw\n"
    "backward. The robot walks toward -x (the head).\n"
    "The first --split patterns go to -o and the rest to --test; without\n"
    "--test all patterns go to -o.\n";

// Gaussian noise from a fixed mapping of the 64-bit engine (Box-Muller), so
// a seed gives the same numbers with any standard library.
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    const double u1 = ((rng_() >> 11) + 1) * 0x1.0p-53, u2 = (rng_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.14159265358979323846 * u2);
  }

 private:
  std::mt19937_64 rng_;
};

// Turns each control step into a pattern and, optionally, a trajectory row.
class Recorder : public WalkObserver {
 public:
  Recorder(const PatternScaling& scaling, double noise_deg, std::uint64_t seed, bool log)
      : scaling_(scaling), noise_(rad(noise_deg)), gaussian_(seed), log_(log) {}

  void control_step(const Observation& obs, const Angles& targets, const Simulation& sim) override {
    Angles measured = obs.angles;
    if (noise_ > 0)
      for (double& a : measured) a += noise_ * gaussian_();
    const InputUnits in = scaling_.inputs(measured, obs.bumpers);
    const OutputUnits out = scaling_.outputs(targets);
    snns::Pattern p;
    p.input.assign(in.begin(), in.end());
    p.output.assign(out.begin(), out.end());
    patterns_.push_back(std::move(p));
    if (log_) log_row(obs, targets, sim);
  }

  std::vector<snns::Pattern>& patterns() { return patterns_; }
  std::string trajectory() const { return trajectory_header() + trajectory_.str(); }

 private:
  static std::string trajectory_header() {
    std::string h = "t_s\tx_m\ty_m\tz_m\troll_deg\tpitch_deg\tyaw_deg";
    for (const char* kind : {"measured", "target"})
      for (int leg = 0; leg < kLegs; ++leg)
        for (int j = 0; j < kJointsPerLeg; ++j)
          h += std::string("\t") + kind + "_" + leg_name(leg) + "_" + joint_name(j) + "_deg";
    for (int leg = 0; leg < kLegs; ++leg) h += std::string("\tbumper_") + leg_name(leg);
    return h + "\n";
  }
  void log_row(const Observation& obs, const Angles& targets, const Simulation& sim) {
    const Pose p = sim.body_pose();
    const Attitude a = attitude(p);
    char buf[64];
    auto put = [&](const char* format, double v) {
      std::snprintf(buf, sizeof buf, format, v);
      trajectory_ << buf;
    };
    put("%.3f", obs.time);
    for (double v : p.position) put("\t%.5f", v);
    for (double v : {a.roll, a.pitch, a.yaw}) put("\t%.4f", deg(v));
    for (double v : obs.angles) put("\t%.4f", deg(v));
    for (double v : targets) put("\t%.4f", deg(v));
    for (bool b : obs.bumpers) trajectory_ << '\t' << (b ? 1 : 0);
    trajectory_ << '\n';
  }

  const PatternScaling& scaling_;
  double noise_;
  Gaussian gaussian_;
  bool log_;
  std::vector<snns::Pattern> patterns_;
  std::ostringstream trajectory_;
};

// A double option whose default shows as %g in --help.
cli::po::typed_value<double>* number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return cli::po::value<double>()->default_value(v, text);
}

std::array<double, kLegs> parse_phases(const std::string& text) {
  std::array<double, kLegs> phases{};
  std::istringstream in(text);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (n >= kLegs || used == 0 || used != item.size() || !std::isfinite(v))
      throw cli::UsageError("--phases wants 4 numbers FL,FR,RL,RR (near \"" + text + "\")");
    phases[n++] = v;
  }
  if (n != kLegs) throw cli::UsageError("--phases wants 4 numbers FL,FR,RL,RR (near \"" + text + "\")");
  return phases;
}

std::string pattern_text(std::vector<snns::Pattern> patterns) {
  snns::PatternSet set;
  set.input_units = kInputUnits;
  set.output_units = kOutputUnits;
  set.patterns = std::move(patterns);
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
  int to_stdout = output == "-" ? 1 : 0;
  for (const char* name : {"test", "summary", "log-trajectory"})
    if (vm.count(name) && vm[name].as<std::string>() == "-") ++to_stdout;
  if (to_stdout > 1) throw cli::UsageError("only one of -o, --test, --summary, --log-trajectory can be stdout");
  const double noise = vm["input-noise"].as<double>();
  if (!(noise >= 0)) throw cli::UsageError("--input-noise must not be negative");

  RobotModel model;
  model.contact.max_points = vm["contacts"].as<int>();
  model.contact.friction = vm["friction"].as<double>();
  model.contact.stiffness = vm["kp"].as<double>();
  model.contact.damping = vm["kd"].as<double>();
  model.body_mass = vm["body-mass"].as<double>();
  model.hip_z = vm["hip-z"].as<double>() / 100;
  if (!(model.body_mass > 0)) throw cli::UsageError("--body-mass must be positive");
  if (!(model.hip_z > 0 && model.hip_z < 1)) throw cli::UsageError("--hip-z must be in (0, 100) cm");

  TeacherOptions teacher_options;
  GaitOptions& g = teacher_options.gait;
  g.phases = gait_phases(vm["gait"].as<std::string>());
  if (vm.count("phases")) g.phases = parse_phases(vm["phases"].as<std::string>());
  g.period = vm["period"].as<double>();
  g.x0 = vm["x0"].as<double>() / 100;
  g.y0 = vm["y0"].as<double>() / 100;
  g.length = vm["length"].as<double>() / 100;
  g.height = vm["height"].as<double>() / 100;
  teacher_options.ik.method = ik_method(vm["ik"].as<std::string>());
  teacher_options.tabulate = vm.count("ik-table") > 0;
  Teacher teacher(model, teacher_options);

  RunOptions run_options;
  run_options.control_steps = n;
  run_options.control_step = vm["dt"].as<double>();
  run_options.settle_time = vm["settle"].as<double>();
  run_options.start_pose = teacher.start_pose();
  SimulationOptions& s = run_options.simulation;
  s.physics_step = vm["physics-step"].as<double>();
  s.solver = solver_by_name(vm["solver"].as<std::string>());
  s.quick_step_iterations = vm["quick-iterations"].as<int>();
  s.payload = vm["payload"].as<double>();
  s.motor_scale = vm["motor-scale"].as<double>();
  s.push.time = vm["push-time"].as<double>();
  s.push.impulse = vm["push-impulse"].as<double>();
  s.rough.max_height = vm["rough-height"].as<double>();
  s.rough.boxes = vm["rough-boxes"].as<int>();
  const auto seed = vm["seed"].as<std::uint64_t>();
  s.rough.seed = seed;
  run_options.motor.gain = vm["gain"].as<double>();
  run_options.motor.max_torque = vm["max-torque"].as<double>();

  const PatternScaling scaling(model, vm["margin"].as<double>());
  Recorder recorder(scaling, noise, seed, vm.count("log-trajectory") > 0);
  const WalkSummary summary = run_walk(model, run_options, teacher, &recorder);

  std::cerr << summary_text(summary);
  const IkStatistics& ik = teacher.statistics();
  std::fprintf(stderr, "IK: %ld leg solves, %.1f evaluations per solve, max sole error %.3f mm\n", ik.solves,
               ik.solves ? double(ik.evaluations) / ik.solves : 0.0, ik.max_sole_error * 1000);

  auto& patterns = recorder.patterns();
  if (has_test) {
    std::vector<snns::Pattern> rest(std::make_move_iterator(patterns.begin() + split),
                                    std::make_move_iterator(patterns.end()));
    patterns.resize(split);
    cli::write_output(vm["test"].as<std::string>(), pattern_text(std::move(rest)));
  }
  cli::write_output(output, pattern_text(std::move(patterns)));
  if (vm.count("log-trajectory")) cli::write_output(vm["log-trajectory"].as<std::string>(), recorder.trajectory());
  if (vm.count("summary")) cli::write_output(vm["summary"].as<std::string>(), summary_tsv(summary));
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = cli::po;
  const RobotModel model;
  const GaitOptions gait;
  const SimulationOptions sim;
  const MotorOptions motor;
  const RunOptions run_options;
  po::options_description options("Options");
  // clang-format off
  options.add_options()
    ("patterns", po::value<long>()->default_value(6000), "number of patterns = control steps walked")
    ("split", po::value<long>()->default_value(3000), "patterns written to -o; the rest go to --test")
    ("output,o", po::value<std::string>()->default_value("-"), "learning pattern file, - = stdout")
    ("test", po::value<std::string>(), "generalisation pattern file")
    ("seed", po::value<std::uint64_t>()->default_value(1), "seed for --input-noise and the rough floor")
    ("log-trajectory", po::value<std::string>(), "TSV per control step: body pose, angles, targets (deg), bumpers")
    ("summary", po::value<std::string>(), "walk summary TSV (- = stdout); always also on stderr")
    ("input-noise", number(0), "Gaussian noise SD (deg) on the angles written as inputs")
    ("margin", number(0.1), "scaling margin m (fraction of the joint range)")
    ("gait", po::value<std::string>()->default_value("trot"), "trot, walk, pace, bound or pronk")
    ("phases", po::value<std::string>(), "phase offsets FL,FR,RL,RR (fractions of the period), overrides --gait")
    ("period", number(gait.period), "gait period T (s)")
    ("dt", number(run_options.control_step), "control step (s)")
    ("x0", number(gait.x0 * 100), "ellipse centre x relative to the hip (cm, + = backward)")
    ("y0", number(gait.y0 * 100), "ellipse centre y relative to the hip (cm)")
    ("length", number(gait.length * 100), "step length l (cm)")
    ("height", number(gait.height * 100), "swing height h (cm)")
    ("ik", po::value<std::string>()->default_value("powell"), "powell or analytic")
    ("ik-table", "solve the IK once per gait phase and reuse it (the teacher is periodic)")
    ("physics-step", number(sim.physics_step), "dWorldStep size (s)")
    ("solver", po::value<std::string>()->default_value("step"), "step (dWorldStep) or quick (dWorldQuickStep)")
    ("quick-iterations", po::value<int>()->default_value(sim.quick_step_iterations), "dWorldQuickStep iterations")
    ("body-mass", number(model.body_mass), "body box mass (kg)")
    ("hip-z", number(model.hip_z * 100), "lateral hip offset from the centre line (cm)")
    ("contacts", po::value<int>()->default_value(model.contact.max_points), "contact points per geom pair")
    ("friction", number(model.contact.friction), "Coulomb friction mu")
    ("kp", number(model.contact.stiffness), "contact stiffness per point (N/m)")
    ("kd", number(model.contact.damping), "contact damping per point (N s/m)")
    ("settle", number(run_options.settle_time), "seconds holding the start pose")
    ("gain", number(motor.gain), "motor law k (1/s)")
    ("max-torque", number(motor.max_torque), "motor law tau_max (N m)")
    ("payload", number(sim.payload), "extra body mass (kg)")
    ("motor-scale", number(sim.motor_scale), "factor on every motor's tau_max")
    ("push-time", number(-1), "gait time of a lateral push (s); < 0 = none")
    ("push-impulse", number(0), "push impulse along +z (N s)")
    ("rough-height", number(sim.rough.max_height), "rough floor box height H (m); 0 = flat")
    ("rough-boxes", po::value<int>()->default_value(sim.rough.boxes), "number of rough floor boxes");
  // clang-format on
  const cli::ToolInfo info{"ode-teacher", "ode-teacher [options]",
                           "Walks the simulated quadruped (ODE) with the paper's teacher: half-ellipse paw\n"
                           "trajectories turned into joint angles by Powell's method (or the closed-form\n"
                           "IK), tracked by the motor law Vel = -k(theta - theta_d), FMax = tau_max. Writes\n"
                           "the walk as SNNS pattern files (16 inputs, 12 outputs) and prints a summary\n"
                           "(distance, drift, roll/pitch, falls, tracking RMS, bumper duty) on stderr.",
                           kDetails};
  return cli::run_tool(info, argc, argv, options, {}, run);
}
