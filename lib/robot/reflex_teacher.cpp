#include "lib/robot/reflex_teacher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace robot {
namespace {

// Powell's warm start misses offset targets near the end of the stance by
// up to 7 mm (measured); the closed form is exact wherever they go.
IkOptions closed_form(IkOptions ik) {
  ik.method = IkMethod::Analytic;
  return ik;
}

}  // namespace

double reflex_weight(double phase) { return phase < 0.5 ? 1 : std::abs(phase - 0.75) / 0.25; }

double posture_offset(const ReflexOptions& reflex, const Imu& imu, int leg) {
  const double roll = imu.roll + reflex.rate_time * imu.roll_rate;
  const double pitch = imu.pitch + reflex.rate_time * imu.pitch_rate;
  const double side = is_left(leg) ? 1 : -1, end = is_front(leg) ? 1 : -1;
  return std::clamp(reflex.roll_gain * roll * side + reflex.pitch_gain * pitch * end, -reflex.max_offset,
                    reflex.max_offset);
}

PawPoint reflex_paw(const ReflexOptions& reflex, const Observation& obs, int leg, double phase, PawPoint p,
                    TouchdownState& state) {
  p.y += reflex_weight(phase) * posture_offset(reflex, obs.imu, leg);
  if (phase < 0.5) {
    state.touchdown_y.reset();
  } else if (reflex.touchdown) {
    if (phase > 0.75 && obs.bumpers[leg] && !state.touchdown_y) state.touchdown_y = state.last_y;
    if (state.touchdown_y) p.y = std::max(p.y, *state.touchdown_y);
  }
  state.last_y = p.y;
  return p;
}

Angles solve_reflex_paws(Ik& ik, const Gait& gait, const std::array<PawPoint, kLegs>& paws, double t,
                         double max_sole_error, IkStatistics& statistics) {
  try {
    return solve_legs(ik, paws, t, max_sole_error, statistics);
  } catch (const std::domain_error&) {
    // Only a held touchdown height can leave the legs' reach (the offsets
    // were checked): the ellipse then.
    std::array<PawPoint, kLegs> nominal;
    for (int leg = 0; leg < kLegs; ++leg) nominal[leg] = gait.paw_target(leg, t);
    return solve_legs(ik, nominal, t, max_sole_error, statistics);
  }
}

ReflexTeacher::ReflexTeacher(const RobotModel& model, const TeacherOptions& teacher, const ReflexOptions& reflex)
    : teacher_(teacher), reflex_(reflex), gait_(teacher.gait), ik_(model, closed_form(teacher.ik)) {
  if (!(reflex.roll_gain >= 0 && reflex.pitch_gain >= 0 && reflex.rate_time >= 0 && reflex.max_offset >= 0))
    throw std::invalid_argument("reflex gains, rate time and largest offset must not be negative");
  const Teacher nominal(model, teacher);  // checks the ellipse itself
  start_pose_ = nominal.start_pose();
  const int samples = 200;
  for (int leg = 0; leg < kLegs; ++leg)
    for (int i = 0; i < samples; ++i) {
      const double t = teacher.gait.period * i / samples;
      for (double dy : {-reflex.max_offset, reflex.max_offset}) {
        PawPoint p = gait_.paw_target(leg, t);
        p.y += reflex_weight(gait_.phase(leg, t)) * dy;
        try {
          analytic_leg_ik(model, leg, p);
        } catch (const std::domain_error& e) {
          throw std::invalid_argument("reflex offset " + std::to_string(dy * 100) + " cm cannot be followed: " +
                                      e.what());
        }
      }
    }
  for (int leg = 0; leg < kLegs; ++leg) legs_[leg].last_y = gait_.paw_target(leg, 0).y;
}

Angles ReflexTeacher::targets(const Observation& obs) {
  const double t = obs.time;
  std::array<PawPoint, kLegs> paws;
  for (int leg = 0; leg < kLegs; ++leg)
    paws[leg] = reflex_paw(reflex_, obs, leg, gait_.phase(leg, t), gait_.paw_target(leg, t), legs_[leg]);
  return solve_reflex_paws(ik_, gait_, paws, t, teacher_.max_sole_error, statistics_);
}

}  // namespace robot
