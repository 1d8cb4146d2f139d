#include "lib/robot/teacher.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace robot {

Teacher::Teacher(const RobotModel& model, const TeacherOptions& options)
    : model_(model), options_(options), gait_(options.gait), ik_(model, options.ik) {
  // Fine enough to catch any reach problem between control steps.
  const int samples = 400;
  for (int leg = 0; leg < kLegs; ++leg)
    for (int i = 0; i < samples; ++i) {
      try {
        analytic_leg_ik(model, leg, gait_.paw_target(leg, options.gait.period * i / samples));
      } catch (const std::domain_error& e) {
        throw std::invalid_argument(std::string("gait cannot be followed: ") + e.what());
      }
    }
  start_pose_ = targets_at(0);
}

Angles solve_legs(Ik& ik, const std::array<PawPoint, kLegs>& paws, double t, double max_sole_error,
                  IkStatistics& statistics) {
  Angles a{};
  for (int leg = 0; leg < kLegs; ++leg) {
    const LegIkResult r = ik.solve(leg, paws[leg]);
    ++statistics.solves;
    statistics.evaluations += r.evaluations;
    statistics.max_sole_error = std::max(statistics.max_sole_error, r.sole_error);
    if (r.sole_error > max_sole_error) {
      std::ostringstream s;
      s << "IK missed the " << leg_name(leg) << " paw target at t = " << t << " s by " << r.sole_error * 1000
        << " mm";
      throw std::runtime_error(s.str());
    }
    for (int j = 0; j < kJointsPerLeg; ++j) a[joint_index(leg, j)] = r.angles[j];
  }
  return a;
}

Angles Teacher::targets_at(double t) {
  long long key = 0;
  if (options_.tabulate) {
    key = std::llround(std::fmod(t, options_.gait.period) * 1e6);
    if (const auto hit = table_.find(key); hit != table_.end()) return hit->second;
  }
  std::array<PawPoint, kLegs> paws;
  for (int leg = 0; leg < kLegs; ++leg) paws[leg] = gait_.paw_target(leg, t);
  const Angles a = solve_legs(ik_, paws, t, options_.max_sole_error, statistics_);
  if (options_.tabulate) table_.emplace(key, a);
  return a;
}

}  // namespace robot
