// The terrain teacher without physics: with the reflex teacher's ellipse and
// gains it is the reflex teacher bit for bit; its own ellipse is crouched; the
// heading reflex lengthens the strides on the side the body turned to.
#include "lib/robot/terrain_teacher.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "robot/teacher_probe.h"

namespace {

using namespace robot;

using teacher_probe::at;
using teacher_probe::paw_of;

TEST(TerrainTeacher, WithTheReflexTeachersEllipseAndGainsItIsTheReflexTeacher) {
  const RobotModel m;
  const TeacherOptions t;
  TerrainReflexOptions o;
  o.y0 = t.gait.y0;
  o.height = t.gait.height;
  o.posture = ReflexOptions{};
  TerrainTeacher terrain(m, t, o);
  ReflexTeacher reflex(m, t, ReflexOptions{});
  for (int k = 0; k < 120; ++k) {
    // Tilts, rates and bumpers that change, so that touchdowns are held too.
    const Imu imu{0.03 * std::sin(k * 0.3), 0.02 * std::cos(k * 0.2), 0.1, -0.05, 0.4};
    const Bumpers bumpers{k % 3 == 0, k % 4 == 0, k % 5 == 0, k % 2 == 0};
    const Angles a = terrain.targets(at(k * 0.05, imu, bumpers));
    const Angles b = reflex.targets(at(k * 0.05, imu, bumpers));
    for (int i = 0; i < kJoints; ++i) EXPECT_EQ(a[i], b[i]) << k << " " << i;
  }
}

TEST(TerrainTeacher, WalksItsOwnCrouchedEllipse) {
  const RobotModel m;
  TerrainReflexOptions o;
  o.posture.roll_gain = o.posture.pitch_gain = 0;
  TerrainTeacher terrain(m, TeacherOptions{}, o);
  const Gait crouched([&] {
    GaitOptions g;
    g.y0 = o.y0;
    g.height = o.height;
    return g;
  }());
  for (double t : {0.0, 1.0, 2.5, 3.0}) {
    const Angles a = terrain.targets(at(t));
    for (int leg = 0; leg < kLegs; ++leg) {
      EXPECT_NEAR(paw_of(m, a, leg).x, crouched.paw_target(leg, t).x, 1e-6) << t << " " << leg;
      EXPECT_NEAR(paw_of(m, a, leg).y, crouched.paw_target(leg, t).y, 1e-6) << t << " " << leg;
    }
  }
  EXPECT_NEAR(o.y0, -0.27, 1e-12);  // 3 cm lower than the paper's
  const Angles start = terrain.start_pose();
  EXPECT_NEAR(paw_of(m, start, FL).y, o.y0, 1e-3);
}

TEST(TerrainTeacher, TheHeadingReflexLengthensTheStridesOnTheSideTurnedTo) {
  const RobotModel m;
  TerrainReflexOptions o;
  o.posture.roll_gain = o.posture.pitch_gain = 0;
  o.heading_gain = 2;
  o.max_heading_scale = 0.3;
  TerrainTeacher terrain(m, TeacherOptions{}, o);
  TerrainReflexOptions straight = o;
  straight.heading_gain = 0;
  TerrainTeacher plain(m, TeacherOptions{}, straight);
  const double t = 0.5;  // FL, RR in stance (phase 0.125), FR, RL in swing
  Imu left{};
  left.yaw = 0.1;  // turned left by 0.1 rad: scale 1 + side * 0.2
  const Angles a = terrain.targets(at(t, left));
  const Angles b = plain.targets(at(t));
  const double x0 = TeacherOptions{}.gait.x0;
  for (int leg : {FL, RR}) {
    const double side = is_left(leg) ? 1 : -1;
    EXPECT_NEAR(paw_of(m, a, leg).x - x0, (1 + side * 0.2) * (paw_of(m, b, leg).x - x0), 1e-6) << leg;
    EXPECT_NEAR(paw_of(m, a, leg).y, paw_of(m, b, leg).y, 1e-6) << leg;
  }
  Imu far{};
  far.yaw = 1.0;  // clamped at max_heading_scale
  const Angles c = terrain.targets(at(t, far));
  EXPECT_NEAR(paw_of(m, c, FL).x - x0, 1.3 * (paw_of(m, b, FL).x - x0), 1e-6);
}

TEST(TerrainTeacher, RefusesOptionsItCannotWalk) {
  const RobotModel m;
  TerrainReflexOptions o;
  o.max_heading_scale = 1;
  EXPECT_THROW(TerrainTeacher(m, TeacherOptions{}, o), std::invalid_argument);
  o = {};
  o.heading_gain = -1;
  EXPECT_THROW(TerrainTeacher(m, TeacherOptions{}, o), std::invalid_argument);
  o = {};
  o.height = 0.085;  // the paper's swing on the crouched ellipse: the knees cannot bend that far
  EXPECT_THROW(TerrainTeacher(m, TeacherOptions{}, o), std::invalid_argument);
}

}  // namespace
