// Walk metrics: the period of a signal and the summary's TSV columns.
#include "lib/robot/walk_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using namespace robot;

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
