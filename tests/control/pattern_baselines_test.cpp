// Table 5's reference levels: copying the input angles to the outputs, and
// each output's mean over the first set, worked out by hand on two patterns.
#include <gtest/gtest.h>

#include <stdexcept>

#include "lib/control/teacher_patterns.h"

namespace {

snns::Pattern pattern(float angle, float bumper, float target) {
  snns::Pattern p;
  p.input.assign(12, angle);
  p.input.resize(16, bumper);
  p.output.assign(12, target);
  return p;
}

snns::PatternSet set_of(std::vector<snns::Pattern> patterns) {
  snns::PatternSet set;
  set.input_units = 16;
  set.output_units = 12;
  set.patterns = std::move(patterns);
  return set;
}

TEST(PatternBaselines, CopyingTheAnglesAndPredictingTheFirstSetsMean) {
  // First set: targets 0.5 and -0.5 (mean 0) from angles 0.25 and -0.25;
  // the bumpers (9) are no angles and never compared.
  const auto levels = control::pattern_baselines(
      {set_of({pattern(0.25f, 9, 0.5f), pattern(-0.25f, 9, -0.5f)}), set_of({pattern(0, 9, 1)})});
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_DOUBLE_EQ(levels[0].copy_inputs_mse, 12 * 0.0625);  // 12 outputs, each off by 0.25
  EXPECT_DOUBLE_EQ(levels[0].mean_outputs_mse, 12 * 0.25);
  EXPECT_DOUBLE_EQ(levels[1].copy_inputs_mse, 12.0);
  EXPECT_DOUBLE_EQ(levels[1].mean_outputs_mse, 12.0);  // the first set's mean, 0
  EXPECT_THROW(control::pattern_baselines({}), std::invalid_argument);
  snns::PatternSet odd = set_of({pattern(0, 0, 0)});
  odd.output_units = 4;
  EXPECT_THROW(control::pattern_baselines({odd}), std::invalid_argument);
}

}  // namespace
