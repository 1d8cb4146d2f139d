// Building the world: options checked, the ODE world, the robot's bodies and
// hinges in the all-zero pose, then moved to the start pose.
#include "lib/robot/simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lib/robot/simulation_ode.h"

namespace robot {

using simulation_detail::GeomTag;
using simulation_detail::kMaxContactPoints;
using simulation_detail::ode_messages;

Simulation::Simulation(const RobotModel& model, const SimulationOptions& options, const Angles& start_pose)
    : model_(model), options_(options), ode_(std::make_unique<Ode>()) {
  const double h = options.physics_step;
  if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("physics step must be positive");
  const ContactModel& c = model.contact;
  if (c.max_points < 1 || c.max_points > kMaxContactPoints)
    throw std::invalid_argument("contact points per pair must be in 1.." + std::to_string(kMaxContactPoints));
  if (!(c.friction >= 0)) throw std::invalid_argument("friction must not be negative");
  if (!(c.stiffness > 0) || !(c.damping >= 0)) throw std::invalid_argument("contact stiffness must be positive");
  if (options.quick_step_iterations < 1) throw std::invalid_argument("quickStep iterations must be at least 1");
  if (!(options.payload >= 0)) throw std::invalid_argument("payload must not be negative");
  for (std::size_t i = 0; i < options.pushes.size(); ++i) {
    const LateralPush& push = options.pushes[i];
    if (!std::isfinite(push.impulse) ||
        std::abs(push.impulse) / (model.body_mass + options.payload) > options.max_speed / 2)
      throw std::invalid_argument("push impulse too large (it alone would make the state diverge)");
    if (!std::isfinite(push.time) || (i > 0 && push.time < options.pushes[i - 1].time))
      throw std::invalid_argument("push times must be in order");
  }
  for (std::size_t i = 0; i < options.kicks.size(); ++i) {
    const Kick& kick = options.kicks[i];
    if (!std::isfinite(kick.velocity[0]) || !std::isfinite(kick.velocity[1]) ||
        std::hypot(kick.velocity[0], kick.velocity[1]) > options.max_speed / 2)
      throw std::invalid_argument("kick velocity too large (it alone would make the state diverge)");
    if (!std::isfinite(kick.time) || (i > 0 && kick.time < options.kicks[i - 1].time))
      throw std::invalid_argument("kick times must be in order");
  }
  if (!(options.motor_scale >= 0)) throw std::invalid_argument("motor scale must not be negative");
  if (!(options.stop_fudge_factor >= 0 && options.stop_fudge_factor <= 1))
    throw std::invalid_argument("stop fudge factor must be in [0, 1]");
  if (!(options.terrain.rough.max_height >= 0)) throw std::invalid_argument("rough floor height must not be negative");
  if (!(options.accelerometer_window >= 0) || !std::isfinite(options.accelerometer_window))
    throw std::invalid_argument("accelerometer window must not be negative");
  for (double a : start_pose)
    if (!std::isfinite(a)) throw std::invalid_argument("start pose is not finite");
  messages_at_start_ = ode_messages;
  Ode& o = *ode_;
  // ODE's one global random generator would otherwise carry over from
  // earlier runs in the process.
  dRandSetSeed(0);
  o.world = dWorldCreate();
  o.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(o.world, dThreadingImplementationGetFunctions(o.threading), o.threading);
  dWorldSetGravity(o.world, 0, -model.gravity, 0);
  dWorldSetERP(o.world, c.world_erp);
  dWorldSetCFM(o.world, c.world_cfm);
  dWorldSetContactSurfaceLayer(o.world, c.surface_layer);
  dWorldSetContactMaxCorrectingVel(o.world, c.max_correcting_velocity);
  dWorldSetAutoDisableFlag(o.world, 0);
  dWorldSetQuickStepNumIterations(o.world, options.quick_step_iterations);
  o.robot_space = dSimpleSpaceCreate(nullptr);
  o.floor_space = dHashSpaceCreate(nullptr);
  o.contacts = dJointGroupCreate(0);
  build_floor();
  index_floor();

  auto make_box = [&](const Size3& size, double mass, const std::array<double, 3>& at, GeomTag* tag) {
    dBodyID b = dBodyCreate(o.world);
    dMass m;
    dMassSetBoxTotal(&m, mass, size.x, size.y, size.z);
    dBodySetMass(b, &m);
    dBodySetPosition(b, at[0], at[1], at[2]);
    dGeomID g = dCreateBox(o.robot_space, size.x, size.y, size.z);
    dGeomSetBody(g, b);
    dGeomSetData(g, tag);
    return b;
  };
  // All-zero pose, body centre at the origin: legs straight down.
  o.body = make_box(model.body, model.body_mass + options.payload, {0, 0, 0}, &o.body_tag);
  const double l1 = model.thigh_length(), l2 = model.shin_length();
  const Size3* sizes[3] = {&model.thigh, &model.shin, &model.paw};
  const double masses[3] = {model.thigh_mass, model.shin_mass, model.paw_mass};
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto hip = model.hip_position(leg);
    const double joint_y[3] = {hip[1], hip[1] - l1, hip[1] - l1 - l2};
    const double centre_y[3] = {hip[1] - l1 / 2, hip[1] - l1 - l2 / 2, hip[1] - l1 - l2 - model.paw.y / 2};
    dBodyID parent = o.body;
    for (int k = 0; k < 3; ++k) {
      o.link_tags[leg][k] = GeomTag{leg, k};
      dBodyID b = make_box(*sizes[k], masses[k], {hip[0], centre_y[k], hip[2]}, &o.link_tags[leg][k]);
      o.links[leg][k] = b;
      dJointID j = dJointCreateHinge(o.world, nullptr);
      dJointAttach(j, b, parent);  // child first: the angle is the child's rotation
      dJointSetHingeAnchor(j, hip[0], joint_y[k], hip[2]);
      dJointSetHingeAxis(j, 0, 0, 1);
      const Range r = model.limit(leg, k);
      dJointSetHingeParam(j, dParamLoStop, r.lo);
      dJointSetHingeParam(j, dParamHiStop, r.hi);
      dJointSetHingeParam(j, dParamFudgeFactor, options.stop_fudge_factor);
      dJointSetFeedback(j, &o.feedback[joint_index(leg, k)]);
      o.hinges[joint_index(leg, k)] = j;
      parent = b;
    }
  }
  place(start_pose);
  // At rest before construction: the bodies start with no velocity.
  const long window = std::max(1L, std::lround(options.accelerometer_window / h));
  velocities_.assign(window + 1, {0, 0, 0});
}

