#include "lib/control/teacher_patterns.h"

#include <cmath>


namespace control {

TeacherPatterns::TeacherPatterns(const GaitIo& io, double input_noise_deg, std::uint64_t seed,
                                 const ExpertRollout* labels, double fall_angle_deg)
    : io_(io),
      noise_(input_noise_deg, seed, "input noise"),
      imu_noise_(input_noise_deg, seed, "input noise"),
      labels_(labels),
      fall_angle_(robot::rad(fall_angle_deg)) {}

void TeacherPatterns::control_step(const robot::Observation& obs, const robot::Angles& targets,
                                   const robot::Simulation& sim) {
  if (fall_time_ >= 0) return;
  // A fall as WalkMetrics counts it.
  if (std::abs(obs.imu.roll) > fall_angle_ || std::abs(obs.imu.pitch) > fall_angle_ || sim.body_floor_contact()) {
    fall_time_ = obs.time;
    return;
  }
  // The IMU noise is drawn only where the patterns carry the IMU, so that
  // 16-input patterns stay what they were.
  const GaitInputs in = io_.encode(noise_(obs.angles), obs.bumpers, io_.layout().has("imu") ? imu_noise_(obs.imu) : obs.imu);
  const GaitOutputs out = io_.encode_targets(labels_ ? labels_->label() : targets);
  snns::Pattern p;
  p.input.assign(in.begin(), in.end());
  p.output.assign(out.begin(), out.end());
  patterns_.push_back(std::move(p));
}

snns::PatternSet TeacherPatterns::pattern_set(std::size_t first, std::size_t last) const {
  snns::PatternSet set;
  set.input_units = io_.inputs();
  set.output_units = kGaitOutputs;
  set.patterns.assign(patterns_.begin() + first, patterns_.begin() + last);
  return set;
}

}  // namespace control
