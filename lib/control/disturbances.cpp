#include "lib/control/disturbances.h"

#include <random>
#include <stdexcept>

namespace control {

bool Disturbances::operator==(const Disturbances& o) const {
  return friction == o.friction && payload == o.payload && motor_scale == o.motor_scale &&
         floor_roughness == o.floor_roughness && stairs == o.stairs && ramp == o.ramp &&
         flight_spread == o.flight_spread &&
         kick_speed == o.kick_speed && kick_every == o.kick_every && push_impulse == o.push_impulse && push_time == o.push_time &&
         push_every == o.push_every && sensor_noise_deg == o.sensor_noise_deg && imu_noise_deg == o.imu_noise_deg &&
         command_noise_deg == o.command_noise_deg;
}

double Disturbances::apply(std::uint64_t seed, robot::RobotModel& model, robot::RunOptions& run) const {
  model.contact.friction = friction;
  robot::SimulationOptions& s = run.simulation;
  s.payload = payload;
  s.motor_scale = motor_scale;
  s.terrain.rough.max_height = floor_roughness;
  s.terrain.rough.seed = seed;
  s.terrain.stairs = stairs;
  s.terrain.ramp = ramp;
  if (stairs.rise != 0 || ramp.angle_deg != 0) {
    if (!(flight_spread >= 0)) throw std::invalid_argument("the flight's spread must not be negative");
    std::mt19937_64 rng(seed ^ 0xbb67ae8584caa73bULL);  // a stream of its own, as the kicks'
    const double ahead = flight_spread * ((rng() >> 11) * 0x1.0p-53);
    s.terrain.stairs.start += ahead;
    s.terrain.ramp.start += ahead;
  }
  const double duration = run.control_steps * run.control_step;
  s.kicks.clear();
  if (kick_speed != 0) {
    if (!(kick_speed > 0) || !(kick_every > 0)) throw std::invalid_argument("kick speed and interval must be positive");
    // A stream of its own, so that adding kicks leaves the push times as they were.
    std::mt19937_64 rng(seed ^ 0x6a09e667f3bcc909ULL);
    auto uniform = [&rng] { return (rng() >> 11) * 0x1.0p-53; };
    for (double time = kick_every; time < duration; time += kick_every) {
      const double vx = kick_speed * (2 * uniform() - 1);
      s.kicks.push_back({time, {vx, kick_speed * (2 * uniform() - 1)}});
    }
  }
  s.pushes.clear();
  if (!push_impulse) return -1;
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  auto uniform = [&rng] { return (rng() >> 11) * 0x1.0p-53; };
  if (push_every > 0) {
    for (double start = 0; start + push_every <= duration; start += push_every) {
      const double time = start + push_every * (0.1 + 0.8 * uniform());
      s.pushes.push_back({time, uniform() < 0.5 ? -*push_impulse : *push_impulse});
    }
    return s.pushes.empty() ? -1 : s.pushes.front().time;
  }
  const double time = push_time ? *push_time : duration * (0.25 + 0.5 * uniform());
  s.pushes.push_back({time, *push_impulse});
  return time;
}

}  // namespace control
