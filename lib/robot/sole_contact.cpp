#include "lib/robot/sole_contact.h"

#include <algorithm>
#include <cmath>

namespace robot {

namespace {
constexpr double kSameNormal = 0.95;  // cos 18°: a box top and the floor plane, not a box side
constexpr double kMinHalfWidth = 0.005;  // m
}  // namespace

std::optional<SoleWrench> sole_wrench(const std::vector<ContactPoint>& points, const Eigen::Vector3d& paw_x) {
  if (points.size() < 3) return std::nullopt;
  // The patch is around the normal most points share (a box side's point can
  // be the deepest); of equals, the deepest point's.
  auto agreeing = [&](const ContactPoint& p) {
    return std::count_if(points.begin(), points.end(),
                         [&](const ContactPoint& q) { return q.normal.dot(p.normal) > kSameNormal; });
  };
  auto reference = points.begin();
  long most = agreeing(*reference);
  for (auto p = points.begin() + 1; p != points.end(); ++p) {
    const long n = agreeing(*p);
    if (n > most || (n == most && p->depth > reference->depth)) {
      reference = p;
      most = n;
    }
  }
  SoleWrench w;
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero(), centre_sum = Eigen::Vector3d::Zero();
  double depth_sum = 0;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (points[i].normal.dot(reference->normal) <= kSameNormal) continue;
    w.merged.push_back(i);
    normal_sum += points[i].normal;
    centre_sum += points[i].position;
    depth_sum += points[i].depth;
  }
  const double n = static_cast<double>(w.merged.size());
  if (n < 3) return std::nullopt;
  w.normal = normal_sum.normalized();
  w.centre = centre_sum / n;
  w.depth = depth_sum / n;
  // The paw's x axis in the contact plane (the sole's long side on a flat
  // floor); a paw standing on its end has no such axis.
  const Eigen::Vector3d in_plane = paw_x - paw_x.dot(w.normal) * w.normal;
  if (in_plane.norm() < 1e-3) return std::nullopt;
  w.axis1 = in_plane.normalized();
  const Eigen::Vector3d axis2 = w.normal.cross(w.axis1);
  // The bound is symmetric in ODE, so each side takes the nearer edge.
  double plus1 = 0, minus1 = 0, plus2 = 0, minus2 = 0, radius_sum = 0;
  for (int i : w.merged) {
    const Eigen::Vector3d r = points[i].position - w.centre;
    const double a1 = r.dot(w.axis1), a2 = r.dot(axis2);
    plus1 = std::max(plus1, a1);
    minus1 = std::max(minus1, -a1);
    plus2 = std::max(plus2, a2);
    minus2 = std::max(minus2, -a2);
    radius_sum += std::hypot(a1, a2);
  }
  w.half_width1 = std::min(plus2, minus2);  // tipping about axis1 moves the pressure along axis2
  w.half_width2 = std::min(plus1, minus1);
  if (w.half_width1 < kMinHalfWidth || w.half_width2 < kMinHalfWidth) return std::nullopt;
  w.mean_radius = radius_sum / n;
  return w;
}

}  // namespace robot
