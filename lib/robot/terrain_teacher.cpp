#include "lib/robot/terrain_teacher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

IkOptions closed_form(IkOptions ik) {
  ik.method = IkMethod::Analytic;
  return ik;
}

// The extra swing height at `phase`: none in stance, the most at the top.
double swing_lift(double extra, double phase) { return phase < 0.5 ? 0 : extra * std::sin(2 * kPi * (phase - 0.5)); }

bool reachable(const RobotModel& model, int leg, const PawPoint& p) {
  try {
    analytic_leg_ik(model, leg, p);
    return true;
  } catch (const std::domain_error&) {
    return false;
  }
}

// `wanted` moved back toward `base` (reachable) until the leg reaches it: the
// legs are nearly stretched in stance (KNOWN-GOOD's posture), so a step-down
// or levelling offset often asks for more than they have.
PawPoint within_reach(const RobotModel& model, int leg, const PawPoint& base, const PawPoint& wanted) {
  if (reachable(model, leg, wanted)) return wanted;
  double lo = 0, hi = 1;  // share of the offset: lo reachable, hi not
  for (int i = 0; i < 12; ++i) {
    const double mid = (lo + hi) / 2;
    PawPoint q = base;
    q.y += mid * (wanted.y - base.y);
    (reachable(model, leg, q) ? lo : hi) = mid;
  }
  PawPoint q = base;
  q.y += lo * (wanted.y - base.y);
  return q;
}

}  // namespace

TerrainTeacher::TerrainTeacher(const RobotModel& model, const TeacherOptions& teacher,
                               const TerrainReflexOptions& options)
    : model_(model), teacher_(teacher), options_(options), gait_(teacher.gait), ik_(model, closed_form(teacher.ik)) {
  const TerrainReflexOptions& o = options;
  if (!(o.relax > 0 && o.relax <= 1) || !(o.step_down_speed >= 0) || !(o.max_step_down >= 0) ||
      !(o.swing_extra >= 0) || !(o.rear_pitch_gain >= 0) || !(o.rear_max_offset >= 0))
    throw std::invalid_argument("terrain reflex: relax must be in (0, 1] and the other options not negative");
  const ReflexTeacher posture(model, teacher, o.posture);  // checks the posture offsets
  start_pose_ = posture.start_pose();
  for (int leg = 0; leg < kLegs; ++leg) legs_[leg].last_y = gait_.paw_target(leg, 0).y;
}

double TerrainTeacher::contact_offset(int leg, double phase, bool bumper, double swing_y, double dt) {
  LegState& s = legs_[leg];
  const double y0 = teacher_.gait.y0;
  const bool new_stance = phase < 0.5 && s.last_phase >= 0.5;
  const bool new_swing = phase >= 0.5 && s.last_phase < 0.5;
  s.last_phase = phase;
  if (new_swing) s.touched = false;
  if (phase >= 0.5) {
    // The swing: stop where contact comes in its descending half.
    if (!s.touched && phase > 0.75 && bumper) {
      s.touched = true;
      s.held = s.last_y - y0;
    }
    return s.touched ? std::max(0.0, y0 + s.held - swing_y) : 0;
  }
  if (new_stance && !s.touched) s.held = 0;  // no contact yet: search down from the nominal height
  if (!s.touched) {
    if (bumper || s.held <= -options_.max_step_down) {
      s.touched = true;
    } else {
      s.held = std::max(s.held - options_.step_down_speed * dt, -options_.max_step_down);
    }
  }
  // Relax toward the nominal stance height over `relax` of the stance.
  const double left = std::max(0.0, 1 - (phase / 0.5) / options_.relax);
  return s.touched ? s.held * left : s.held;
}

Angles TerrainTeacher::targets(const Observation& obs) {
  const double t = obs.time;
  std::array<PawPoint, kLegs> paws;
  for (int leg = 0; leg < kLegs; ++leg) {
    LegState& s = legs_[leg];
    const double dt = t - s.last_time;
    s.last_time = t;
    const PawPoint base = gait_.paw_target(leg, t);
    PawPoint p = base;
    const double phase = gait_.phase(leg, t);
    p.y += swing_lift(options_.swing_extra, phase);
    double dy = reflex_weight(phase) * posture_offset(options_.posture, obs.imu, leg);
    if (!is_front(leg)) {
      const double pitch = obs.imu.pitch + options_.posture.rate_time * obs.imu.pitch_rate;
      dy -= reflex_weight(phase) *
            std::clamp(options_.rear_pitch_gain * pitch, -options_.rear_max_offset, options_.rear_max_offset);
    }
    p.y += dy;
    p.y += contact_offset(leg, phase, obs.bumpers[leg], p.y, dt);
    p = within_reach(model_, leg, base, p);
    paws[leg] = p;
    s.last_y = p.y;
  }
  return solve_legs(ik_, paws, t, teacher_.max_sole_error, statistics_);
}

}  // namespace robot
