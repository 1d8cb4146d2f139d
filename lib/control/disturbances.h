#pragma once
// Everything that makes a walk harder than the nominal one, in one value:
// the tools fill it from their options, a trial applies it to its own copies
// of the robot model and run options, and "undisturbed" is the default value.
// A new disturbance is a field here and a line in apply() and operator==
// (disturbances.cpp); its named condition is a line in conditions.cpp, its
// option (if any) one in tools/walk/walk_options.cpp.
#include <cstdint>
#include <optional>

#include "lib/robot/robot_model.h"
#include "lib/robot/run_walk.h"

namespace control {

struct Disturbances {
  double friction = robot::ContactModel{}.friction;  // Coulomb mu of every contact
  double payload = 0;          // kg added to the body
  double motor_scale = 1;      // factor on every motor's tau_max (weaker motors < 1)
  double floor_roughness = 0;  // H, m: rough floor boxes up to H on the path; 0 = flat
  robot::Stairs stairs;        // rise 0 = none (terrain.h: a flight up and down ahead)
  robot::Ramp ramp;            // angle 0 = none (a ramp up and down ahead)
  // The flight's (stairs' or ramp's) start moved ahead by a distance drawn
  // from the seed, uniform in [0, flight_spread): one stride (2l = 0.3 m), so
  // that the paws meet the first riser at any phase of the gait and the 40
  // walks of a cell are not one walk 40 times.
  double flight_spread = 0.3;  // m
  // A lateral push of this impulse (N·s along +z) at push_time (gait time, s),
  // or, without a time, at one drawn from the trial's seed.
  std::optional<double> push_impulse;
  std::optional<double> push_time;
  // With push_every > 0 (s), instead: a push of push_impulse in a direction
  // drawn from the seed (+z or -z) at a time drawn in each push_every of the
  // walk (in its middle 80%, so pushes are at least 0.2 push_every apart).
  double push_every = 0;
  // legged_gym's push: every kick_every seconds of gait time (at kick_every,
  // 2 kick_every, ...) the body's horizontal velocity is set to a vector drawn
  // from the seed, each axis uniform in [-kick_speed, kick_speed]; 0 = none.
  double kick_speed = 0;    // m/s
  double kick_every = 15;   // s (legged_gym's push_interval_s)
  double sensor_noise_deg = 0;  // Gaussian SD on the angles a net sees (the teacher is open loop)
  double imu_noise_deg = 0;     // Gaussian SD on the IMU a net sees: deg on roll and pitch, deg/s on rates
  double command_noise_deg = 0; // Gaussian SD on every executed target (DART's noise)

  bool operator==(const Disturbances& other) const;
  bool operator!=(const Disturbances& other) const { return !(*this == other); }
  bool nominal() const { return *this == Disturbances{}; }

  // Puts them into a trial's model and run options; `seed` lays the rough
  // floor, draws the flight's start, the push time (in the middle half of the walk: the gait
  // established, time left to fall) and the kicks' velocities. Returns the (first) push time, < 0 for
  // none. Sensor, IMU and command noise are the controller's to apply
  // (NetGaitControllerOptions, RolloutOptions).
  double apply(std::uint64_t seed, robot::RobotModel& model, robot::RunOptions& run) const;
};

}  // namespace control
