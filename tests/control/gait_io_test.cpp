// The gait rule: angle scaling within the margin, unit order, clamping of
// decoded targets, and the seeded angle noise.
#include "lib/control/gait_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace robot;
using control::GaitIo;

TEST(GaitIo, LimitsMapInsideTheMargin) {
  const RobotModel m;
  const GaitIo s(m, 0.1);
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int i = joint_index(leg, j);
      const Range r = m.limit(leg, j);
      EXPECT_NEAR(s.scale(i, r.lo), -1 / 1.2, 1e-12);
      EXPECT_NEAR(s.scale(i, r.hi), 1 / 1.2, 1e-12);
      EXPECT_NEAR(s.scale(i, (r.lo + r.hi) / 2), 0, 1e-12);
    }
  // 72° per unit for hips and knees, 45° for ankles.
  EXPECT_NEAR(s.scale(joint_index(FL, Hip), rad(30 + 72)) - s.scale(joint_index(FL, Hip), rad(30)), 1.0, 1e-12);
  EXPECT_NEAR(s.scale(joint_index(RR, Ankle), rad(0)) - s.scale(joint_index(RR, Ankle), rad(-45)), 1.0, 1e-12);
  const GaitIo plain(m, 0);
  EXPECT_NEAR(plain.scale(joint_index(RL, Ankle), rad(-60)), -1, 1e-12);
  EXPECT_THROW(GaitIo(m, -0.1), std::invalid_argument);
}

TEST(GaitIo, RoundTripAndUnitOrder) {
  const RobotModel m;
  const GaitIo s(m, 0.1);
  Angles a{};
  for (int i = 0; i < kJoints; ++i) {
    const Range r = m.limit(i / 3, i % 3);
    a[i] = r.lo + (r.hi - r.lo) * (0.05 + 0.07 * i);
  }
  const Bumpers b{true, false, false, true};
  const control::GaitInputs in = s.encode({a, b, {}});
  ASSERT_EQ(in.size(), 16u);
  for (int i = 0; i < kJoints; ++i) EXPECT_DOUBLE_EQ(in[i], s.scale(i, a[i]));
  EXPECT_EQ(in[12], 1.0);
  EXPECT_EQ(in[13], -1.0);
  EXPECT_EQ(in[14], -1.0);
  EXPECT_EQ(in[15], 1.0);
  const control::GaitOutputs out = s.encode_targets(a);
  const Angles back = s.decode(out);
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_NEAR(back[i], a[i], 1e-14);
    EXPECT_DOUBLE_EQ(out[i], in[i]);
  }
  // Index 4 is FR knee (leg 1, joint 1): front knee limits.
  EXPECT_NEAR(s.unscale(4, 1 / 1.2), 0.0, 1e-12);
  EXPECT_NEAR(s.unscale(10, 1 / 1.2), rad(120), 1e-12);  // RR knee
}

TEST(GaitIo, DecodedTargetsAreClampedToTheJointLimits) {
  const RobotModel m;
  const GaitIo s(m, 0.1);
  control::GaitOutputs beyond{};
  beyond.fill(1.0);  // hi + m R, past every limit
  const Angles high = s.decode(beyond);
  beyond.fill(-1.0);
  const Angles low = s.decode(beyond);
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_EQ(high[i], m.limit(i / 3, i % 3).hi) << i;
    EXPECT_EQ(low[i], m.limit(i / 3, i % 3).lo) << i;
  }
}

