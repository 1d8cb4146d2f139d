#include "lib/control/teacher_patterns.h"

#include <cmath>
#include <stdexcept>

namespace control {

TeacherPatterns::TeacherPatterns(const GaitIo& io, double input_noise_deg, std::uint64_t seed,
                                 const ExpertRollout* labels, double fall_angle_deg)
    : io_(io),
      noise_(input_noise_deg, seed, "input noise"),
      imu_noise_(input_noise_deg, seed, "input noise"),
      accel_noise_(input_noise_deg, io.gravity(), seed, "input noise"),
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
  // The IMU's and accelerometer's noise is drawn only where the patterns
  // carry them, so that smaller layouts' patterns stay what they were.
  SensorReading reading = sensor_reading(obs);
  reading.angles = noise_(reading.angles);
  if (io_.layout().has("imu")) reading.imu = imu_noise_(reading.imu);
  if (io_.layout().has("accel")) reading.acceleration = accel_noise_(reading.acceleration);
  const GaitInputs in = io_.encode(reading);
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

std::vector<PatternBaselines> pattern_baselines(const std::vector<snns::PatternSet>& sets) {
  if (sets.empty()) throw std::invalid_argument("reference levels of no pattern set");
  for (const snns::PatternSet& set : sets) {
    if (set.patterns.empty()) throw std::invalid_argument("reference levels of an empty pattern set");
    if (set.output_units != kGaitOutputs || set.input_units < robot::kJoints)
      throw std::invalid_argument("reference levels of a pattern set that is not a gait's (" +
                                  std::to_string(set.input_units) + " inputs, " + std::to_string(set.output_units) +
                                  " outputs)");
  }
  // The copy baseline reads the angles group, the first of every layout.
  std::array<double, kGaitOutputs> mean{};
  for (const snns::Pattern& p : sets.front().patterns)
    for (int k = 0; k < kGaitOutputs; ++k) mean[k] += p.output[k];
  for (double& m : mean) m /= static_cast<double>(sets.front().patterns.size());
  std::vector<PatternBaselines> levels;
  for (const snns::PatternSet& set : sets) {
    PatternBaselines b;
    for (const snns::Pattern& p : set.patterns)
      for (int k = 0; k < kGaitOutputs; ++k) {
        const double copy = static_cast<double>(p.output[k]) - p.input[k], centre = p.output[k] - mean[k];
        b.copy_inputs_mse += copy * copy;
        b.mean_outputs_mse += centre * centre;
      }
    b.copy_inputs_mse /= static_cast<double>(set.patterns.size());
    b.mean_outputs_mse /= static_cast<double>(set.patterns.size());
    levels.push_back(b);
  }
  return levels;
}

}  // namespace control
