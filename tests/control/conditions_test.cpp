// The one list of named disturbances: "none" first and nominal, every other
// one a single change from the nominal walk, labels unique, the quick list
// the short table's six.
#include "lib/control/conditions.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace {

TEST(Conditions, NoneFirstThenOneChangeEachUnderUniqueLabels) {
  const auto& list = control::conditions();
  ASSERT_EQ(list.size(), 26u);
  EXPECT_EQ(list.front().label, "none");
  EXPECT_TRUE(list.front().disturbances.nominal());
  std::set<std::string> labels;
  int quick = 0;
  for (const control::Condition& c : list) {
    EXPECT_TRUE(labels.insert(c.label).second) << c.label;
    quick += c.quick;
    if (c.label != "none") {
      EXPECT_FALSE(c.disturbances.nominal()) << c.label;
    }
  }
  EXPECT_EQ(quick, 6);
  EXPECT_EQ(*control::condition_named("push 5 N s").disturbances.push_impulse, 5.0);
  EXPECT_FALSE(control::condition_named("push 5 N s").disturbances.push_time);
  EXPECT_EQ(control::condition_named("rough floor 1 cm").disturbances.floor_roughness, 0.01);
  EXPECT_EQ(control::condition_named("motors 50%").disturbances.motor_scale, 0.5);
  EXPECT_EQ(control::condition_named("stairs 4 cm").disturbances.stairs.rise, 0.04);
  EXPECT_EQ(control::condition_named("stairs 4 cm").disturbances.stairs.steps, 3);
  EXPECT_EQ(control::condition_named("ramp 10 deg").disturbances.ramp.angle_deg, 10);
  EXPECT_EQ(control::condition_named("rough floor 3 cm").disturbances.floor_roughness, 0.03);
  EXPECT_EQ(control::condition_named("kick 1.0 m/s").disturbances.kick_speed, 1.0);
  EXPECT_EQ(control::condition_named("kick 1.0 m/s").disturbances.kick_every, 15);
  EXPECT_EQ(control::condition_named("sensor noise 2 deg").disturbances.sensor_noise_deg, 2.0);
  try {
    control::condition_named("push 9 N s");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "no condition \"push 9 N s\"");
  }
}

TEST(Conditions, TheRobustnessTableKeepsItsFifteenAndTheTerrainTableHasIssue23s) {
  EXPECT_EQ(control::condition_labels("robustness").size(), 15u);
  EXPECT_EQ(control::condition_labels("quick").size(), 6u);
  EXPECT_EQ(control::condition_labels("all").size(), control::conditions().size());
  const std::vector<std::string> terrain = control::condition_labels("terrain");
  const std::vector<std::string> expected = {"none",         "rough floor 2 cm", "rough floor 3 cm", "rough floor 5 cm",
                                             "stairs 2 cm",  "stairs 4 cm",      "stairs 6 cm",      "ramp 5 deg",
                                             "ramp 10 deg",  "kick 0.5 m/s",     "kick 1.0 m/s",     "kick 1.5 m/s"};
  EXPECT_EQ(terrain, expected);
  EXPECT_THROW(control::condition_labels("most"), std::invalid_argument);
}

}  // namespace
