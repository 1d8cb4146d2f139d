#include "lib/control/teacher_patterns.h"

namespace control {

TeacherPatterns::TeacherPatterns(const GaitIo& io, double input_noise_deg, std::uint64_t seed)
    : io_(io), noise_(input_noise_deg, seed, "input noise") {}

void TeacherPatterns::control_step(const robot::Observation& obs, const robot::Angles& targets,
                                   const robot::Simulation&) {
  const GaitInputs in = io_.encode(noise_(obs.angles), obs.bumpers);
  const GaitOutputs out = io_.encode_targets(targets);
  snns::Pattern p;
  p.input.assign(in.begin(), in.end());
  p.output.assign(out.begin(), out.end());
  patterns_.push_back(std::move(p));
}

snns::PatternSet TeacherPatterns::pattern_set(std::size_t first, std::size_t last) const {
  snns::PatternSet set;
  set.input_units = kGaitInputs;
  set.output_units = kGaitOutputs;
  set.patterns.assign(patterns_.begin() + first, patterns_.begin() + last);
  return set;
}

}  // namespace control
