// Disturbances: the default is the nominal walk, every field departs from
// it, and apply() puts each one where the simulation reads it.
#include "lib/control/disturbances.h"

#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <vector>

namespace {

using control::Disturbances;

TEST(Disturbances, EveryFieldDepartsFromTheNominalWalk) {
  EXPECT_TRUE(Disturbances{}.nominal());
  const std::vector<std::function<void(Disturbances&)>> changes = {
      [](Disturbances& d) { d.friction = 0.4; },        [](Disturbances& d) { d.payload = 6; },
      [](Disturbances& d) { d.motor_scale = 0.5; },     [](Disturbances& d) { d.floor_roughness = 0.005; },
      [](Disturbances& d) { d.push_impulse = 5; },      [](Disturbances& d) { d.push_time = 3; },
      [](Disturbances& d) { d.sensor_noise_deg = 2; },  [](Disturbances& d) { d.stairs.rise = 0.04; },
      [](Disturbances& d) { d.stairs.tread = 0.3; },    [](Disturbances& d) { d.ramp.angle_deg = 5; },
      [](Disturbances& d) { d.kick_speed = 1; },        [](Disturbances& d) { d.kick_every = 10; },
      [](Disturbances& d) { d.flight_spread = 0; },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    Disturbances d;
    changes[i](d);
    EXPECT_FALSE(d.nominal()) << i;
    EXPECT_NE(d, Disturbances{}) << i;
  }
}

TEST(Disturbances, ApplyPutsEachWhereTheSimulationReadsIt) {
  Disturbances d;
  d.friction = 0.4;
  d.payload = 6;
  d.motor_scale = 0.5;
  d.floor_roughness = 0.01;
  d.push_impulse = 7;
  d.push_time = 12.5;
  robot::RobotModel model;
  robot::RunOptions run;
  EXPECT_EQ(d.apply(9, model, run), 12.5);
  EXPECT_EQ(model.contact.friction, 0.4);
  EXPECT_EQ(run.simulation.payload, 6);
  EXPECT_EQ(run.simulation.motor_scale, 0.5);
  EXPECT_EQ(run.simulation.terrain.rough.max_height, 0.01);
  EXPECT_EQ(run.simulation.terrain.rough.seed, 9u);
  ASSERT_EQ(run.simulation.pushes.size(), 1u);
  EXPECT_EQ(run.simulation.pushes[0].time, 12.5);
  EXPECT_EQ(run.simulation.pushes[0].impulse, 7);
}

TEST(Disturbances, RepeatedPushesComeOncePerIntervalBothWays) {
  Disturbances d;
  d.push_impulse = 3;
  d.push_every = 10;
  robot::RobotModel model;
  robot::RunOptions run;
  run.control_steps = 2400;  // 120 s
  const double first = d.apply(4, model, run);
  const std::vector<robot::LateralPush> pushes = run.simulation.pushes;
  ASSERT_EQ(pushes.size(), 12u);
  EXPECT_EQ(first, pushes[0].time);
  int left = 0;
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    EXPECT_GE(pushes[i].time, 10.0 * i + 1);
    EXPECT_LE(pushes[i].time, 10.0 * i + 9);
    EXPECT_EQ(std::abs(pushes[i].impulse), 3);
    left += pushes[i].impulse > 0;
  }
  EXPECT_GT(left, 0);
  EXPECT_LT(left, 12);
  d.apply(4, model, run);
  EXPECT_EQ(run.simulation.pushes.size(), 12u);  // replaced, not added to
  EXPECT_EQ(run.simulation.pushes[5].time, pushes[5].time);
  d.apply(5, model, run);
  EXPECT_NE(run.simulation.pushes[5].time, pushes[5].time);
}

TEST(Disturbances, AnUntimedPushFallsInTheMiddleHalfOfTheWalkByTheSeed) {
  Disturbances d;
  d.push_impulse = 5;
  robot::RobotModel model;
  robot::RunOptions run;
  run.control_steps = 1200;  // 60 s
  const double first = d.apply(1, model, run), again = d.apply(1, model, run), other = d.apply(2, model, run);
  EXPECT_EQ(first, again);
  EXPECT_NE(first, other);
  for (double t : {first, other}) {
    EXPECT_GE(t, 15.0);
    EXPECT_LE(t, 45.0);
  }
  EXPECT_EQ(Disturbances{}.apply(1, model, run), -1) << "no push";
}

