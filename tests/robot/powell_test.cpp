#include "lib/robot/powell.h"

#include <gtest/gtest.h>

namespace {

using robot::powell_minimize;
using robot::PowellOptions;

TEST(Powell, RosenbrockReachesTheMinimum) {
  auto rosenbrock = [](const Eigen::VectorXd& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  PowellOptions o;
  o.line_tolerance = 1e-8;
  o.absolute_tolerance = 1e-20;
  o.relative_tolerance = 1e-14;
  Eigen::VectorXd x0(2);
  x0 << -1.2, 1.0;
  const auto r = powell_minimize(rosenbrock, x0, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 1.0, 1e-4);
  EXPECT_LT(r.f, 1e-8);
}

TEST(Powell, CoupledQuadraticReachesTheMinimum) {
  Eigen::Matrix3d a;
  a << 4, 1, 0.5, 1, 3, -0.7, 0.5, -0.7, 2;  // positive definite, far from diagonal
  const Eigen::Vector3d centre(0.3, -2.0, 5.0);
  auto quadratic = [&](const Eigen::VectorXd& x) {
    const Eigen::Vector3d d = x - centre;
    return d.dot(a * d) + 7.0;
  };
  PowellOptions o;
  o.line_tolerance = 1e-8;
  o.absolute_tolerance = 1e-16;
  const auto r = powell_minimize(quadratic, Eigen::VectorXd::Zero(3), o);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.x - centre).norm(), 1e-5);
  EXPECT_NEAR(r.f, 7.0, 1e-9);
  // Conjugate directions: far fewer iterations than coordinate descent needs.
  EXPECT_LE(r.iterations, 10);
}

TEST(Powell, AbsoluteToleranceStopsAtAZeroMinimum) {
  // The relative test alone never fires when f -> 0; the absolute one must.
  auto f = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  PowellOptions o;
  o.relative_tolerance = 0;
  o.absolute_tolerance = 1e-12;
  Eigen::VectorXd x0(3);
  x0 << 0.2, -0.1, 0.05;
  const auto r = powell_minimize(f, x0, o);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.x.norm(), 1e-4);
  EXPECT_LT(r.iterations, o.max_iterations);
}

}  // namespace
