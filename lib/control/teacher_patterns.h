#pragma once
// The teacher's walk as SNNS training patterns: per control step c, inputs =
// the 12 angles measured at t = c·dt (optionally with seeded Gaussian noise,
// in the patterns only, never in the control) and the 4 bumpers; outputs =
// the 12 targets the teacher computed at step c and holds over [t, t + dt],
// i.e. the angles to reach at t + dt. (Pairing the inputs with the command
// of step c + 1 instead makes trained nets walk 1.5 times too fast.)
#include <cstdint>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/control/gaussian.h"
#include "lib/robot/pattern_scaling.h"
#include "lib/robot/run_walk.h"

namespace control {

class TeacherPatterns : public robot::WalkObserver {
 public:
  TeacherPatterns(const robot::PatternScaling& scaling, double input_noise_deg, std::uint64_t seed);
  void control_step(const robot::Observation& observation, const robot::Angles& targets,
                    const robot::Simulation& sim) override;
  // Patterns [first, last) as a pattern set of 16 inputs and 12 outputs.
  snns::PatternSet pattern_set(std::size_t first, std::size_t last) const;
  std::size_t size() const { return patterns_.size(); }

 private:
  const robot::PatternScaling& scaling_;
  double noise_;  // rad
  Gaussian gaussian_;
  std::vector<snns::Pattern> patterns_;
};

}  // namespace control
