#include "lib/robot/ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lib/robot/teacher.h"

namespace {

using namespace robot;

TEST(Ik, ForwardKinematicsOfTheZeroPoseIsStraightDown) {
  const RobotModel m;
  const PawPoint p = sole_position(m, {0, 0, 0});
  EXPECT_NEAR(p.x, 0, 1e-15);
  EXPECT_NEAR(p.y, -0.35, 1e-15);  // thigh 15 + shin 15 + paw 5 cm
  // Hip +90°: the leg points toward +x.
  const PawPoint q = sole_position(m, {rad(90), 0, 0});
  EXPECT_NEAR(q.x, 0.35, 1e-12);
  EXPECT_NEAR(q.y, 0, 1e-12);
}

TEST(Ik, AnalyticSolutionHitsTheTargetWithTheKneesTowardTheCentre) {
  const RobotModel m;
  const Gait gait(GaitOptions{});
  for (int leg = 0; leg < kLegs; ++leg)
    for (int c = 0; c < 80; ++c) {
      const double t = 0.05 * c;
      const PawPoint target = gait.paw_target(leg, t);
      const LegIkResult r = analytic_leg_ik(m, leg, target);
      EXPECT_LT(r.sole_error, 1e-9) << leg_name(leg) << " t = " << t;
      const double knee = r.angles[Knee];
      if (is_front(leg)) {
        EXPECT_LT(knee, 0);
      } else {
        EXPECT_GT(knee, 0);
      }
      const double tilt = r.angles[0] + r.angles[1] + r.angles[2];
      const Range ankle = m.limit(leg, Ankle);
      const bool at_stop = std::abs(r.angles[Ankle] - ankle.lo) < 1e-12 || std::abs(r.angles[Ankle] - ankle.hi) < 1e-12;
      if (!at_stop) {
        EXPECT_NEAR(tilt, 0, 1e-12) << "paw level";
      }
    }
}

TEST(Ik, RearAnkleHitsItsStopAtTheTopOfTheSwing) {
  const RobotModel m;
  // Near the top of the swing a level rear paw would need an ankle angle below
  // the -60° stop. With equal thigh and shin it is minus the front hip angle
  // for the same target, whose maximum KNOWN-GOOD §10 gives as 72.9°.
  const Gait gait(GaitOptions{});
  const double l = 0.15;
  double most = 0;
  PawPoint worst{};
  for (int c = 0; c < 80; ++c) {  // the control instants
    const PawPoint p = gait.paw_target(RL, 0.05 * c);
    const double ankle_y = p.y + m.paw_height();
    const double knee = std::acos((p.x * p.x + ankle_y * ankle_y - 2 * l * l) / (2 * l * l));
    const double hip = std::atan2(p.x, -ankle_y) - std::atan2(l * std::sin(knee), l + l * std::cos(knee));
    if (-(hip + knee) < most) most = -(hip + knee), worst = p;
  }
  EXPECT_NEAR(deg(most), -72.9, 0.1);
  const LegIkResult r = analytic_leg_ik(m, RL, worst);
  EXPECT_NEAR(deg(r.angles[Ankle]), -60, 1e-9);
  EXPECT_LT(r.sole_error, 1e-9);
  // Hip and knee re-solved with the ankle at its stop: the toe tilts up, by
  // less than the 12.9° the level pose would leave.
  const double tilt = deg(r.angles[0] + r.angles[1] + r.angles[2]);
  EXPECT_GT(tilt, 1);
  EXPECT_LT(tilt, 12.95);
}

// Target ranges over a cycle at the control instants (KNOWN-GOOD §10).
TEST(Ik, TeacherTargetRangesMatchTheKnownGoodTable) {
  const RobotModel m;
  const Gait gait(GaitOptions{});
  const double expected[2][3][2] = {{{23.4, 72.9}, {-112.0, -48.9}, {0.7, 55.9}},
                                    {{-55.9, -0.7}, {48.9, 112.2}, {-60.0, -23.4}}};
  for (int leg = 0; leg < kLegs; ++leg) {
    double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
    for (int c = 0; c < 80; ++c) {
      const LegIkResult r = analytic_leg_ik(m, leg, gait.paw_target(leg, 0.05 * c));
      for (int j = 0; j < 3; ++j) lo[j] = std::min(lo[j], deg(r.angles[j])), hi[j] = std::max(hi[j], deg(r.angles[j]));
    }
    const auto& e = expected[is_front(leg) ? 0 : 1];
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(lo[j], e[j][0], 0.06) << leg_name(leg) << " " << joint_name(j);
      EXPECT_NEAR(hi[j], e[j][1], 0.06) << leg_name(leg) << " " << joint_name(j);
    }
  }
}