TEST(Disturbances, TerrainGoesIntoTheSimulationsTerrain) {
  Disturbances d;
  d.stairs.rise = 0.04;
  d.ramp.angle_deg = 10;
  robot::RobotModel model;
  robot::RunOptions run;
  d.apply(3, model, run);
  EXPECT_EQ(run.simulation.terrain.stairs.rise, 0.04);
  EXPECT_EQ(run.simulation.terrain.stairs.steps, 3);
  EXPECT_EQ(run.simulation.terrain.ramp.angle_deg, 10);
}

// The flight starts up to one stride further ahead, by the seed alone; a
// flat walk's terrain is left as it was.
TEST(Disturbances, TheFlightsStartIsDrawnFromTheSeedWithinTheSpread) {
  Disturbances d;
  d.stairs.rise = 0.04;
  robot::RobotModel model;
  robot::RunOptions run;
  std::vector<double> starts;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    d.apply(seed, model, run);
    const double start = run.simulation.terrain.stairs.start;
    EXPECT_GE(start, 0.5);
    EXPECT_LT(start, 0.5 + 0.3);
    starts.push_back(start);
  }
  const auto [lo, hi] = std::minmax_element(starts.begin(), starts.end());
  EXPECT_LT(*lo, 0.55);  // the whole stride is used
  EXPECT_GT(*hi, 0.75);
  d.apply(7, model, run);
  const double seven = run.simulation.terrain.stairs.start;
  d.apply(7, model, run);
  EXPECT_EQ(run.simulation.terrain.stairs.start, seven);  // the same seed, the same flight
  d.flight_spread = 0;
  d.apply(7, model, run);
  EXPECT_EQ(run.simulation.terrain.stairs.start, 0.5);
  // Kicks and pushes of a seed do not move with the flight.
  Disturbances kicked;
  kicked.kick_speed = 1;
  run.control_steps = 1200;
  kicked.apply(7, model, run);
  const auto kicks = run.simulation.kicks;
  kicked.stairs.rise = 0.04;
  kicked.apply(7, model, run);
  EXPECT_EQ(run.simulation.kicks[0].velocity, kicks[0].velocity);
  Disturbances ramp;
  ramp.ramp.angle_deg = 10;
  ramp.apply(7, model, run);
  EXPECT_EQ(run.simulation.terrain.ramp.start, seven);  // the same draw for either flight
  ramp.flight_spread = -0.1;
  EXPECT_THROW(ramp.apply(7, model, run), std::invalid_argument);
}

// legged_gym's rule: at kick_every, 2 kick_every, ... (not at the walk's
// end), each axis uniform in [-V, V], drawn from the seed alone.
TEST(Disturbances, KicksComeEveryIntervalWithVelocitiesFromTheSeed) {
  Disturbances d;
  d.kick_speed = 1.0;
  robot::RobotModel model;
  robot::RunOptions run;
  run.control_steps = 1200;  // 60 s
  d.apply(7, model, run);
  const std::vector<robot::Kick> kicks = run.simulation.kicks;
  ASSERT_EQ(kicks.size(), 3u);
  double spread = 0;
  for (std::size_t i = 0; i < kicks.size(); ++i) {
    EXPECT_EQ(kicks[i].time, 15.0 * (i + 1));
    for (double v : kicks[i].velocity) {
      EXPECT_LE(std::abs(v), 1.0);
      spread = std::max(spread, std::abs(v));
    }
  }
  EXPECT_GT(spread, 0.2);
  d.apply(7, model, run);
  ASSERT_EQ(run.simulation.kicks.size(), 3u);  // replaced, not added to
  EXPECT_EQ(run.simulation.kicks[1].velocity, kicks[1].velocity);
  EXPECT_TRUE(run.simulation.pushes.empty());
  d.apply(8, model, run);
  EXPECT_NE(run.simulation.kicks[1].velocity, kicks[1].velocity);
  // The push times of a seed do not move when kicks are added.
  Disturbances pushed;
  pushed.push_impulse = 5;
  const double alone = pushed.apply(7, model, run);
  pushed.kick_speed = 1.0;
  EXPECT_EQ(pushed.apply(7, model, run), alone);
  d.kick_every = 20;
  d.apply(7, model, run);
  ASSERT_EQ(run.simulation.kicks.size(), 2u);
  EXPECT_EQ(run.simulation.kicks[1].time, 40.0);
}

}  // namespace
