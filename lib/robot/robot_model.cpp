#include "lib/robot/robot_model.h"

#include <stdexcept>

#include <boost/math/constants/constants.hpp>

namespace robot {

namespace {
constexpr double kPi = boost::math::constants::pi<double>();
}

double deg(double r) { return r * 180.0 / kPi; }
double rad(double d) { return d * kPi / 180.0; }

const char* leg_name(int leg) {
  static const char* const names[kLegs] = {"FL", "FR", "RL", "RR"};
  return names[leg];
}

const char* joint_name(int joint) {
  static const char* const names[kJointsPerLeg] = {"hip", "knee", "ankle"};
  return names[joint];
}

RobotModel::RobotModel()
    : front_limits{{{rad(-30), rad(90)}, {rad(-120), rad(0)}, {rad(-15), rad(60)}}},
      rear_limits{{{rad(-90), rad(30)}, {rad(0), rad(120)}, {rad(-60), rad(15)}}} {}

std::array<double, 3> RobotModel::hip_position(int leg) const {
  return {is_front(leg) ? -hip_x : hip_x, hip_y, is_left(leg) ? hip_z : -hip_z};
}

PawContact paw_contact_by_name(const std::string& name) {
  if (name == "corners") return PawContact::Corners;
  if (name == "sole") return PawContact::Sole;
  throw std::invalid_argument("unknown paw contact \"" + name + "\" (known: corners, sole)");
}

double RobotModel::total_mass() const {
  return body_mass + kLegs * (thigh_mass + shin_mass + paw_mass);
}

}  // namespace robot
