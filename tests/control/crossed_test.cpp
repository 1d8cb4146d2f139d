// "crossed": a walk over stairs or a ramp counts as crossing it when it did
// not fall and its body centre got the flight's end plus the rear paws'
// trail past the start, so that the whole robot is back on the floor; NA in
// the trial rows without a flight.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "lib/control/trials.h"
#include "lib/robot/terrain.h"

namespace {

control::TrialResult walk(double distance, bool fell, std::optional<double> crossing) {
  control::TrialResult r;
  r.controller = "ellipse";
  r.summary.distance = distance;
  r.summary.fell = fell;
  r.reference_distance = 4.0;
  r.crossing_distance = crossing;
  return r;
}

std::string last_field(const std::string& row) {
  const std::string line = row.substr(0, row.size() - 1);  // its newline
  return line.substr(line.rfind('\t') + 1);
}

TEST(Crossed, TheRearReachIsTheHipThePawsRearmostStancePointAndHalfAPaw) {
  const robot::RobotModel model;
  const robot::GaitOptions gait;
  EXPECT_DOUBLE_EQ(control::rear_reach(model, gait), model.hip_x + gait.x0 + gait.length / 2 + model.paw.x / 2);
  EXPECT_NEAR(control::rear_reach(model, gait), 0.35, 1e-12);
  robot::GaitOptions longer = gait;
  longer.length = 0.25;
  EXPECT_NEAR(control::rear_reach(model, longer), 0.40, 1e-12);
}

TEST(Crossed, TheCrossingDistanceIsTheFlightsEndPlusTheRearReach) {
  const robot::RobotModel model;
  const robot::GaitOptions gait;
  robot::Terrain terrain;
  terrain.rough.max_height = 0.03;  // a rough floor is no flight
  EXPECT_FALSE(control::crossing_distance(terrain, model, gait));
  terrain.stairs.rise = 0.04;
  const std::optional<double> end = robot::flight_end(terrain);
  ASSERT_TRUE(end);
  EXPECT_NEAR(*end, 1.75, 1e-12);
  EXPECT_NEAR(*control::crossing_distance(terrain, model, gait), 1.75 + 0.35, 1e-12);
  robot::Terrain ramp;
  ramp.ramp.angle_deg = 10;
  EXPECT_NEAR(*control::crossing_distance(ramp, model, gait), *robot::flight_end(ramp) + 0.35, 1e-12);
}

TEST(Crossed, OnlyAWalkThatStaysUpAndGetsPastCrosses) {
  EXPECT_EQ(walk(2.2, false, 2.1).crossed(), std::optional<bool>(true));
  EXPECT_EQ(walk(2.1, false, 2.1).crossed(), std::optional<bool>(true));
  EXPECT_EQ(walk(2.0, false, 2.1).crossed(), std::optional<bool>(false));
  EXPECT_EQ(walk(3.0, true, 2.1).crossed(), std::optional<bool>(false)) << "fell after the flight";
  EXPECT_EQ(walk(3.0, false, std::nullopt).crossed(), std::nullopt);
}

TEST(Crossed, TheTrialRowsLastColumnIsCrossed) {
  const std::string header = control::trials_tsv_header();
  EXPECT_EQ(last_field(header), "crossed");
  EXPECT_EQ(last_field(control::trials_tsv_row(walk(2.2, false, 2.1))), "1");
  EXPECT_EQ(last_field(control::trials_tsv_row(walk(2.0, false, 2.1))), "0");
  EXPECT_EQ(last_field(control::trials_tsv_row(walk(2.2, false, std::nullopt))), "NA");
  auto fields = [](const std::string& line) {
    std::size_t n = 1;
    for (char c : line) n += c == '\t';
    return n;
  };
  EXPECT_EQ(fields(control::trials_tsv_row(walk(2.2, false, 2.1))), fields(header));
}

}  // namespace
