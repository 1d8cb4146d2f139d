// The default physics against the one before it (corners, boxed motors, 5
// ms): each of its three parts checked on its own, and the measured failure
// that the step split repairs.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"
#include "support/test_support.h"

namespace {

using namespace robot;

WalkSummary walk(const RobotModel& model, long control_steps, const SimulationOptions& simulation) {
  Teacher teacher(model, TeacherOptions{});
  RunOptions o;
  o.control_steps = control_steps;
  o.start_pose = teacher.start_pose();
  o.simulation = simulation;
  o.divergence_ends_walk = true;
  return run_walk(model, o, teacher);
}

TEST(PhysicsModel, SpeculativeMotorRowsSolveAsTheBoxedOnes) {
  RobotModel m;
  SimulationOptions boxed;
  boxed.motor_rows = MotorRows::Boxed;
  const WalkSummary a = walk(m, 200, boxed), b = walk(m, 200, SimulationOptions{});
  // Rounding apart, the same walk: the same LCP solution every step.
  EXPECT_NEAR(a.distance, b.distance, 1e-6);
  EXPECT_NEAR(a.lateral_drift, b.lateral_drift, 1e-6);
  EXPECT_NEAR(a.max_roll, b.max_roll, 1e-4);
  // Weak motors need their limit often: the re-solve keeps it.
  boxed.motor_scale = 0.15;
  SimulationOptions weak;
  weak.motor_scale = 0.15;
  const WalkSummary c = walk(m, 200, boxed), d = walk(m, 200, weak);
  // They fall: the same fall at the same step (the tumble after it
  // multiplies the rounding, so its largest roll is no measure).
  EXPECT_NE(c.distance, a.distance);
  EXPECT_NEAR(c.distance, d.distance, 1e-6);
  ASSERT_TRUE(c.fell);
  EXPECT_TRUE(d.fell);
  EXPECT_EQ(c.fall_time, d.fall_time);
}

TEST(PhysicsModel, TheSoleWalksAsTheCorners) {
  RobotModel corners;
  corners.contact.paw_contact = PawContact::Corners;
  const WalkSummary a = walk(corners, 400, SimulationOptions{}), b = walk(RobotModel{}, 400, SimulationOptions{});
  EXPECT_FALSE(b.fell);
  EXPECT_NEAR(b.distance, a.distance, 0.005 * a.distance);
  EXPECT_LT(std::abs(b.lateral_drift), 0.01);
  // A sole tips only past its bound, the corners' springs give a little
  // before: measured 0.31° against 0.63° of roll.
  EXPECT_LT(b.max_roll, a.max_roll);
  EXPECT_GT(b.max_roll, 0.1);
  for (int leg = 0; leg < kLegs; ++leg) EXPECT_NEAR(b.bumper_duty[leg], a.bumper_duty[leg], 0.02) << leg;
}

// The physics before at 10 ms on the 5 mm floor of seed 15: at 32.08 s
// ODE's LCP fails as the FR paw meets a box edge, and the paw spins up to
// 1444 rad/s. Redone as two half steps, that step is an ordinary one.
TEST(PhysicsModel, AFailedSolveRedoneAsTwoHalfStepsDoesNotDiverge) {
  RobotModel m;
  m.contact.paw_contact = PawContact::Corners;
  SimulationOptions o;
  o.physics_step = 0.01;
  o.motor_rows = MotorRows::Boxed;
  o.stop_fudge_factor = 1;
  o.terrain.rough.max_height = 0.005;
  o.terrain.rough.seed = 15;
  o.split_failed_steps = false;
  const WalkSummary kept = walk(m, 660, o);
  EXPECT_TRUE(kept.diverged);
  EXPECT_NEAR(kept.fall_time, 32.1, 0.1);
  o.split_failed_steps = true;
  const WalkSummary split = walk(m, 660, o);
  EXPECT_FALSE(split.diverged);
  EXPECT_GT(split.distance, 2.3);
}

// ODE's own stop fudge factor (1) kicks the RL paw off its -60° stop with
// 30 N·m for a whole step when command noise puts the target just above the
// stop: the walk diverges at 0.36 s (at 10 ms and at 12.5 ms alike).
TEST(PhysicsModel, NoTorqueKickAtTheStopsKeepsACommandNoiseWalkFinite) {
  const std::string dir = test_support::temp_dir();
  const std::string walk = test_support::tool_path("ode-teacher") +
                           " --patterns 200 --command-noise 2 -o " + dir + "/l.pat --summary " + dir + "/s.tsv";
  const auto kicked = test_support::run(walk + " --stop-fudge 1");
  EXPECT_EQ(kicked.exit_code, 1);
  EXPECT_NE(kicked.err.find("diverged"), std::string::npos) << kicked.err;
  const auto released = test_support::run(walk);
  EXPECT_EQ(released.exit_code, 0) << released.err;
}

}  // namespace