TEST(GaitIo, DescriptionNamesTheModelsLimits) {
  RobotModel m;
  m.front_limits[Knee] = {rad(-110), rad(5)};
  const std::string text = GaitIo(m).description();
  EXPECT_NE(text.find("front legs: hip [-30, 90], knee [-110, 5], ankle [-15, 60]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("rear legs:  hip [-90, 30], knee [0, 120], ankle [-60, 15]\n"), std::string::npos) << text;
}

TEST(AngleNoise, ASeedGivesTheSameNoiseAndZeroGivesNone) {
  Angles a{};
  a[3] = 0.5;
  control::AngleNoise none(0, 7, "noise"), first(2, 7, "noise"), again(2, 7, "noise");
  EXPECT_EQ(none(a), a);
  const Angles noisy = first(a);
  EXPECT_EQ(noisy, again(a));
  EXPECT_NE(noisy, a);
  EXPECT_NE(first(a), noisy) << "each call draws anew";
  try {
    control::AngleNoise(-1, 1, "input noise");
    FAIL() << "negative SD accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "input noise must not be negative");
  }
}

TEST(GaitIo, TheImuLayoutAddsRollPitchAndRatesAfterTheBumpers) {
  const RobotModel m;
  const GaitIo plain(m, 0.1), imu(m, 0.1, control::InputLayout::through("imu"));
  EXPECT_EQ(plain.inputs(), 16);
  EXPECT_EQ(imu.inputs(), 20);
  Angles a{};
  const Bumpers b{true, false, true, false};
  const Imu reading{0.1, -0.05, 0.5, -2.0};
  const control::GaitInputs with = imu.encode({a, b, reading}), without = plain.encode({a, b, reading});
  ASSERT_EQ(with.size(), 20u);
  ASSERT_EQ(without.size(), 16u);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(with[i], without[i]) << i;
  EXPECT_DOUBLE_EQ(with[16], 0.1 / control::kImuAngleUnit);
  EXPECT_DOUBLE_EQ(with[17], -0.05 / control::kImuAngleUnit);
  EXPECT_DOUBLE_EQ(with[18], 0.5 / control::kImuRateUnit);
  EXPECT_DOUBLE_EQ(with[19], -2.0 / control::kImuRateUnit);
}

// A net's layout follows from its input count alone: the first groups that
// add up to it, angles and bumpers always among them.
TEST(InputLayout, TheInputCountNamesTheGroups) {
  using control::InputLayout;
  EXPECT_TRUE(InputLayout::for_inputs(20, "n").has("imu"));
  EXPECT_FALSE(InputLayout::for_inputs(16, "n").has("imu"));
  EXPECT_TRUE(InputLayout::for_inputs(16, "n") == InputLayout::through("bumpers"));
  EXPECT_EQ(InputLayout::through("imu").inputs(), 20);
  int units = 0;
  for (const control::SensorGroup& g : control::sensor_groups()) units += g.units;
  EXPECT_EQ(units, InputLayout::through(control::sensor_groups().back().name).inputs());
  for (int bad : {0, 12, 17}) {
    try {
      InputLayout::for_inputs(bad, "x.net");
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "x.net: a gait net needs 16 (angles, bumpers) or 20 (angles, bumpers, imu) "
                                       "inputs, this one has " + std::to_string(bad));
    }
  }
  EXPECT_THROW(InputLayout::through("sonar"), std::invalid_argument);
  // Every group is described in the help, with its units.
  const std::string text = GaitIo(RobotModel()).description();
  EXPECT_NE(text.find("  angles (units 1-12): the 12 measured joint angles"), std::string::npos) << text;
  EXPECT_NE(text.find("  imu (units 17-20): the body's IMU"), std::string::npos) << text;
}

TEST(ImuNoise, SeededOnEveryReadingAndNothingAtZero) {
  control::ImuNoise quiet(0, 1, "IMU noise"), a(1, 5, "IMU noise"), b(1, 5, "IMU noise"), c(1, 6, "IMU noise");
  const Imu r{0.1, 0.2, 0.3, 0.4};
  const Imu q = quiet(r), x = a(r), y = b(r), z = c(r);
  EXPECT_EQ(q.roll, 0.1);
  EXPECT_EQ(q.pitch_rate, 0.4);
  EXPECT_EQ(x.roll, y.roll);
  EXPECT_EQ(x.pitch_rate, y.pitch_rate);
  EXPECT_NE(x.roll, z.roll);
  for (double d : {x.roll - 0.1, x.pitch - 0.2, x.roll_rate - 0.3, x.pitch_rate - 0.4}) {
    EXPECT_NE(d, 0);
    EXPECT_LT(std::abs(d), rad(6));  // 6 SD
  }
  // Beside the angle noise of the same seed, it draws numbers of its own.
  control::AngleNoise angles(1, 5, "sensor noise");
  EXPECT_NE(angles(Angles{})[0], control::ImuNoise(1, 5, "IMU noise")(Imu{}).roll);
  EXPECT_THROW(control::ImuNoise(-1, 1, "IMU noise"), std::invalid_argument);
}

}  // namespace
