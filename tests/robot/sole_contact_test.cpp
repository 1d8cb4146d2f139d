// The sole's wrench from a paw's contact points: which points merge, and the
// centre, axes and bounds they give.
#include "lib/robot/sole_contact.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using robot::ContactPoint;
using robot::sole_wrench;
using Eigen::Vector3d;

const Vector3d kUp(0, 1, 0);

// The four corners of an 8 x 9 cm sole (x by z) centred at (cx, 0, cz),
// yawed by yaw about +y, each sunk by its own depth.
std::vector<ContactPoint> corners(double cx, double cz, double yaw, const double (&depth)[4]) {
  std::vector<ContactPoint> points;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double xs[4] = {-0.04, 0.04, -0.04, 0.04}, zs[4] = {-0.045, -0.045, 0.045, 0.045};
  for (int i = 0; i < 4; ++i)
    points.push_back({{cx + c * xs[i] + s * zs[i], -depth[i], cz - s * xs[i] + c * zs[i]}, kUp, depth[i]});
  return points;
}

TEST(SoleWrench, AFlatSoleIsOneContactAtItsCentreWithItsHalfWidths) {
  const auto w = sole_wrench(corners(1.0, 0.1, 0, {0.001, 0.002, 0.001, 0.002}), {1, 0, 0});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->merged, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_NEAR(w->centre.x(), 1.0, 1e-12);
  EXPECT_NEAR(w->centre.z(), 0.1, 1e-12);
  EXPECT_NEAR(w->depth, 0.0015, 1e-12);
  EXPECT_NEAR((w->normal - kUp).norm(), 0, 1e-12);
  EXPECT_NEAR((w->axis1 - Vector3d(1, 0, 0)).norm(), 0, 1e-12);
  // Tipping about x shifts the pressure along z (half-width 4.5 cm), about z along x (4 cm).
  EXPECT_NEAR(w->half_width1, 0.045, 1e-12);
  EXPECT_NEAR(w->half_width2, 0.04, 1e-12);
  EXPECT_NEAR(w->mean_radius, std::hypot(0.04, 0.045), 1e-12);
}

TEST(SoleWrench, TheAxesFollowTheYawedPaw) {
  const double yaw = 0.5;
  const Vector3d paw_x(std::cos(yaw), 0.1, -std::sin(yaw));  // a little tilted too: projected into the plane
  const auto w = sole_wrench(corners(0, 0, yaw, {0.001, 0.001, 0.001, 0.001}), paw_x);
  ASSERT_TRUE(w);
  EXPECT_NEAR((w->axis1 - Vector3d(std::cos(yaw), 0, -std::sin(yaw))).norm(), 0, 1e-12);
  EXPECT_NEAR(w->half_width1, 0.045, 1e-12);
  EXPECT_NEAR(w->half_width2, 0.04, 1e-12);
}

TEST(SoleWrench, AnEdgeOrACornerStaysPoints) {
  const double d[4] = {0.001, 0.001, 0.001, 0.001};
  auto edge = corners(0, 0, 0, d);
  edge.resize(2);
  EXPECT_FALSE(sole_wrench(edge, {1, 0, 0}));
  // Three points on one edge (two nearly coincident): no width across it.
  edge.push_back({{0.0, -0.001, -0.045}, kUp, 0.001});
  EXPECT_FALSE(sole_wrench(edge, {1, 0, 0}));
  // A paw standing on its end: its x axis along the normal.
  EXPECT_FALSE(sole_wrench(corners(0, 0, 0, d), {0, 1, 0}));
}

TEST(SoleWrench, APointOnABoxSideStaysAPoint) {
  auto points = corners(0, 0, 0, {0.001, 0.001, 0.001, 0.001});
  const Vector3d side = Vector3d(-0.929, 0.37, 0).normalized();  // a floor box's side, as in a rough-floor walk
  points.insert(points.begin() + 1, {{0.03, -0.002, 0.0}, side, 0.014});
  const auto w = sole_wrench(points, {1, 0, 0});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->merged, (std::vector<int>{0, 2, 3, 4}));
  EXPECT_NEAR(w->depth, 0.001, 1e-12);
}

TEST(SoleWrench, PointsOnTwoLevelsMergeWhenTheirNormalsAgree) {
  // A paw across the floor plane and a 3 mm box top: all normals up.
  auto points = corners(0, 0, 0, {0.001, 0.001, 0.001, 0.001});
  points[1].position.y() += 0.003;
  points[3].position.y() += 0.003;
  const auto w = sole_wrench(points, {1, 0, 0});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->merged.size(), 4u);
  EXPECT_NEAR(w->centre.y(), -0.001 + 0.0015, 1e-12);
}

}  // namespace
