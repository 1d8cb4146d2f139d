#include "lib/robot/pattern_scaling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lib/robot/walk_metrics.h"

namespace {

using namespace robot;

TEST(PatternScaling, LimitsMapInsideTheMargin) {
  const RobotModel m;
  const PatternScaling s(m, 0.1);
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
  const PatternScaling plain(m, 0);
  EXPECT_NEAR(plain.scale(joint_index(RL, Ankle), rad(-60)), -1, 1e-12);
  EXPECT_THROW(PatternScaling(m, -0.1), std::invalid_argument);
}

TEST(PatternScaling, RoundTripAndUnitOrder) {
  const RobotModel m;
  const PatternScaling s(m, 0.1);
  Angles a{};
  for (int i = 0; i < kJoints; ++i) {
    const Range r = m.limit(i / 3, i % 3);
    a[i] = r.lo + (r.hi - r.lo) * (0.05 + 0.07 * i);
  }
  const Bumpers b{true, false, false, true};
  const InputUnits in = s.inputs(a, b);
  ASSERT_EQ(in.size(), 16u);
  for (int i = 0; i < kJoints; ++i) EXPECT_DOUBLE_EQ(in[i], s.scale(i, a[i]));
  EXPECT_EQ(in[12], 1.0);
  EXPECT_EQ(in[13], -1.0);
  EXPECT_EQ(in[14], -1.0);
  EXPECT_EQ(in[15], 1.0);
  const OutputUnits out = s.outputs(a);
  const Angles back = s.angles(out);
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_NEAR(back[i], a[i], 1e-14);
    EXPECT_DOUBLE_EQ(out[i], in[i]);
  }
  // Index 4 is FR knee (leg 1, joint 1): front knee limits.
  EXPECT_NEAR(s.unscale(4, 1 / 1.2), 0.0, 1e-12);
  EXPECT_NEAR(s.unscale(10, 1 / 1.2), rad(120), 1e-12);  // RR knee
}

TEST(WalkMetrics, PeriodOfASampledSine) {
  std::vector<double> t, v;
  for (int i = 0; i < 6000; ++i) {
    t.push_back(0.05 * i);
    v.push_back(0.8 + 0.4 * std::sin(2 * 3.141592653589793 * t.back() / 3.7));
  }
  EXPECT_NEAR(signal_period(t, v), 3.7, 1e-3);
  std::vector<double> flat(t.size(), 0.3);
  EXPECT_EQ(signal_period(t, flat), 0.0);
}

TEST(WalkMetrics, SummaryColumnsStartWithTheAgreedOnes) {
  const std::string h = summary_tsv_header();
  EXPECT_EQ(h.rfind("distance_m\tlateral_drift_m\theading_change_deg\tmax_roll_deg\tmax_pitch_deg\tfell\t"
                    "fall_time_s\tsim_seconds\twall_seconds\t",
                    0),
            0u);
  WalkSummary s;
  const std::string row = summary_tsv_row(s);
  auto count = [](const std::string& x) { return std::count(x.begin(), x.end(), '\t'); };
  EXPECT_EQ(count(row), count(h));
  EXPECT_NE(row.find("\tNA\t"), std::string::npos);
}

}  // namespace
