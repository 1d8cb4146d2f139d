#pragma once
// The teacher's walk as SNNS training patterns, encoded by the gait rule
// (gait_io.h): per control step c, inputs = the angles measured at t = c·dt
// (optionally with seeded Gaussian noise, in the patterns only, never in the
// control) and the bumpers; outputs = the targets the teacher computed at
// step c and holds over [t, t + dt], i.e. the angles to reach at t + dt. (Pairing the inputs with the command
// of step c + 1 instead makes trained nets walk 1.5 times too fast.)
#include <cstdint>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/control/gait_io.h"
#include "lib/robot/run_walk.h"

namespace control {

class TeacherPatterns : public robot::WalkObserver {
 public:
  TeacherPatterns(const GaitIo& io, double input_noise_deg, std::uint64_t seed);
  void control_step(const robot::Observation& observation, const robot::Angles& targets,
                    const robot::Simulation& sim) override;
  // Patterns [first, last) as a pattern set of 16 inputs and 12 outputs.
  snns::PatternSet pattern_set(std::size_t first, std::size_t last) const;
  std::size_t size() const { return patterns_.size(); }

 private:
  GaitIo io_;
  AngleNoise noise_;
  std::vector<snns::Pattern> patterns_;
};

}  // namespace control
