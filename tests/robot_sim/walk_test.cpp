// Short physics runs of the teacher (a few gait cycles).
#include <gtest/gtest.h>

#include <cmath>

#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"

namespace {

using namespace robot;

RunOptions short_run(const Teacher& teacher, long steps) {
  RunOptions o;
  o.control_steps = steps;
  o.start_pose = teacher.start_pose();
  return o;
}

TEST(Simulation, StartsInTheCommandedPoseWithTheSolesJustAboveTheFloor) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  Simulation sim(m, SimulationOptions{}, teacher.start_pose());
  const Angles measured = sim.joint_angles();
  for (int i = 0; i < kJoints; ++i) EXPECT_NEAR(measured[i], teacher.start_pose()[i], 1e-9) << i;
  // Stance soles at y0 = -30 cm below the hips, 2 mm clearance.
  EXPECT_NEAR(sim.body_pose().position[1], 0.075 + 0.30 + 0.002, 1e-5);  // Powell sole error ~1 µm
  const auto links = sim.link_poses();
  ASSERT_EQ(links.size(), 13u);
  EXPECT_EQ(links[0].name, "body");
  EXPECT_EQ(links[3].name, "FL paw");
  // FL paw centre: its sole at x0 - l/2 = -4 cm from the hip (x = -0.20).
  EXPECT_NEAR(links[3].pose.position[0], -0.20 - 0.04, 1e-5);
  EXPECT_NEAR(links[3].pose.position[1], 0.002 + 0.025, 1e-5);  // Powell's sole error
  EXPECT_NEAR(links[3].pose.position[2], 0.10, 1e-12);
}

TEST(Walk, TeacherWalksForwardForThreeCyclesWithoutFalling) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  const WalkSummary s = run_walk(m, short_run(teacher, 240), teacher);
  // Nominal 2l/T = 0.075 m/s; KNOWN-GOOD walks at 0.073-0.074 m/s.
  EXPECT_GT(s.distance, 0.85);
  EXPECT_LT(s.distance, 0.92);
  EXPECT_FALSE(s.fell);
  EXPECT_LT(std::abs(s.lateral_drift), 0.02);
  EXPECT_LT(s.max_roll, 2.0);
  EXPECT_LT(s.max_pitch, 2.0);
  EXPECT_NEAR(s.gait_period, 4.0, 0.1);
  for (double d : s.bumper_duty) EXPECT_NEAR(d, 0.5, 0.05);
  for (double r : s.tracking_rms) EXPECT_LT(r, 4.0);
  EXPECT_EQ(s.control_steps, 240);
  EXPECT_EQ(s.physics_steps, 80 + 960);  // 12.5 ms
}

// A recorder of the loop's timing: observations at t = 0.05 c, targets held.
class Timing : public WalkObserver {
 public:
  void control_step(const Observation& obs, const Angles& targets, const Simulation& sim) override {
    EXPECT_NEAR(obs.time, 0.05 * obs.step, 1e-12);
    EXPECT_NEAR(sim.time(), obs.time, 1e-9);
    last_targets = targets;
    ++control_steps;
  }
  void physics_step(const Simulation& sim, const Angles& targets) override {
    if (sim.time() > 1e-9 && control_steps > 0) {
      for (int i = 0; i < kJoints; ++i) EXPECT_EQ(targets[i], last_targets[i]);
    }
    ++physics_steps;
  }
  Angles last_targets{};
  long control_steps = 0, physics_steps = 0;
};

TEST(Walk, ObservesAtControlInstantsAndHoldsTheTargets) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  Timing timing;
  run_walk(m, short_run(teacher, 20), teacher, &timing);
  EXPECT_EQ(timing.control_steps, 20);
  EXPECT_EQ(timing.physics_steps, 80 + 80);
}

TEST(Walk, TwoSimulationsCoexistAndAgree) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  Simulation a(m, SimulationOptions{}, teacher.start_pose());
  {
    Simulation b(m, SimulationOptions{}, teacher.start_pose());
    for (int k = 0; k < 100; ++k) {
      a.step();
      b.step();
    }
    EXPECT_EQ(a.body_pose().position, b.body_pose().position);
  }
  // a still works after b (and its share of the ODE library) is gone.
  for (int k = 0; k < 10; ++k) a.step();
  EXPECT_TRUE(std::isfinite(a.body_pose().position[1]));
  EXPECT_LT(a.body_pose().position[1], 0.377);  // it sagged onto its paws
  EXPECT_TRUE(a.bumpers()[FL]);
}