Simulation::~Simulation() = default;

void Simulation::place(const Angles& pose) {
  Ode& o = *ode_;
  const RobotModel& m = model_;
  // Lowest paw point relative to the body centre, body level.
  double lowest = 0;
  for (int leg = 0; leg < kLegs; ++leg) {
    const double* q = &pose[joint_index(leg, 0)];
    const double a1 = q[0], a2 = a1 + q[1], a3 = a2 + q[2];
    const double ankle_y = m.hip_y - m.thigh_length() * std::cos(a1) - m.shin_length() * std::cos(a2);
    const double bottom = ankle_y - m.paw.y * std::cos(a3) - m.paw.x / 2 * std::abs(std::sin(a3));
    lowest = std::min(lowest, bottom);
  }
  const double body_y = options_.start_clearance - lowest;
  dBodySetPosition(o.body, 0, body_y, 0);
  dMatrix3 R;
  dRSetIdentity(R);
  dBodySetRotation(o.body, R);
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto hip = m.hip_position(leg);
    double x = hip[0], y = body_y + hip[1];
    double a = 0;
    const double lengths[3] = {m.thigh_length(), m.shin_length(), m.paw.y};
    for (int k = 0; k < 3; ++k) {
      a += pose[joint_index(leg, k)];
      const double s = std::sin(a), c = std::cos(a);
      dBodySetPosition(o.links[leg][k], x + lengths[k] / 2 * s, y - lengths[k] / 2 * c, hip[2]);
      dRFromAxisAndAngle(R, 0, 0, 1, a);
      dBodySetRotation(o.links[leg][k], R);
      x += lengths[k] * s;
      y -= lengths[k] * c;
    }
  }
}

long Simulation::solver_messages() const { return ode_messages - messages_at_start_; }

double Simulation::time() const { return options_.start_time + steps_ * options_.physics_step; }

}  // namespace robot
