// The closed-loop teacher without physics: its paw targets (read back through
// the leg kinematics) are the ellipse's, moved by the posture reflex on the
// high side and end, and held at touchdown.
#include "lib/robot/reflex_teacher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "robot/teacher_probe.h"

namespace {

using namespace robot;

using teacher_probe::at;
using teacher_probe::paw_of;

TEST(ReflexTeacher, WithoutGainsItIsTheEllipse) {
  const RobotModel m;
  TeacherOptions t;
  t.ik.method = IkMethod::Analytic;
  ReflexOptions r;
  r.roll_gain = r.pitch_gain = 0;
  ReflexTeacher reflex(m, t, r);
  Teacher ellipse(m, t);
  for (int k = 0; k < 80; ++k) {
    const Angles a = reflex.targets(at(k * 0.05, {0.2, 0.1, 1, 1}));
    const Angles b = ellipse.targets_at(k * 0.05);
    for (int i = 0; i < kJoints; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << k << " " << i;
  }
  for (int i = 0; i < kJoints; ++i) EXPECT_NEAR(reflex.start_pose()[i], ellipse.start_pose()[i], 1e-5);
}

TEST(ReflexTeacher, StancePawsRiseOnTheHighSideAndEndAndSwingPawsLess) {
  const RobotModel m;
  ReflexOptions r;
  r.touchdown = false;
  ReflexTeacher reflex(m, TeacherOptions{}, r);
  const Gait gait(TeacherOptions{}.gait);
  const double t = 1.0;  // trot: FL, RR in stance (phase 0.25), FR, RL in swing (phase 0.75)
  const Imu roll{0.05, 0, 0.1, 0};  // left side up, and still rising
  const Angles a = reflex.targets(at(t, roll));
  const double dy = r.roll_gain * (0.05 + r.rate_time * 0.1);
  EXPECT_NEAR(paw_of(m, a, FL).y - gait.paw_target(FL, t).y, dy, 1e-6);   // left, stance: shorter
  EXPECT_NEAR(paw_of(m, a, RR).y - gait.paw_target(RR, t).y, -dy, 1e-6);  // right, stance: longer
  EXPECT_NEAR(paw_of(m, a, FR).y - gait.paw_target(FR, t).y, 0, 1e-6);    // the top of the swing
  EXPECT_NEAR(paw_of(m, a, FL).x - gait.paw_target(FL, t).x, 0, 1e-6);
  const Imu pitch{0, 0.04, 0, 0};  // nose up: front legs shorter
  const Angles p = reflex.targets(at(0.4, pitch));  // FL, RR in stance (0.1), FR, RL in swing (0.6)
  const double dp = r.pitch_gain * 0.04;
  EXPECT_NEAR(paw_of(m, p, FL).y - gait.paw_target(FL, 0.4).y, dp, 1e-6);
  EXPECT_NEAR(paw_of(m, p, RR).y - gait.paw_target(RR, 0.4).y, -dp, 1e-6);
  // Swing at phase 0.6: the offset faded to (0.75 - 0.6) / 0.25 of it.
  EXPECT_NEAR(paw_of(m, p, FR).y - gait.paw_target(FR, 0.4).y, 0.6 * dp, 1e-6);
  EXPECT_NEAR(paw_of(m, p, RL).y - gait.paw_target(RL, 0.4).y, -0.6 * dp, 1e-6);
  const Angles big = reflex.targets(at(t, {1.0, 0, 0, 0}));  // far past the largest offset
  EXPECT_NEAR(paw_of(m, big, FL).y - gait.paw_target(FL, t).y, r.max_offset, 1e-6);
}

TEST(ReflexTeacher, APawThatTouchesDownWhileDescendingStaysThere) {
  const RobotModel m;
  ReflexOptions r;
  r.roll_gain = r.pitch_gain = 0;
  ReflexTeacher reflex(m, TeacherOptions{}, r);
  const Gait gait(TeacherOptions{}.gait);
  // FR descends from t = 1.0 (phase 0.75) to 2.0 (its stance).
  reflex.targets(at(1.4));
  const double held = gait.paw_target(FR, 1.4).y;
  Bumpers fr{};
  fr[FR] = true;
  for (double t : {1.45, 1.6, 1.9}) {
    const Angles a = reflex.targets(at(t, {}, fr));
    EXPECT_NEAR(paw_of(m, a, FR).y, held, 1e-6) << t;
    EXPECT_GT(held, gait.paw_target(FR, t).y);
    EXPECT_NEAR(paw_of(m, a, FR).x, gait.paw_target(FR, t).x, 1e-6);
  }
  const Angles stance = reflex.targets(at(2.05, {}, fr));  // the stance forgets it
  EXPECT_NEAR(paw_of(m, stance, FR).y, gait.paw_target(FR, 2.05).y, 1e-6);
  // Contact on the way up (phase < 0.75) is no touchdown.
  const Angles rising = reflex.targets(at(0.2, {}, {false, false, true, false}));  // RL at phase 0.55
  EXPECT_NEAR(paw_of(m, rising, RL).y, gait.paw_target(RL, 0.2).y, 1e-6);
}

TEST(ReflexTeacher, RefusesNegativeGainsAndOffsetsOutOfReach) {
  const RobotModel m;
  ReflexOptions r;
  r.roll_gain = -0.1;
  EXPECT_THROW(ReflexTeacher(m, TeacherOptions{}, r), std::invalid_argument);
  r = ReflexOptions{};
  r.max_offset = 0.10;
  EXPECT_THROW(ReflexTeacher(m, TeacherOptions{}, r), std::invalid_argument);
}

}  // namespace
