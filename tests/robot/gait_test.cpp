#include "lib/robot/gait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace robot;

// Paper's parameters: T = 4 s, x0 = 3.5 cm, y0 = -30 cm, l = 15 cm, h = 8.5 cm.
TEST(Gait, StanceAndSwingPointsComputedByHand) {
  const Gait gait(GaitOptions{});
  struct Case {
    double t, x_cm, y_cm;
  };
  // FL has phase 0. Stance: x = 3.5 - 7.5 + 30 t / 4; swing: 3.5 + 7.5 cos a, -30 + 8.5 sin a.
  const Case cases[] = {
      {0.0, -4.0, -30.0},
      {1.0, 3.5, -30.0},
      {1.9, 10.25, -30.0},
      {2.0, 11.0, -30.0},
      {2.5, 3.5 + 7.5 * std::sqrt(0.5), -30.0 + 8.5 * std::sqrt(0.5)},
      {3.0, 3.5, -21.5},
      {3.5, 3.5 - 7.5 * std::sqrt(0.5), -30.0 + 8.5 * std::sqrt(0.5)},
      {4.0, -4.0, -30.0},
  };
  for (const Case& c : cases) {
    const PawPoint p = gait.paw_target(FL, c.t);
    EXPECT_NEAR(p.x * 100, c.x_cm, 1e-9) << "t = " << c.t;
    EXPECT_NEAR(p.y * 100, c.y_cm, 1e-9) << "t = " << c.t;
  }
}

TEST(Gait, TrotPhasesShiftTheDiagonalPairsByHalfACycle) {
  const Gait gait(GaitOptions{});
  // FR and RL run half a cycle ahead: at t = 0 they start their swing.
  EXPECT_NEAR(gait.paw_target(FR, 0).x, 0.11, 1e-12);
  EXPECT_NEAR(gait.paw_target(RL, 3.0).y, -0.30, 1e-12);  // t + 2 = 5 -> τ = 1: stance
  EXPECT_NEAR(gait.paw_target(FR, 1.0).y, -0.215, 1e-12);  // τ = 3: top of swing
  EXPECT_NEAR(gait.paw_target(RR, 1.0).x, gait.paw_target(FL, 1.0).x, 1e-15);
  EXPECT_TRUE(gait.in_stance(FL, 0.5));
  EXPECT_FALSE(gait.in_stance(FR, 0.5));
  EXPECT_FALSE(gait.in_stance(FL, 2.5));
}

TEST(Gait, IsPeriodicAndContinuous) {
  const Gait gait(GaitOptions{});
  for (int leg = 0; leg < kLegs; ++leg)
    for (double t = 0; t < 4; t += 0.01) {
      const PawPoint a = gait.paw_target(leg, t), b = gait.paw_target(leg, t + 4 * 7);
      EXPECT_NEAR(a.x, b.x, 1e-9);
      EXPECT_NEAR(a.y, b.y, 1e-9);
      const PawPoint c = gait.paw_target(leg, t + 1e-7);
      EXPECT_NEAR(a.x, c.x, 1e-6);
      EXPECT_NEAR(a.y, c.y, 1e-6);
    }
}

TEST(Gait, NamedGaits) {
  EXPECT_EQ(gait_phases("trot"), (std::array<double, 4>{0, 0.5, 0.5, 0}));
  EXPECT_EQ(gait_phases("pace"), (std::array<double, 4>{0, 0.5, 0, 0.5}));
  EXPECT_EQ(gait_phases("bound"), (std::array<double, 4>{0, 0, 0.5, 0.5}));
  EXPECT_EQ(gait_phases("pronk"), (std::array<double, 4>{0, 0, 0, 0}));
  // Lateral-sequence walk: footfalls RL, FL, RR, FR a quarter cycle apart.
  GaitOptions o;
  o.phases = gait_phases("walk");
  const Gait walk(o);
  const int order[] = {RL, FL, RR, FR};
  for (int k = 0; k < 4; ++k) {
    const double touchdown = k * 1.0;  // stance starts: x at its most forward
    EXPECT_NEAR(walk.paw_target(order[k], touchdown).x, 0.035 - 0.075, 1e-9) << k;
    EXPECT_TRUE(walk.in_stance(order[k], touchdown + 0.01));
  }
  EXPECT_THROW(gait_phases("gallop"), std::invalid_argument);
}

TEST(Gait, RejectsBadParameters) {
  GaitOptions o;
  o.period = -4;
  EXPECT_THROW(Gait{o}, std::invalid_argument);
  o = GaitOptions{};
  o.length = 0;
  EXPECT_THROW(Gait{o}, std::invalid_argument);
  o = GaitOptions{};
  o.height = -1;
  EXPECT_THROW(Gait{o}, std::invalid_argument);
}

}  // namespace
