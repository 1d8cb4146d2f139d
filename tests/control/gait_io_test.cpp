// The gait rule: angle scaling within the margin, unit order, clamping of
// decoded targets, the IMU, contact and accelerometer groups' scaling, and
// the seeded sensor noise.
#include "lib/control/gait_io.h"

#include <gtest/gtest.h>

#include <array>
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
  for (int bad : {0, 12, 17, 23, 28}) {
    try {
      InputLayout::for_inputs(bad, "x.net");
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "x.net: a gait net needs 16 (angles, bumpers) or 20 (angles, bumpers, imu) "
                                       "or 24 (angles, bumpers, imu, contact) or 27 (angles, bumpers, imu, "
                                       "contact, accel) inputs, this one has " + std::to_string(bad));
    }
  }
  EXPECT_THROW(InputLayout::through("sonar"), std::invalid_argument);
  // A layout without the bumpers is no gait net's.
  try {
    InputLayout::through("angles");
    FAIL() << "a layout of the angles alone";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "no gait input layout ends at \"angles\" (bumpers, imu, contact or accel)");
  }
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

// Contact forces in units of the robot's weight and the accelerometer in
// units of g, after the IMU: layouts of 24 and 27 inputs.
TEST(GaitIo, ContactForcesAndTheAccelerometerAreScaledByWeightAndGravity) {
  RobotModel m;
  m.body_mass = 10;  // 10 + 4 × 0.9 kg
  const double weight = 13.6 * m.gravity;
  ASSERT_NEAR(m.total_mass(), 13.6, 1e-12);
  using control::InputLayout;
  const GaitIo contact(m, 0.1, InputLayout::through("contact")), accel(m, 0.1, InputLayout::through("accel"));
  EXPECT_EQ(contact.inputs(), 24);
  EXPECT_EQ(accel.inputs(), 27);
  EXPECT_TRUE(InputLayout::for_inputs(24, "n") == InputLayout::through("contact"));
  EXPECT_TRUE(InputLayout::for_inputs(27, "n") == InputLayout::through("accel"));
  EXPECT_NEAR(contact.weight(), weight, 1e-9);
  control::SensorReading r;
  r.bumpers = {true, false, true, true};
  r.imu = {0.1, -0.05, 0.5, -2.0};
  // Two paws carry the weight as a trot's stance does; one touches lightly.
  r.paw_forces = {weight / 2, 0, weight / 2, 13.6};
  r.acceleration = {-1.5, 2 * m.gravity, 0.25 * m.gravity};  // braking hard while pushed up and left
  const control::GaitInputs c = contact.encode(r), a = accel.encode(r);
  ASSERT_EQ(c.size(), 24u);
  ASSERT_EQ(a.size(), 27u);
  EXPECT_DOUBLE_EQ(c[19], -2.0 / control::kImuRateUnit) << "the IMU stays where it was";
  EXPECT_DOUBLE_EQ(c[20], 0.5);
  EXPECT_EQ(c[21], 0.0);
  EXPECT_DOUBLE_EQ(c[22], 0.5);
  EXPECT_NEAR(c[23], 1 / m.gravity, 1e-12);  // 13.6 N of 13.6 g N
  for (int i = 0; i < 24; ++i) EXPECT_EQ(a[i], c[i]) << i;
  EXPECT_NEAR(a[24], -1.5 / m.gravity, 1e-12);
  EXPECT_DOUBLE_EQ(a[25], 2.0);
  EXPECT_DOUBLE_EQ(a[26], 0.25);
  // Standing level and still: (0, 1, 0).
  r.acceleration = {0, m.gravity, 0};
  const control::GaitInputs still = accel.encode(r);
  EXPECT_EQ(still[24], 0.0);
  EXPECT_DOUBLE_EQ(still[25], 1.0);
  EXPECT_EQ(still[26], 0.0);
  // The groups are read from the observation.
  Observation obs;
  obs.paw_forces = {1, 2, 3, 4};
  obs.acceleration = {5, 6, 7};
  const control::SensorReading read = control::sensor_reading(obs);
  EXPECT_EQ(read.paw_forces, obs.paw_forces);
  EXPECT_EQ(read.acceleration, obs.acceleration);
  const std::string text = GaitIo(m).description();
  EXPECT_NE(text.find("  contact (units 21-24): each paw's normal force"), std::string::npos) << text;
  EXPECT_NE(text.find("  accel (units 25-27): the body's accelerometer"), std::string::npos) << text;
  m.body_mass = -4;  // no weight: no unit for the contact forces
  EXPECT_THROW(GaitIo{m}, std::invalid_argument);
}

TEST(AccelNoise, ADirectionErrorOfTheGivenDegreesOnEveryAxis) {
  const double g = 9.81;
  control::AccelNoise quiet(0, g, 1, "IMU noise"), a(2, g, 5, "IMU noise"), b(2, g, 5, "IMU noise");
  const std::array<double, 3> r{0.5, g, -0.5};
  EXPECT_EQ(quiet(r), r);
  const std::array<double, 3> x = a(r);
  EXPECT_EQ(x, b(r));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NE(x[k], r[k]) << k;
    EXPECT_LT(std::abs(x[k] - r[k]), 6 * rad(2) * g) << k;  // 6 SD
  }
  // Over many draws the SD is rad(2) g per axis.
  control::AccelNoise many(2, g, 9, "IMU noise");
  double sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const std::array<double, 3> d = many({0, 0, 0});
    sum2 += d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  }
  EXPECT_NEAR(std::sqrt(sum2 / (3 * n)), rad(2) * g, 0.02 * rad(2) * g);
  // A stream of its own beside the IMU's and the angles' of the same seed.
  EXPECT_NE(control::AccelNoise(1, 1, 5, "n")({0, 0, 0})[0], control::ImuNoise(1, 5, "n")(Imu{}).roll);
  EXPECT_NE(control::AccelNoise(1, 1, 5, "n")({0, 0, 0})[0], control::AngleNoise(1, 5, "n")(Angles{})[0]);
  EXPECT_THROW(control::AccelNoise(-1, g, 1, "IMU noise"), std::invalid_argument);
}

}  // namespace
