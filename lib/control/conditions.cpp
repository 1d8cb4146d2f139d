#include "lib/control/conditions.h"

#include <stdexcept>

namespace control {
namespace {

// One disturbance field changed from the nominal walk.
template <class T>
Condition with(const char* label, T Disturbances::*field, double value, bool quick = false) {
  Condition c{label, {}, quick};
  c.disturbances.*field = value;
  return c;
}

std::vector<Condition> make_conditions() {
  using D = Disturbances;
  return {
      {"none", {}, true},
      with("push 3 N s", &D::push_impulse, 3),
      with("push 5 N s", &D::push_impulse, 5, true),
      with("push 7 N s", &D::push_impulse, 7),
      with("rough floor 2.5 mm", &D::floor_roughness, 0.0025),
      with("rough floor 5 mm", &D::floor_roughness, 0.005, true),
      with("rough floor 1 cm", &D::floor_roughness, 0.01),
      with("friction 0.4", &D::friction, 0.4, true),
      with("friction 0.2", &D::friction, 0.2),
      with("payload 3 kg", &D::payload, 3),
      with("payload 6 kg", &D::payload, 6, true),
      with("sensor noise 0.5 deg", &D::sensor_noise_deg, 0.5),
      with("sensor noise 1 deg", &D::sensor_noise_deg, 1, true),
      with("sensor noise 2 deg", &D::sensor_noise_deg, 2),
      with("motors 50%", &D::motor_scale, 0.5),
  };
}

}  // namespace

const std::vector<Condition>& conditions() {
  static const std::vector<Condition> list = make_conditions();
  return list;
}

const Condition& condition_named(const std::string& label) {
  for (const Condition& c : conditions())
    if (c.label == label) return c;
  throw std::invalid_argument("no condition \"" + label + "\"");
}

}  // namespace control
