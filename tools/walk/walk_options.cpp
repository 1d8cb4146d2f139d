#include "tools/walk/walk_options.h"

#include <cstdio>
#include <sstream>
#include <string>

namespace walk_options {
namespace {

using control::Disturbances;
using control::WalkSetup;

namespace po = cli::po;

// A number option bound to one field of the setup. The field holds SI units;
// the option may count in others (cm), and shows the field's default in them.
struct NumberOption {
  const char* name;
  const char* help;
  double option_per_field;  // e.g. 100 for an option in cm of a field in m
  double& (*field)(WalkSetup&);
};

struct CountOption {
  const char* name;
  const char* help;
  int& (*field)(WalkSetup&);
};

// clang-format off
const NumberOption kNumbers[] = {
  {"margin", "pattern scaling margin m (fraction of the joint range)", 1, [](WalkSetup& s) -> double& { return s.margin; }},
  {"period", "gait period T (s)", 1, [](WalkSetup& s) -> double& { return s.teacher.gait.period; }},
  {"dt", "control step (s)", 1, [](WalkSetup& s) -> double& { return s.run.control_step; }},
  {"x0", "ellipse centre x relative to the hip (cm, + = backward)", 100, [](WalkSetup& s) -> double& { return s.teacher.gait.x0; }},
  {"y0", "ellipse centre y relative to the hip (cm)", 100, [](WalkSetup& s) -> double& { return s.teacher.gait.y0; }},
  {"length", "step length l (cm)", 100, [](WalkSetup& s) -> double& { return s.teacher.gait.length; }},
  {"height", "swing height h (cm)", 100, [](WalkSetup& s) -> double& { return s.teacher.gait.height; }},
  {"physics-step", "dWorldStep size (s)", 1, [](WalkSetup& s) -> double& { return s.run.simulation.physics_step; }},
  {"stop-fudge", "share of tau_max ODE applies at once to a joint on a stop driven away from it (ODE's default: 1)", 1, [](WalkSetup& s) -> double& { return s.run.simulation.stop_fudge_factor; }},
  {"body-mass", "body box mass (kg)", 1, [](WalkSetup& s) -> double& { return s.model.body_mass; }},
  {"hip-z", "lateral hip offset from the centre line (cm)", 100, [](WalkSetup& s) -> double& { return s.model.hip_z; }},
  {"kp", "contact stiffness per point (N/m)", 1, [](WalkSetup& s) -> double& { return s.model.contact.stiffness; }},
  {"kd", "contact damping per point (N s/m)", 1, [](WalkSetup& s) -> double& { return s.model.contact.damping; }},
  {"settle", "seconds holding the start pose", 1, [](WalkSetup& s) -> double& { return s.run.settle_time; }},
  {"gain", "motor law k (1/s)", 1, [](WalkSetup& s) -> double& { return s.run.motor.gain; }},
  {"max-torque", "motor law tau_max (N m)", 1, [](WalkSetup& s) -> double& { return s.run.motor.max_torque; }},
  {"friction", "Coulomb friction mu", 1, [](WalkSetup& s) -> double& { return s.disturbances.friction; }},
  {"payload", "extra body mass (kg)", 1, [](WalkSetup& s) -> double& { return s.disturbances.payload; }},
  {"motor-scale", "factor on every motor's tau_max (weaker motors < 1)", 1, [](WalkSetup& s) -> double& { return s.disturbances.motor_scale; }},
  {"floor-roughness", "rough floor: random boxes up to H (m) on the path; 0 = flat", 1, [](WalkSetup& s) -> double& { return s.disturbances.floor_roughness; }},
  {"stairs", "a flight of stairs ahead, up then down: riser height (cm; 0 = none)", 100, [](WalkSetup& s) -> double& { return s.disturbances.stairs.rise; }},
  {"stairs-tread", "stairs: tread length (cm)", 100, [](WalkSetup& s) -> double& { return s.disturbances.stairs.tread; }},
  {"stairs-start", "stairs: the first riser this far ahead of the body centre's start (cm)", 100, [](WalkSetup& s) -> double& { return s.disturbances.stairs.start; }},
  {"ramp", "a ramp ahead, up, a level top, down: slope (deg; 0 = none)", 1, [](WalkSetup& s) -> double& { return s.disturbances.ramp.angle_deg; }},
  {"ramp-run", "ramp: horizontal length of each slope (cm)", 100, [](WalkSetup& s) -> double& { return s.disturbances.ramp.run; }},
  {"ramp-top", "ramp: length of the level top (cm)", 100, [](WalkSetup& s) -> double& { return s.disturbances.ramp.top; }},
  {"flight-spread", "stairs and ramp: their start moved ahead by up to this, drawn from the seed (cm)", 100, [](WalkSetup& s) -> double& { return s.disturbances.flight_spread; }},
  {"ramp-start", "ramp: its foot this far ahead of the body centre's start (cm)", 100, [](WalkSetup& s) -> double& { return s.disturbances.ramp.start; }},
  {"kick", "every --kick-every s, set the body's horizontal velocity to one drawn uniformly in [-V, V] per axis (m/s; 0 = none)", 1, [](WalkSetup& s) -> double& { return s.disturbances.kick_speed; }},
  {"kick-every", "seconds between kicks (the first at this gait time)", 1, [](WalkSetup& s) -> double& { return s.disturbances.kick_every; }},
  {"push-every", "with --push: instead of one push, one in each S seconds, direction drawn (0 = one push)", 1, [](WalkSetup& s) -> double& { return s.disturbances.push_every; }},
  {"command-noise", "Gaussian SD (deg) added to every executed target angle (DART); the labels stay clean", 1, [](WalkSetup& s) -> double& { return s.disturbances.command_noise_deg; }},
  {"reflex-roll-gain", "reflex teacher: stance paw height per body roll (m/rad)", 1, [](WalkSetup& s) -> double& { return s.reflex.roll_gain; }},
  {"reflex-pitch-gain", "reflex teacher: stance paw height per body pitch (m/rad)", 1, [](WalkSetup& s) -> double& { return s.reflex.pitch_gain; }},
  {"reflex-rate-time", "reflex teacher: weight of roll and pitch rates (s)", 1, [](WalkSetup& s) -> double& { return s.reflex.rate_time; }},
  {"reflex-max-offset", "reflex teacher: largest stance paw offset (cm)", 100, [](WalkSetup& s) -> double& { return s.reflex.max_offset; }},
  {"terrain-y0", "terrain teacher: its ellipse centre y relative to the hip (cm)", 100, [](WalkSetup& s) -> double& { return s.terrain_reflex.y0; }},
  {"terrain-height", "terrain teacher: its swing height (cm)", 100, [](WalkSetup& s) -> double& { return s.terrain_reflex.height; }},
  {"terrain-roll-gain", "terrain teacher: stance paw height per body roll (m/rad)", 1, [](WalkSetup& s) -> double& { return s.terrain_reflex.posture.roll_gain; }},
  {"terrain-pitch-gain", "terrain teacher: stance paw height per body pitch, every leg (m/rad)", 1, [](WalkSetup& s) -> double& { return s.terrain_reflex.posture.pitch_gain; }},
  {"terrain-max-offset", "terrain teacher: largest posture offset (cm)", 100, [](WalkSetup& s) -> double& { return s.terrain_reflex.posture.max_offset; }},
  {"terrain-rate-time", "terrain teacher: weight of roll and pitch rates (s)", 1, [](WalkSetup& s) -> double& { return s.terrain_reflex.posture.rate_time; }},
  {"terrain-heading-gain", "terrain teacher: stride share per rad of yaw, left longer when turned left", 1, [](WalkSetup& s) -> double& { return s.terrain_reflex.heading_gain; }},
  {"terrain-max-heading", "terrain teacher: largest stride share of the heading reflex", 1, [](WalkSetup& s) -> double& { return s.terrain_reflex.max_heading_scale; }},
};

const CountOption kCounts[] = {
  {"quick-iterations", "dWorldQuickStep iterations", [](WalkSetup& s) -> int& { return s.run.simulation.quick_step_iterations; }},
  {"contacts", "contact points per geom pair", [](WalkSetup& s) -> int& { return s.model.contact.max_points; }},
  {"rough-boxes", "number of rough floor boxes", [](WalkSetup& s) -> int& { return s.run.simulation.terrain.rough.boxes; }},
  {"stairs-steps", "stairs: steps up (and as many down)", [](WalkSetup& s) -> int& { return s.disturbances.stairs.steps; }},
};
// clang-format on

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

// "IMPULSE[@TIME]" (N·s, s) into `disturbances`; throws cli::UsageError.
void parse_push(const std::string& text, Disturbances& disturbances) {
  const std::size_t at = text.find('@');
  disturbances.push_impulse = cli::parse_number(text.substr(0, at), "--push");
  if (at != std::string::npos) {
    disturbances.push_time = cli::parse_number(text.substr(at + 1), "--push");
    if (*disturbances.push_time < 0)
      throw cli::UsageError("--push: the time must not be negative (near \"" + text + "\")");
  }
}

}  // namespace

void add(po::options_description& options) {
  WalkSetup defaults;
  // clang-format off
  options.add_options()
    ("seed", po::value<std::uint64_t>()->default_value(defaults.seed), "seed for noise, rough floor and push times")
    ("gait", po::value<std::string>()->default_value("trot"), "trot, walk, pace, bound or pronk")
    ("phases", po::value<std::string>(), "phase offsets FL,FR,RL,RR (fractions of the period), overrides --gait")
    ("ik", po::value<std::string>()->default_value("powell"), "powell or analytic")
    ("no-ik-table", "solve the teacher's IK every control step instead of once per gait phase (the teacher is "
                    "periodic; the table is the default)")
    ("no-touchdown", "reflex teacher without touchdown on contact (posture reflex only)")
    ("solver", po::value<std::string>()->default_value("step"), "step (dWorldStep) or quick (dWorldQuickStep)")
    ("paw-contact", po::value<std::string>()->default_value("sole"),
     "sole (a flat paw as one contact carrying its sole's wrench) or corners (every point ODE finds; "
     "the physics before, with --physics-step 0.005 --motor-rows boxed --no-step-split --stop-fudge 1, "
     "and --no-ik-table for the teacher before)")
    ("motor-rows", po::value<std::string>()->default_value("speculative"),
     "speculative (solve with unbounded motors, again with tau_max only where needed) or boxed")
    ("no-step-split", "keep a physics step whose LCP solve failed instead of redoing it as two half steps")
    ("push", po::value<std::string>(), "lateral push IMPULSE[@TIME] on the body (N s along +z, gait time s; "
                                       "without @TIME a time drawn from the seed)");
  // clang-format on
  for (const NumberOption& o : kNumbers) {
    const double shown = o.field(defaults) * o.option_per_field;
    char text[32];
    std::snprintf(text, sizeof text, "%g", shown);
    options.add_options()(o.name, po::value<double>()->default_value(shown, text), o.help);
  }
  for (const CountOption& o : kCounts)
    options.add_options()(o.name, po::value<int>()->default_value(o.field(defaults)), o.help);
}

WalkSetup setup(const po::variables_map& vm) {
  WalkSetup setup;
  for (const NumberOption& o : kNumbers) o.field(setup) = vm[o.name].as<double>() / o.option_per_field;
  for (const CountOption& o : kCounts) o.field(setup) = vm[o.name].as<int>();
  if (!(setup.model.body_mass > 0)) throw cli::UsageError("--body-mass must be positive");
  if (!(setup.model.hip_z > 0 && setup.model.hip_z < 1)) throw cli::UsageError("--hip-z must be in (0, 100) cm");

  robot::GaitOptions& g = setup.teacher.gait;
  g.phases = robot::gait_phases(vm["gait"].as<std::string>());
  if (vm.count("phases")) g.phases = parse_phases(vm["phases"].as<std::string>());
  setup.teacher.ik.method = robot::ik_method(vm["ik"].as<std::string>());
  setup.teacher.tabulate = vm.count("no-ik-table") == 0;
  setup.reflex.touchdown = vm.count("no-touchdown") == 0;
  if (!(setup.disturbances.push_every >= 0)) throw cli::UsageError("--push-every must not be negative");
  const Disturbances& d = setup.disturbances;
  if (!(d.stairs.rise >= 0)) throw cli::UsageError("--stairs must not be negative");
  if (d.stairs.rise > 0 && !(d.stairs.tread > 0)) throw cli::UsageError("--stairs-tread must be positive");
  if (d.stairs.rise > 0 && !(d.stairs.steps >= 1 && d.stairs.steps <= 100))
    throw cli::UsageError("--stairs-steps must be in 1..100");
  if (!(d.stairs.start >= 0) || !(d.ramp.start >= 0) || !(d.flight_spread >= 0))
    throw cli::UsageError("--stairs-start, --ramp-start and --flight-spread must not be negative");
  if (!(d.ramp.angle_deg >= 0 && d.ramp.angle_deg < 45)) throw cli::UsageError("--ramp must be in [0, 45) deg");
  if (d.ramp.angle_deg > 0 && !(d.ramp.run > 0 && d.ramp.top >= 0))
    throw cli::UsageError("--ramp-run must be positive and --ramp-top not negative");
  if (!(d.kick_speed >= 0)) throw cli::UsageError("--kick must not be negative");
  if (!(d.kick_every > 0)) throw cli::UsageError("--kick-every must be positive");
  if (!(setup.disturbances.command_noise_deg >= 0)) throw cli::UsageError("--command-noise must not be negative");
  setup.run.simulation.solver = robot::solver_by_name(vm["solver"].as<std::string>());
  setup.model.contact.paw_contact = robot::paw_contact_by_name(vm["paw-contact"].as<std::string>());
  setup.run.simulation.motor_rows = robot::motor_rows_by_name(vm["motor-rows"].as<std::string>());
  setup.run.simulation.split_failed_steps = vm.count("no-step-split") == 0;
  setup.seed = vm["seed"].as<std::uint64_t>();
  if (vm.count("push")) parse_push(vm["push"].as<std::string>(), setup.disturbances);
  return setup;
}

std::string settings_tsv(const po::variables_map& vm) {
  std::string tsv = "option\tvalue\n";
  auto row = [&tsv](const std::string& name, const std::string& value) { tsv += name + "\t" + value + "\n"; };
  row("seed", std::to_string(vm["seed"].as<std::uint64_t>()));
  for (const char* name : {"gait", "ik", "solver", "paw-contact", "motor-rows"}) row(name, vm[name].as<std::string>());
  for (const char* name : {"phases", "push"})
    if (vm.count(name)) row(name, vm[name].as<std::string>());
  row("no-ik-table", vm.count("no-ik-table") ? "1" : "0");
  row("no-touchdown", vm.count("no-touchdown") ? "1" : "0");
  row("no-step-split", vm.count("no-step-split") ? "1" : "0");
  for (const NumberOption& o : kNumbers) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", vm[o.name].as<double>());
    row(o.name, text);
  }
  for (const CountOption& o : kCounts) row(o.name, std::to_string(vm[o.name].as<int>()));
  return tsv;
}

}  // namespace walk_options
