// The terrain's boxes: the stairs' and the ramp's geometry, checked against
// the surface they should make, and the rough floor unchanged by them.
#include "lib/robot/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using robot::FloorBox;
using robot::Terrain;

constexpr double kPi = 3.14159265358979323846;

// The top of an unrotated box at `ahead`, or -1 where it is not.
double top_at(const FloorBox& b, double ahead) {
  const double x = -ahead;
  if (x < b.x - b.size_x / 2 || x > b.x + b.size_x / 2) return -1;
  return b.y + b.size_y / 2;
}

TEST(Terrain, StairsAreTreadsOfRisingThenFallingHeightOnTheFloor) {
  Terrain t;
  t.stairs.rise = 0.04;
  const auto boxes = robot::floor_boxes(t);
  ASSERT_EQ(boxes.size(), 5u);  // 3 up, the third the top, 2 more down
  const double heights[5] = {0.04, 0.08, 0.12, 0.08, 0.04};
  for (int i = 0; i < 5; ++i) {
    const FloorBox& b = boxes[i];
    EXPECT_NEAR(b.y - b.size_y / 2, 0, 1e-12) << "on the floor";
    EXPECT_NEAR(b.size_y, heights[i], 1e-12);
    EXPECT_NEAR(b.size_x, 0.25, 1e-12);
    EXPECT_NEAR(b.size_z, 3.0, 1e-12);
    EXPECT_EQ(b.angle, 0);
    const double middle = 0.5 + 0.25 * (i + 0.5);
    EXPECT_NEAR(top_at(b, middle), heights[i], 1e-12);
    EXPECT_NEAR(robot::surface_height(t, middle), heights[i], 1e-12);
  }
  EXPECT_NEAR(boxes[0].x + boxes[0].size_x / 2, -0.5, 1e-12) << "first riser 0.5 m ahead";
  EXPECT_NEAR(boxes[4].x - boxes[4].size_x / 2, -1.75, 1e-12) << "last riser down 1.75 m ahead";
  ASSERT_TRUE(robot::flight_end(t));
  EXPECT_NEAR(*robot::flight_end(t), 1.75, 1e-12);
  EXPECT_EQ(robot::surface_height(t, 0.49), 0);
  EXPECT_EQ(robot::surface_height(t, 1.76), 0);
}

TEST(Terrain, StairsFollowTheirOptions) {
  Terrain t;
  t.stairs = {0.06, 2, 0.3, 1.0, 2.0};
  const auto boxes = robot::floor_boxes(t);
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_NEAR(boxes[1].size_y, 0.12, 1e-12);
  EXPECT_NEAR(boxes[0].x, -1.15, 1e-12);
  EXPECT_NEAR(*robot::flight_end(t), 1.9, 1e-12);
  t.stairs.steps = 0;
  EXPECT_THROW(robot::floor_boxes(t), std::invalid_argument);
  t.stairs.steps = 2;
  t.stairs.rise = -0.01;
  EXPECT_THROW(robot::floor_boxes(t), std::invalid_argument);
}

// A rotated box's top face, sampled: the slope's surface at every point.
double rotated_top(const FloorBox& b, double ahead) {
  // Top face points: centre + (size_y / 2) n + s u, u = (cos a, sin a), n = (-sin a, cos a).
  const double ux = std::cos(b.angle), uy = std::sin(b.angle), nx = -uy, ny = ux;
  const double cx = b.x + b.size_y / 2 * nx, cy = b.y + b.size_y / 2 * ny;
  const double s = (-ahead - cx) / ux;
  if (std::abs(s) > b.size_x / 2 + 1e-12) return -1;
  return cy + s * uy;
}

TEST(Terrain, ARampRisesAndFallsAtItsAngleWithoutASteps) {
  Terrain t;
  t.ramp.angle_deg = 10;
  const auto boxes = robot::floor_boxes(t);
  ASSERT_EQ(boxes.size(), 3u);
  const double slope = std::tan(10 * kPi / 180), height = 0.75 * slope;
  for (double ahead = 0.5; ahead <= 1.25; ahead += 0.05) {
    EXPECT_NEAR(rotated_top(boxes[0], ahead), (ahead - 0.5) * slope, 1e-9) << ahead;
    EXPECT_NEAR(robot::surface_height(t, ahead), (ahead - 0.5) * slope, 1e-9) << ahead;
  }
  EXPECT_NEAR(top_at(boxes[1], 1.3), height, 1e-12);
  for (double ahead = 1.5; ahead <= 2.25; ahead += 0.05)
    EXPECT_NEAR(rotated_top(boxes[2], ahead), (2.25 - ahead) * slope, 1e-9) << ahead;
  EXPECT_NEAR(*robot::flight_end(t), 2.25, 1e-12);
  t.ramp.angle_deg = 50;
  EXPECT_THROW(robot::floor_boxes(t), std::invalid_argument);
}

TEST(Terrain, NoFlightWithoutStairsOrRamp) {
  Terrain t;
  EXPECT_TRUE(robot::floor_boxes(t).empty());
  EXPECT_FALSE(robot::flight_end(t));
  t.rough.max_height = 0.01;
  t.rough.boxes = 50;
  const auto rough = robot::floor_boxes(t);
  EXPECT_EQ(rough.size(), 50u);
  EXPECT_FALSE(robot::flight_end(t));
  t.stairs.rise = 0.02;
  const auto both = robot::floor_boxes(t);
  ASSERT_EQ(both.size(), 55u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(both[i].x, rough[i].x) << "the rough floor's draws are its own";
}

}  // namespace