TEST(Walk, DivergenceStopsWithTheTimeAndStep) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  RunOptions o = short_run(teacher, 20);
  o.simulation.physics_step = 0.05;
  o.motor.gain = 1e6;
  o.motor.max_torque = 1e12;
  try {
    run_walk(m, o, teacher);
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("physics step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at t = "), std::string::npos) << e.what();
  }
}

TEST(Walk, ADivergenceCanEndTheWalkAsAFall) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  RunOptions o = short_run(teacher, 40);
  o.simulation.max_speed = 0.25;  // m/s: the swing's paws pass it, the settling does not
  o.divergence_ends_walk = true;
  const WalkSummary s = run_walk(m, o, teacher);
  EXPECT_TRUE(s.diverged);
  EXPECT_TRUE(s.fell);
  EXPECT_GT(s.fall_time, 0.0);
  EXPECT_LT(s.fall_time, 2.0);
  EXPECT_LT(s.sim_seconds, 3.0) << "the walk ended at the divergence";
  EXPECT_TRUE(std::isfinite(s.distance));
  const WalkSummary plain = run_walk(m, short_run(teacher, 40), teacher);
  EXPECT_FALSE(plain.diverged);
  EXPECT_FALSE(plain.fell);
}

TEST(Walk, LateralPushRollsTheBodyAndAHardOneTopplesIt) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  RunOptions o = short_run(teacher, 40);
  const WalkSummary plain = run_walk(m, o, teacher);
  o.simulation.pushes = {{0.5, 4.0}};  // N·s toward +z
  const WalkSummary pushed = run_walk(m, o, teacher);
  EXPECT_GT(pushed.max_roll, plain.max_roll + 2);
  EXPECT_FALSE(pushed.fell);
  // A second push is a second disturbance: the walk differs from the one push's.
  o.simulation.pushes = {{0.5, 4.0}, {1.5, -4.0}};
  const WalkSummary twice = run_walk(m, o, teacher);
  EXPECT_NE(twice.lateral_drift, pushed.lateral_drift);
  o.simulation.pushes = {{1.5, -4.0}, {0.5, 4.0}};
  EXPECT_THROW(run_walk(m, o, teacher), std::invalid_argument);
  o.simulation.pushes = {{0.5, 30.0}};  // KNOWN-GOOD §8: 10-60 N·s fall within about 1 s
  const WalkSummary toppled = run_walk(m, o, teacher);
  EXPECT_TRUE(toppled.fell);
  EXPECT_GT(toppled.fall_time, 0.5);
  EXPECT_LT(toppled.fall_time, 1.5);
}

// KNOWN-GOOD §7: with the paper's 50% duty factor only the trot stands; the
// lateral-sequence walk rolls over at 2.35 s.
TEST(Walk, LateralSequenceWalkRollsOverEarly) {
  const RobotModel m;
  TeacherOptions t;
  t.gait.phases = gait_phases("walk");
  Teacher teacher(m, t);
  const WalkSummary s = run_walk(m, short_run(teacher, 80), teacher);
  EXPECT_TRUE(s.fell);
  EXPECT_NEAR(s.fall_time, 2.35, 0.2);
  EXPECT_GT(s.max_roll, 45);
}

TEST(Walk, RoughFloorIsSeededAndChangesTheWalk) {
  const RobotModel m;
  // A fresh teacher per run: Powell's warm start carries over otherwise.
  auto walk = [&](double height, std::uint64_t seed) {
    Teacher teacher(m, TeacherOptions{});
    RunOptions o = short_run(teacher, 200);
    o.simulation.terrain.rough.max_height = height;
    o.simulation.terrain.rough.seed = seed;
    return run_walk(m, o, teacher);
  };
  const WalkSummary a = walk(0.01, 3), b = walk(0.01, 3), other = walk(0.01, 4), flat = walk(0, 3);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.max_roll, b.max_roll);
  EXPECT_NE(a.distance, other.distance);
  EXPECT_NE(a.distance, flat.distance);
  EXPECT_GT(a.max_roll, flat.max_roll);
}

}  // namespace
