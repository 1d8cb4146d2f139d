#include "lib/control/disturbances.h"

#include <random>

namespace control {

bool Disturbances::operator==(const Disturbances& o) const {
  return friction == o.friction && payload == o.payload && motor_scale == o.motor_scale &&
         floor_roughness == o.floor_roughness && push_impulse == o.push_impulse && push_time == o.push_time &&
         sensor_noise_deg == o.sensor_noise_deg;
}

double Disturbances::apply(std::uint64_t seed, robot::RobotModel& model, robot::RunOptions& run) const {
  model.contact.friction = friction;
  robot::SimulationOptions& s = run.simulation;
  s.payload = payload;
  s.motor_scale = motor_scale;
  s.rough.max_height = floor_roughness;
  s.rough.seed = seed;
  if (!push_impulse) return -1;
  double time = 0;
  if (push_time) {
    time = *push_time;
  } else {
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
    const double u = (rng() >> 11) * 0x1.0p-53;
    time = run.control_steps * run.control_step * (0.25 + 0.5 * u);
  }
  s.push.time = time;
  s.push.impulse = *push_impulse;
  return time;
}

}  // namespace control
