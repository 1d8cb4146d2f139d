// The motors: their commands, their torque limit, and the speculative solve
// that leaves the limit out of the LCP where no motor needs it.
#include "lib/robot/simulation.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "lib/robot/simulation_ode.h"

namespace robot {

MotorRows motor_rows_by_name(const std::string& name) {
  if (name == "boxed") return MotorRows::Boxed;
  if (name == "speculative") return MotorRows::Speculative;
  throw std::invalid_argument("unknown motor rows \"" + name + "\" (known: boxed, speculative)");
}

void Simulation::set_motor(int joint, double velocity, double max_force) {
  dJointSetHingeParam(ode_->hinges.at(joint), dParamVel, velocity);
  motor_max_[joint] = max_force;
}

void Simulation::bound_motors() {
  for (int i = 0; i < kJoints; ++i)
    dJointSetHingeParam(ode_->hinges[i], dParamFMax, motor_max_[i] * options_.motor_scale);
}

bool Simulation::solve_motors_speculatively(double h) {
  Ode& o = *ode_;
  const auto before = o.save_bodies();
  // A joint at or past a stop keeps its bound: ODE then applies the motor
  // as an explicit torque, which must stay finite.
  std::array<bool, kJoints> free{};
  std::array<dVector3, kJoints> axis{}, lever{};  // at the step's start, as ODE's Jacobian
  for (int i = 0; i < kJoints; ++i) {
    dJointID j = o.hinges[i];
    const double a = dJointGetHingeAngle(j);
    const Range r = model_.limit(i / kJointsPerLeg, i % kJointsPerLeg);
    free[i] = a > r.lo && a < r.hi;
    dJointSetHingeParam(j, dParamFMax, free[i] ? dInfinity : motor_max_[i] * options_.motor_scale);
    dJointGetHingeAxis(j, axis[i]);
    dVector3 anchor;
    dJointGetHingeAnchor(j, anchor);
    const dReal* p = dBodyGetPosition(dJointGetBody(j, 0));
    for (int k = 0; k < 3; ++k) lever[i][k] = anchor[k] - p[k];
  }
  dWorldStep(o.world, h);
  for (int i = 0; i < kJoints; ++i) {
    if (!free[i]) continue;
    // The torque about the axis on the child: the motor's alone, once the
    // hinge's forces at the anchor are taken out.
    const dJointFeedback& f = o.feedback[i];
    const dReal* r = lever[i];
    const double arm[3] = {r[1] * f.f1[2] - r[2] * f.f1[1], r[2] * f.f1[0] - r[0] * f.f1[2],
                           r[0] * f.f1[1] - r[1] * f.f1[0]};
    double torque = 0;
    for (int k = 0; k < 3; ++k) torque += (f.t1[k] - arm[k]) * axis[i][k];
    if (std::abs(torque) > motor_max_[i] * options_.motor_scale) {
      o.restore_bodies(before);
      return false;
    }
  }
  return true;
}

}  // namespace robot
