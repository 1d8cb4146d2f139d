// One physics step: the push due, collision, the solve (a step whose LCP
// solve failed redone as two half steps), the velocity the accelerometer
// keeps, and the check for a blow-up.
#include "lib/robot/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "lib/robot/simulation_ode.h"

namespace robot {

using simulation_detail::thread_ode_messages;

Solver solver_by_name(const std::string& name) {
  if (name == "step") return Solver::Step;
  if (name == "quick") return Solver::QuickStep;
  throw std::invalid_argument("unknown solver \"" + name + "\" (known: step, quick)");
}

bool Simulation::advance(double h, double push) {
  Ode& o = *ode_;
  const ContactModel& c = model_.contact;
  // Spring-damper per contact point, as ERP/CFM for this step.
  soft_erp_ = h * c.stiffness / (h * c.stiffness + c.damping);
  soft_cfm_ = 1.0 / (h * c.stiffness + c.damping);
  bumpers_ = {};
  body_contact_ = false;
  contact_points_ = 0;
  collide_floor();
  add_sole_contacts();
  watch_paw_contacts();
  if (push != 0) dBodyAddForce(o.body, 0, 0, push / h);
  const long messages = thread_ode_messages;
  if (options_.solver == Solver::QuickStep) {
    bound_motors();
    dWorldQuickStep(o.world, h);
  } else if (options_.motor_rows == MotorRows::Boxed || !solve_motors_speculatively(h)) {
    bound_motors();
    dWorldStep(o.world, h);
  }
  read_paw_forces();
  dJointGroupEmpty(o.contacts);
  return thread_ode_messages == messages;
}

void Simulation::kick(const Kick& kick) {
  Ode& o = *ode_;
  const dReal* v = dBodyGetLinearVel(o.body);
  AppliedKick applied;
  applied.time = time();
  applied.velocity = kick.velocity;
  applied.delta_v = {kick.velocity[0] - v[0], kick.velocity[1] - v[2]};
  double mass = 0;
  auto add = [&](dBodyID b) {
    const dReal* w = dBodyGetLinearVel(b);
    dBodySetLinearVel(b, w[0] + applied.delta_v[0], w[1], w[2] + applied.delta_v[1]);
    dMass m;
    dBodyGetMass(b, &m);
    mass += m.mass;
  };
  add(o.body);
  for (const auto& leg : o.links)
    for (dBodyID b : leg) add(b);
  applied.impulse = mass * std::hypot(applied.delta_v[0], applied.delta_v[1]);
  applied_kicks_.push_back(applied);
}

void Simulation::step() {
  Ode& o = *ode_;
  const double h = options_.physics_step;
  const double t = time();
  for (; next_kick_ < options_.kicks.size() && t + h / 2 >= options_.kicks[next_kick_].time; ++next_kick_)
    if (options_.kicks[next_kick_].time >= 0) kick(options_.kicks[next_kick_]);
  double push = 0;
  for (; next_push_ < options_.pushes.size() && t + h / 2 >= options_.pushes[next_push_].time; ++next_push_)
    if (options_.pushes[next_push_].time >= 0) push += options_.pushes[next_push_].impulse;
  if (options_.split_failed_steps) {
    const auto before = o.save_bodies();
    if (!advance(h, push)) {
      o.restore_bodies(before);
      advance(h / 2, push);
      advance(h / 2, 0);
    }
  } else {
    advance(h, push);
  }
  ++steps_;
  const dReal* v = dBodyGetLinearVel(o.body);
  velocities_[steps_ % velocities_.size()] = {v[0], v[1], v[2]};
  // ODE aborts the process on a non-finite quaternion inside dWorldStep, so
  // a blow-up must be stopped while the state is still finite: a speed far
  // beyond anything a walk produces counts as diverged.
  double fastest = 0, spin = 0;
  bool finite = true;
  auto check = [&](dBodyID b) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int i = 0; i < 3; ++i) finite = finite && std::isfinite(p[i]) && std::isfinite(v[i]) && std::isfinite(w[i]);
    fastest = std::max(fastest, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    spin = std::max(spin, std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  };
  check(o.body);
  for (const auto& leg : o.links)
    for (dBodyID b : leg) check(b);
  if (finite && fastest <= options_.max_speed && spin <= options_.max_angular_speed) return;
  // The message is made only here: formatting it every step cost more than
  // the check.
  char text[192];
  if (!finite)
    std::snprintf(text, sizeof text, "simulation state is not finite at t = %.3f s (physics step %ld)", t + h, steps_);
  else
    std::snprintf(text, sizeof text,
                  "simulation diverged (speed %.3g m/s, spin %.3g rad/s) at t = %.3f s (physics step %ld)", fastest,
                  spin, t + h, steps_);
  throw SimulationError(text);
}

}  // namespace robot
