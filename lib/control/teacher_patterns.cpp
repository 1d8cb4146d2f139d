#include "lib/control/teacher_patterns.h"

#include <stdexcept>

namespace control {

TeacherPatterns::TeacherPatterns(const robot::PatternScaling& scaling, double input_noise_deg, std::uint64_t seed)
    : scaling_(scaling), noise_(robot::rad(input_noise_deg)), gaussian_(seed) {
  if (!(input_noise_deg >= 0)) throw std::invalid_argument("input noise must not be negative");
}

void TeacherPatterns::control_step(const robot::Observation& obs, const robot::Angles& targets,
                                   const robot::Simulation&) {
  robot::Angles measured = obs.angles;
  if (noise_ > 0)
    for (double& a : measured) a += noise_ * gaussian_();
  const robot::InputUnits in = scaling_.inputs(measured, obs.bumpers);
  const robot::OutputUnits out = scaling_.outputs(targets);
  snns::Pattern p;
  p.input.assign(in.begin(), in.end());
  p.output.assign(out.begin(), out.end());
  patterns_.push_back(std::move(p));
}

snns::PatternSet TeacherPatterns::pattern_set(std::size_t first, std::size_t last) const {
  snns::PatternSet set;
  set.input_units = robot::kInputUnits;
  set.output_units = robot::kOutputUnits;
  set.patterns.assign(patterns_.begin() + first, patterns_.begin() + last);
  return set;
}

}  // namespace control
