#pragma once
// The ODE world built from a RobotModel: 13 boxes (body, and thigh, shin, paw
// per leg), 12 hinges about the lateral axis with the paper's limits as stops,
// a floor plane and the terrain's static boxes (terrain.h). The robot is created in the
// all-zero pose (so that ODE's zero angle is "leg straight down, paw level"),
// then moved to the start pose. Contacts per KNOWN-GOOD §6: dContactApprox1
// with soft ERP/CFM derived from the per-point stiffness and damping and the
// step; the robot's geoms in their own simple space, collided with the floor
// by a broad phase of our own (no self-collision).
//
// The implementation, by concept: simulation.cpp builds the world,
// simulation_floor.cpp the floor and its broad phase, simulation_contacts.cpp
// the contact joints, simulation_motors.cpp the motors and their speculative
// rows, simulation_step.cpp a physics step (and its splitting),
// simulation_sensors.cpp what is read back; simulation_ode.h, private to
// them, holds the ODE objects. Why the defaults are what they are, measured:
// docs/physics.md.
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/robot/robot_model.h"
#include "lib/robot/terrain.h"

struct dxGeom;  // ODE's geom type (dGeomID is dxGeom*)
struct dSurfaceParameters;

namespace robot {

// One physics step of force impulse/h on the body centre.
// Each paw's normal force from the floor, N, per leg (FL, FR, RL, RR).
using PawForces = std::array<double, kLegs>;

struct LateralPush {
  double time = -1;     // s (simulation clock, see start_time); < 0 = none
  double impulse = 0;   // N·s along +z (left); negative = toward -z
};

// legged_gym's push: at `time` the body's horizontal velocity is set to
// `velocity` (x, z), and every link gets the same change, so the robot moves
// on as a whole with its joints' motion kept (as setting a floating base's
// velocity does in a reduced-coordinate simulator).
struct Kick {
  double time = -1;                  // s (simulation clock); < 0 = none
  std::array<double, 2> velocity{};  // m/s, world x and z
};

// A kick as it was applied.
struct AppliedKick {
  double time = 0;                   // s, simulation clock
  std::array<double, 2> velocity{};  // m/s, x and z, as set
  std::array<double, 2> delta_v{};   // m/s, x and z: the change of the body's velocity
  double impulse = 0;                // N·s: the whole robot's mass (payload included) × |delta_v|
};

// dWorldStep (direct LCP, the default) or dWorldQuickStep (iterative: cheaper
// per step, but it drifts, yaws and falls at 5 ms; KNOWN-GOOD §9).
enum class Solver { Step, QuickStep };
// "step" or "quick"; throws std::invalid_argument otherwise.
Solver solver_by_name(const std::string& name);

// How dWorldStep meets the motors' torque limit. Speculative: each step is
// solved with the motor rows of the joints inside their stops unbounded, and
// solved again with the limits only when a motor needed more than its τmax.
// The answer is the same (an unbounded solution within the limits solves the
// bounded problem too; the solution is unique), but ODE factors unbounded
// rows in one go instead of adding them one by one, which is cheaper
// (docs/physics.md). Boxed: the limits always.
enum class MotorRows { Boxed, Speculative };
// "boxed" or "speculative"; throws std::invalid_argument otherwise.
MotorRows motor_rows_by_name(const std::string& name);

struct SimulationOptions {
  // s, one solver step; 4 to a 50 ms control step. With the sole contact and
  // split_failed_steps, 12.5 ms survives every disturbance as often as the
  // physics before (corners, 5 ms, the longest step that held with them) and
  // costs less than 10 ms (docs/physics.md).
  double physics_step = 0.0125;
  Solver solver = Solver::Step;
  MotorRows motor_rows = MotorRows::Speculative;  // dWorldStep only
  // A step in which ODE's LCP solver reports a failure ("LCP internal error")
  // is done again as two half steps. Why: at 10 ms such a step could leave a
  // paw spinning at over 1000 rad/s (a rough-floor walk diverged that way).
  bool split_failed_steps = true;
  // ODE's dParamFudgeFactor: the share of τmax that ODE applies, as an
  // explicit torque for a whole step, to a joint resting on a stop whose
  // motor drives away from it. ODE's 1 kicks a swinging paw (0.3 g·m² about
  // its ankle) with 30 N·m: over 1000 rad/s at 10 or 12.5 ms (a walk with
  // command noise diverged so, its rear ankle on the -60° stop). 0: the
  // stop's own correction lets the joint go and the motor row takes over the
  // next step, as the motor law asks for only a small torque there.
  double stop_fudge_factor = 0;
  int quick_step_iterations = 20;
  double start_time = 0;         // s, the clock at construction
  double start_clearance = 0.002;  // m, lowest paw point above the floor at start
  // Disturbances.
  double payload = 0;        // kg added to the body
  double motor_scale = 1;    // multiplies every motor's maximum force
  std::vector<LateralPush> pushes;  // in time order
  std::vector<Kick> kicks;          // in time order
  Terrain terrain;  // rough floor, stairs, ramp (terrain.h)
  // s, the interval the accelerometer averages over, rounded to whole
  // physics steps (at least one). run_walk sets it to the control step, so
  // that a net reads the mean over what its last command did: one physics
  // step's reading carries the contact springs' impacts, which a sample
  // every control step would alias (as a real IMU's low-pass avoids).
  double accelerometer_window = 0.05;
  // A body faster than this has blown up: step() stops with SimulationError
  // while the state is still finite (ODE itself would abort on NaN).
  double max_speed = 100;           // m/s
  double max_angular_speed = 1000;  // rad/s
};

struct Pose {
  std::array<double, 3> position;  // m, world
  std::array<double, 9> rotation;  // row-major body-to-world matrix
};

struct LinkPose {
  std::string name;  // "body", "FL thigh", ...
  Pose pose;
};

// Thrown when the state becomes non-finite; the message names the time and step.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Simulation {
 public:
  // Throws std::invalid_argument for bad options (non-positive step, ...).
  Simulation(const RobotModel& model, const SimulationOptions& options, const Angles& start_pose);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Motor command of joint i for the next steps: target velocity (rad/s) and
  // maximum force (N·m, before motor_scale).
  void set_motor(int joint, double velocity, double max_force);
  // One physics step: push (if due), collision, dWorldStep (see motor_rows
  // and split_failed_steps). Throws
  // SimulationError, naming the time and step, when the state is not finite
  // or has diverged afterwards.
  void step();

