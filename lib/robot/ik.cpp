#include "lib/robot/ik.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace robot {

namespace {

std::string target_text(int leg, PawPoint p) {
  std::ostringstream s;
  s << leg_name(leg) << " paw target (" << p.x * 100 << ", " << p.y * 100 << ") cm";
  return s.str();
}

// Two-link planar IK in the "down angle" convention: a link at angle a points
// along (sin a, -cos a). Returns (q1, q2) with the knee sign `knee_sign`.
bool two_link(double l1, double l2, double x, double y, double knee_sign, double& q1, double& q2) {
  const double d2 = x * x + y * y;
  const double c = (d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (c > 1 + 1e-12 || c < -1 - 1e-12) return false;
  q2 = knee_sign * std::acos(std::clamp(c, -1.0, 1.0));
  q1 = std::atan2(x, -y) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  return true;
}

double outside(double v, Range r) { return v < r.lo ? r.lo - v : (v > r.hi ? v - r.hi : 0.0); }

}  // namespace

PawPoint sole_position(const RobotModel& model, const LegAngles& q) {
  const double a1 = q[0], a2 = a1 + q[1], a3 = a2 + q[2];
  const double l1 = model.thigh_length(), l2 = model.shin_length(), lp = model.paw_height();
  return {l1 * std::sin(a1) + l2 * std::sin(a2) + lp * std::sin(a3),
          -l1 * std::cos(a1) - l2 * std::cos(a2) - lp * std::cos(a3)};
}

LegIkResult analytic_leg_ik(const RobotModel& model, int leg, PawPoint target) {
  const double l1 = model.thigh_length(), l2 = model.shin_length(), lp = model.paw_height();
  const double knee_sign = is_front(leg) ? -1.0 : 1.0;
  const Range ankle = model.limit(leg, Ankle);
  LegAngles q{};
  // Level paw: the ankle sits lp above the sole.
  if (!two_link(l1, l2, target.x, target.y + lp, knee_sign, q[0], q[1]))
    throw std::domain_error(target_text(leg, target) + " is out of reach");
  q[2] = -(q[0] + q[1]);
  if (q[2] < ankle.lo || q[2] > ankle.hi) {
    q[2] = std::clamp(q[2], ankle.lo, ankle.hi);
    // Shin and paw as one rigid link from the knee to the sole.
    const double vx = lp * std::sin(q[2]), vy = l2 + lp * std::cos(q[2]);
    const double l2r = std::hypot(vx, vy), beta = std::atan2(vx, vy);
    double q2r = 0;
    if (!two_link(l1, l2r, target.x, target.y, knee_sign, q[0], q2r))
      throw std::domain_error(target_text(leg, target) + " is out of reach");
    q[1] = q2r - beta;
  }
  for (int j = Hip; j <= Knee; ++j)
    if (outside(q[j], model.limit(leg, j)) > 1e-9)
      throw std::domain_error(target_text(leg, target) + " needs a " + joint_name(j) +
                              " angle outside its limits");
  LegIkResult result;
  result.angles = q;
  const PawPoint p = sole_position(model, q);
  result.sole_error = std::hypot(p.x - target.x, p.y - target.y);
  return result;
}

IkMethod ik_method(const std::string& name) {
  if (name == "powell") return IkMethod::Powell;
  if (name == "analytic") return IkMethod::Analytic;
  throw std::invalid_argument("unknown IK method \"" + name + "\" (known: powell, analytic)");
}

Ik::Ik(const RobotModel& model, const IkOptions& options) : model_(model), options_(options) {}

LegIkResult Ik::solve(int leg, PawPoint target) {
  if (options_.method == IkMethod::Analytic) return analytic_leg_ik(model_, leg, target);
  return solve_powell(leg, target);
}

LegIkResult Ik::solve_powell(int leg, PawPoint target) {
  std::array<Range, kJointsPerLeg> limits;
  for (int j = 0; j < kJointsPerLeg; ++j) limits[j] = model_.limit(leg, j);
  auto clamped = [&](const Eigen::VectorXd& x) {
    LegAngles q;
    for (int j = 0; j < kJointsPerLeg; ++j) q[j] = std::clamp(x[j], limits[j].lo, limits[j].hi);
    return q;
  };
  auto objective = [&](const Eigen::VectorXd& x) {
    const LegAngles q = clamped(x);
    const PawPoint p = sole_position(model_, q);
    const double tilt = q[0] + q[1] + q[2];
    double out = 0;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const double o = outside(x[j], limits[j]);
      out += o * o;
    }
    const double dx = p.x - target.x, dy = p.y - target.y;
    return dx * dx + dy * dy + options_.tilt_weight * tilt * tilt + options_.limit_weight * out;
  };
  Eigen::VectorXd x0(kJointsPerLeg);
  for (int j = 0; j < kJointsPerLeg; ++j)
    x0[j] = last_[leg] ? (*last_[leg])[j] : (limits[j].lo + limits[j].hi) / 2;
  const PowellResult r = powell_minimize(objective, x0, options_.powell);
  LegIkResult result;
  result.angles = clamped(r.x);
  result.evaluations = r.evaluations;
  const PawPoint p = sole_position(model_, result.angles);
  result.sole_error = std::hypot(p.x - target.x, p.y - target.y);
  last_[leg] = result.angles;
  return result;
}

}  // namespace robot
