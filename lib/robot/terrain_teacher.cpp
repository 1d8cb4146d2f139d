#include "lib/robot/terrain_teacher.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace robot {
namespace {

IkOptions closed_form(IkOptions ik) {
  ik.method = IkMethod::Analytic;
  return ik;
}

TeacherOptions crouched(TeacherOptions teacher, const TerrainReflexOptions& options) {
  teacher.gait.y0 = options.y0;
  teacher.gait.height = options.height;
  return teacher;
}

// The paw target with its stride about x0 scaled by `scale`.
PawPoint scaled_stride(PawPoint p, double x0, double scale) {
  if (scale == 1) return p;  // bit for bit the reflex teacher's with the reflex off
  p.x = x0 + (p.x - x0) * scale;
  return p;
}

}  // namespace

TerrainTeacher::TerrainTeacher(const RobotModel& model, const TeacherOptions& teacher,
                               const TerrainReflexOptions& options)
    : teacher_(crouched(teacher, options)), options_(options), gait_(teacher_.gait), ik_(model, closed_form(teacher.ik)) {
  if (!(options.heading_gain >= 0) || !(options.max_heading_scale >= 0 && options.max_heading_scale < 1))
    throw std::invalid_argument("terrain reflex: the heading gain must not be negative and its largest scale in [0, 1)");
  const ReflexTeacher posture(model, teacher_, options.posture);  // checks the gait and the posture offsets
  start_pose_ = posture.start_pose();
  const double m = options.heading_gain > 0 ? options.max_heading_scale : 0, dy = options.posture.max_offset;
  const int samples = 200;
  for (int leg = 0; leg < kLegs; ++leg)
    for (int i = 0; i < samples; ++i) {
      const double t = teacher_.gait.period * i / samples;
      for (double scale : {1 - m, 1 + m})
        for (double offset : {-dy, dy}) {
          PawPoint p = scaled_stride(gait_.paw_target(leg, t), teacher_.gait.x0, scale);
          p.y += reflex_weight(gait_.phase(leg, t)) * offset;
          try {
            analytic_leg_ik(model, leg, p);
          } catch (const std::domain_error& e) {
            throw std::invalid_argument("terrain reflex: stride scale " + std::to_string(scale) +
                                        " cannot be followed: " + e.what());
          }
        }
    }
  for (int leg = 0; leg < kLegs; ++leg) legs_[leg].last_y = gait_.paw_target(leg, 0).y;
}

Angles TerrainTeacher::targets(const Observation& obs) {
  const double t = obs.time;
  const double turn = std::clamp(options_.heading_gain * obs.imu.yaw, -options_.max_heading_scale,
                                 options_.max_heading_scale);
  std::array<PawPoint, kLegs> paws;
  for (int leg = 0; leg < kLegs; ++leg) {
    const double side = is_left(leg) ? 1 : -1;
    const PawPoint nominal = scaled_stride(gait_.paw_target(leg, t), teacher_.gait.x0, 1 + side * turn);
    paws[leg] = reflex_paw(options_.posture, obs, leg, gait_.phase(leg, t), nominal, legs_[leg]);
  }
  return solve_reflex_paws(ik_, gait_, paws, t, teacher_.max_sole_error, statistics_);
}

}  // namespace robot
