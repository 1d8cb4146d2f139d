// Disturbances: the default is the nominal walk, every field departs from
// it, and apply() puts each one where the simulation reads it.
#include "lib/control/disturbances.h"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

namespace {

using control::Disturbances;

TEST(Disturbances, EveryFieldDepartsFromTheNominalWalk) {
  EXPECT_TRUE(Disturbances{}.nominal());
  const std::vector<std::function<void(Disturbances&)>> changes = {
      [](Disturbances& d) { d.friction = 0.4; },        [](Disturbances& d) { d.payload = 6; },
      [](Disturbances& d) { d.motor_scale = 0.5; },     [](Disturbances& d) { d.floor_roughness = 0.005; },
      [](Disturbances& d) { d.push_impulse = 5; },      [](Disturbances& d) { d.push_time = 3; },
      [](Disturbances& d) { d.sensor_noise_deg = 2; },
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
  EXPECT_EQ(run.simulation.rough.max_height, 0.01);
  EXPECT_EQ(run.simulation.rough.seed, 9u);
  EXPECT_EQ(run.simulation.push.time, 12.5);
  EXPECT_EQ(run.simulation.push.impulse, 7);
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

}  // namespace
