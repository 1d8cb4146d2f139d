#include "lib/control/walk_setup.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

namespace control {
namespace {

namespace po = cli::po;

// A double option whose default shows as %g in --help.
po::typed_value<double>* number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return po::value<double>()->default_value(v, text);
}

std::array<double, robot::kLegs> parse_phases(const std::string& text) {
  std::array<double, robot::kLegs> phases{};
  std::istringstream in(text);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    if (n >= robot::kLegs) break;
    phases[n++] = cli::parse_number(item, "--phases");
  }
  if (n != robot::kLegs || in)
    throw cli::UsageError("--phases wants 4 numbers FL,FR,RL,RR (near \"" + text + "\")");
  return phases;
}

}  // namespace

double configure_push(const WalkSetup& setup, std::uint64_t seed, robot::RunOptions& run) {
  if (!setup.push_impulse) return -1;
  double time = 0;
  if (setup.push_time) {
    time = *setup.push_time;
  } else {
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
    const double u = (rng() >> 11) * 0x1.0p-53;
    time = run.control_steps * run.control_step * (0.25 + 0.5 * u);
  }
  run.simulation.push.time = time;
  run.simulation.push.impulse = *setup.push_impulse;
  return time;
}

void parse_push(const std::string& text, WalkSetup& setup) {
  const std::size_t at = text.find('@');
  setup.push_impulse = cli::parse_number(text.substr(0, at), "--push");
  if (at != std::string::npos) {
    setup.push_time = cli::parse_number(text.substr(at + 1), "--push");
    if (*setup.push_time < 0) throw cli::UsageError("--push: the time must not be negative (near \"" + text + "\")");
  }
}

void add_walk_options(po::options_description& options) {
  const robot::RobotModel model;
  const robot::GaitOptions gait;
  const robot::SimulationOptions sim;
  const robot::MotorOptions motor;
  const robot::RunOptions run;
  // clang-format off
  options.add_options()
    ("seed", po::value<std::uint64_t>()->default_value(1), "seed for noise, rough floor and push times")
    ("margin", number(0.1), "pattern scaling margin m (fraction of the joint range)")
    ("gait", po::value<std::string>()->default_value("trot"), "trot, walk, pace, bound or pronk")
    ("phases", po::value<std::string>(), "phase offsets FL,FR,RL,RR (fractions of the period), overrides --gait")
    ("period", number(gait.period), "gait period T (s)")
    ("dt", number(run.control_step), "control step (s)")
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
    ("settle", number(run.settle_time), "seconds holding the start pose")
    ("gain", number(motor.gain), "motor law k (1/s)")
    ("max-torque", number(motor.max_torque), "motor law tau_max (N m)")
    ("payload", number(sim.payload), "extra body mass (kg)")
    ("motor-scale", number(sim.motor_scale), "factor on every motor's tau_max (weaker motors < 1)")
    ("push", po::value<std::string>(), "lateral push IMPULSE[@TIME] on the body (N s along +z, gait time s; "
                                       "without @TIME a time drawn from the seed)")
    ("floor-roughness", number(sim.rough.max_height), "rough floor: random boxes up to H (m) on the path; 0 = flat")
    ("rough-boxes", po::value<int>()->default_value(sim.rough.boxes), "number of rough floor boxes");
  // clang-format on
}

WalkSetup walk_setup(const po::variables_map& vm) {
  WalkSetup setup;
  robot::RobotModel& model = setup.model;
  model.contact.max_points = vm["contacts"].as<int>();
  model.contact.friction = vm["friction"].as<double>();
  model.contact.stiffness = vm["kp"].as<double>();
  model.contact.damping = vm["kd"].as<double>();
  model.body_mass = vm["body-mass"].as<double>();
  model.hip_z = vm["hip-z"].as<double>() / 100;
  if (!(model.body_mass > 0)) throw cli::UsageError("--body-mass must be positive");
  if (!(model.hip_z > 0 && model.hip_z < 1)) throw cli::UsageError("--hip-z must be in (0, 100) cm");

  robot::GaitOptions& g = setup.teacher.gait;
  g.phases = robot::gait_phases(vm["gait"].as<std::string>());
  if (vm.count("phases")) g.phases = parse_phases(vm["phases"].as<std::string>());
  g.period = vm["period"].as<double>();
  g.x0 = vm["x0"].as<double>() / 100;
  g.y0 = vm["y0"].as<double>() / 100;
  g.length = vm["length"].as<double>() / 100;
  g.height = vm["height"].as<double>() / 100;
  setup.teacher.ik.method = robot::ik_method(vm["ik"].as<std::string>());
  setup.teacher.tabulate = vm.count("ik-table") > 0;

  robot::RunOptions& run = setup.run;
  run.control_step = vm["dt"].as<double>();
  run.settle_time = vm["settle"].as<double>();
  robot::SimulationOptions& s = run.simulation;
  s.physics_step = vm["physics-step"].as<double>();
  s.solver = robot::solver_by_name(vm["solver"].as<std::string>());
  s.quick_step_iterations = vm["quick-iterations"].as<int>();
  s.payload = vm["payload"].as<double>();
  s.motor_scale = vm["motor-scale"].as<double>();
  s.rough.max_height = vm["floor-roughness"].as<double>();
  s.rough.boxes = vm["rough-boxes"].as<int>();
  setup.seed = vm["seed"].as<std::uint64_t>();
  s.rough.seed = setup.seed;
  run.motor.gain = vm["gain"].as<double>();
  run.motor.max_torque = vm["max-torque"].as<double>();
  setup.margin = vm["margin"].as<double>();
  if (vm.count("push")) parse_push(vm["push"].as<std::string>(), setup);
  return setup;
}

}  // namespace control
