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

// The same in the terrain table.
template <class T>
Condition terrain(const char* label, T Disturbances::*field, double value) {
  Condition c = with(label, field, value);
  c.table = ConditionTable::Terrain;
  return c;
}

// The default flight (terrain.h) with risers of `rise` m.
Condition stairs(const char* label, double rise) {
  Condition c{label, {}, false, ConditionTable::Terrain};
  c.disturbances.stairs.rise = rise;
  return c;
}

// The default ramp at `angle` deg.
Condition ramp(const char* label, double angle) {
  Condition c{label, {}, false, ConditionTable::Terrain};
  c.disturbances.ramp.angle_deg = angle;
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
      terrain("rough floor 2 cm", &D::floor_roughness, 0.02),
      terrain("rough floor 3 cm", &D::floor_roughness, 0.03),
      terrain("rough floor 5 cm", &D::floor_roughness, 0.05),
      stairs("stairs 2 cm", 0.02),
      stairs("stairs 4 cm", 0.04),
      stairs("stairs 6 cm", 0.06),
      ramp("ramp 5 deg", 5),
      ramp("ramp 10 deg", 10),
      terrain("kick 0.5 m/s", &D::kick_speed, 0.5),
      terrain("kick 1.0 m/s", &D::kick_speed, 1.0),
      terrain("kick 1.5 m/s", &D::kick_speed, 1.5),
  };
}

}  // namespace

const std::vector<Condition>& conditions() {
  static const std::vector<Condition> list = make_conditions();
  return list;
}

std::vector<std::string> condition_labels(const std::string& list) {
  if (list != "all" && list != "quick" && list != "robustness" && list != "terrain")
    throw std::invalid_argument("no condition list \"" + list + "\" (known: all, quick, robustness, terrain)");
  std::vector<std::string> labels;
  for (const Condition& c : conditions())
    if (list == "all" || (list == "quick" && c.quick) ||
        (list == "robustness" && c.table == ConditionTable::Robustness) ||
        (list == "terrain" && (c.table == ConditionTable::Terrain || c.label == "none")))
      labels.push_back(c.label);
  return labels;
}

const Condition& condition_named(const std::string& label) {
  for (const Condition& c : conditions())
    if (c.label == label) return c;
  throw std::invalid_argument("no condition \"" + label + "\"");
}

}  // namespace control