  double time() const;
  long steps() const { return steps_; }
  double physics_step() const { return options_.physics_step; }
  const RobotModel& model() const { return model_; }
  const SimulationOptions& options() const { return options_; }

  Angles joint_angles() const;
  // Contact of each paw with the floor in the last physics step.
  const Bumpers& bumpers() const { return bumpers_; }
  // Each paw's normal force in the last solver step: the component along
  // world up (+y) of the force its contact joints put on it, N; 0 in swing.
  const PawForces& paw_forces() const { return paw_forces_; }
  // Contact of the body box with the floor in the last physics step.
  bool body_floor_contact() const { return body_contact_; }
  int contact_points() const { return contact_points_; }
  // ODE messages (non-fatal solver warnings) since construction; counted
  // process-wide, so they include other Simulations running meanwhile.
  long solver_messages() const;
  Pose body_pose() const;
  // The body's angular velocity, rad/s, world frame.
  std::array<double, 3> body_angular_velocity() const;
  // What an accelerometer at the body's centre reads: the specific force
  // a - g, m/s², in the body's axes (x back, y up, z left when level; a
  // level body at rest reads (0, +g, 0)), a the mean acceleration over the
  // last accelerometer_window (the body's velocity change over it, kicks
  // included). Before a whole window has passed, the robot counts as at
  // rest before construction.
  std::array<double, 3> accelerometer() const;
  std::vector<LinkPose> link_poses() const;
  // The kicks applied so far, in order.
  const std::vector<AppliedKick>& kicks() const { return applied_kicks_; }

 private:
  struct Ode;
  void collide_pair(dxGeom* o1, dxGeom* o2);
  // One solver step of h with push impulse (N·s along +z) on the body;
  // false when ODE's LCP solver reported a failure in it.
  bool advance(double h, double push);
  // One contact point's surface: Coulomb friction and the spring-damper
  // of the step being made.
  dSurfaceParameters point_surface() const;
  // Every motor's maximum force, τmax × motor_scale.
  void bound_motors();
  void add_sole_contacts();
  // Feedback on the paws' contact joints of this solver step (paw_contacts),
  // set once their number is known; paw_forces_ read back from it.
  void watch_paw_contacts();
  void read_paw_forces();
  // dWorldStep with unbounded motor rows; false (state restored) when a
  // motor needed more than its limit.
  bool solve_motors_speculatively(double h);
  void build_floor();
  void index_floor();
  void collide_floor();
  void place(const Angles& pose);
  void kick(const Kick& kick);

  RobotModel model_;
  SimulationOptions options_;
  std::unique_ptr<Ode> ode_;
  long steps_ = 0;
  std::size_t next_push_ = 0;  // index into options_.pushes
  std::size_t next_kick_ = 0;  // index into options_.kicks
  std::vector<AppliedKick> applied_kicks_;
  Bumpers bumpers_{};
  PawForces paw_forces_{};
  bool body_contact_ = false;
  int contact_points_ = 0;
  double soft_erp_ = 0, soft_cfm_ = 0;  // for the solver step being made
  std::array<double, kJoints> motor_max_{};  // N·m, set_motor's, before motor_scale
  long messages_at_start_ = 0;
  // The body's linear velocity (m/s, world) after each of the last
  // accelerometer steps + 1 physics steps, the latest at steps_ % size.
  std::vector<std::array<double, 3>> velocities_;
};

// Roll (about the walking axis, left side up positive), pitch (nose up
// positive) and yaw (about +y; 0 = heading toward -x), in rad.
struct Attitude {
  double roll, pitch, yaw;
};
Attitude attitude(const Pose& pose);

// What an IMU on the body reads (gyro rates about the same axes as the angles).
struct Imu {
  double roll = 0, pitch = 0;            // rad, as attitude()
  double roll_rate = 0, pitch_rate = 0;  // rad/s, positive in the direction of roll and pitch
  double yaw = 0;  // rad, heading as attitude() (toward the left positive): a gyro's integral
};
Imu body_imu(const Simulation& sim);

}  // namespace robot