TEST(Ik, OutOfReachIsAnError) {
  const RobotModel m;
  EXPECT_THROW(analytic_leg_ik(m, FL, {0.0, -0.36}), std::domain_error);
  TeacherOptions o;
  o.gait.y0 = -0.34;  // the stance ends would need hip-ankle > 30 cm
  EXPECT_THROW(Teacher(m, o), std::invalid_argument);
}

// The paper's method against the closed form, warm-started along three
// cycles as the teacher uses it (cold start at t = 0).
TEST(Ik, PowellMatchesTheAnalyticSolutionOverWholeCycles) {
  const RobotModel m;
  const Gait gait(GaitOptions{});
  Ik ik(m, IkOptions{});
  double worst_sole = 0, worst_gap = 0, worst_angle = 0;
  for (int c = 0; c < 240; ++c)
    for (int leg = 0; leg < kLegs; ++leg) {
      const PawPoint target = gait.paw_target(leg, 0.05 * c);
      const LegIkResult p = ik.solve(leg, target);
      const LegIkResult a = analytic_leg_ik(m, leg, target);
      const PawPoint sp = sole_position(m, p.angles), sa = sole_position(m, a.angles);
      worst_sole = std::max(worst_sole, p.sole_error);
      worst_gap = std::max(worst_gap, std::hypot(sp.x - sa.x, sp.y - sa.y));
      for (int j = 0; j < 3; ++j) worst_angle = std::max(worst_angle, std::abs(deg(p.angles[j] - a.angles[j])));
      EXPECT_GT(p.evaluations, 0);
    }
  EXPECT_LT(worst_sole, 0.5e-3);
  EXPECT_LT(worst_gap, 0.5e-3);
  EXPECT_LT(worst_angle, 0.5);  // degrees
}

TEST(Ik, MethodNames) {
  EXPECT_EQ(ik_method("powell"), IkMethod::Powell);
  EXPECT_EQ(ik_method("analytic"), IkMethod::Analytic);
  EXPECT_THROW(ik_method("jacobian"), std::invalid_argument);
}

}  // namespace

namespace {

using namespace robot;

TEST(Teacher, TableRepeatsThePhaseAndAgreesWithSolvingEveryStep) {
  const RobotModel m;
  TeacherOptions o;
  o.tabulate = false;
  Teacher solving(m, o);
  o.tabulate = true;
  Teacher table(m, o);
  for (int c = 0; c < 200; ++c) {
    const double t = 0.05 * c;
    const Angles a = solving.targets_at(t), b = table.targets_at(t);
    // Warm-started from another cycle's answer, Powell lands this close
    // (teacher.h: 1.2e-5 rad over 300 s; both are up to 6.4e-4 rad from the
    // closed form).
    for (int i = 0; i < kJoints; ++i) EXPECT_NEAR(a[i], b[i], 2e-5) << "t = " << t << " joint " << i;
  }
  // 80 control steps per cycle (the start pose is phase 0): after the first
  // cycle no more solves.
  EXPECT_EQ(table.statistics().solves, 4 * 80);
  EXPECT_EQ(table.targets_at(0.05 * 7), table.targets_at(0.05 * 87));
  EXPECT_EQ(solving.statistics().solves, 4 * 201);
}

TEST(Teacher, StartPoseIsTheTargetAtTimeZero) {
  const RobotModel m;
  TeacherOptions o;
  o.ik.method = IkMethod::Analytic;
  Teacher teacher(m, o);
  EXPECT_EQ(teacher.start_pose(), teacher.targets_at(0));
  const LegIkResult fl = analytic_leg_ik(m, FL, {-0.04, -0.30});
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(teacher.start_pose()[j], fl.angles[j], 1e-12);
}

}  // namespace
