#include "lib/control/phase_alignment.h"

#include <cmath>
#include <limits>

namespace control {

PhaseRms phase_aligned_rms(const std::vector<robot::Angles>& teacher_cycle, const std::vector<robot::Angles>& targets) {
  PhaseRms result;
  const std::size_t period = teacher_cycle.size();
  if (period == 0) return result;
  std::array<double, 3> squared{};
  std::size_t samples = 0;
  for (std::size_t start = 0; start + period <= targets.size(); start += period) {
    double best = std::numeric_limits<double>::infinity();
    std::array<double, 3> best_by_joint{};
    for (std::size_t shift = 0; shift < period; ++shift) {
      std::array<double, 3> by_joint{};
      for (std::size_t k = 0; k < period; ++k) {
        const robot::Angles& net = targets[start + k];
        const robot::Angles& teacher = teacher_cycle[(k + shift) % period];
        for (int j = 0; j < robot::kJoints; ++j) {
          const double d = net[j] - teacher[j];
          by_joint[j % robot::kJointsPerLeg] += d * d;
        }
      }
      const double total = by_joint[0] + by_joint[1] + by_joint[2];
      if (total < best) {
        best = total;
        best_by_joint = by_joint;
      }
    }
    for (int j = 0; j < 3; ++j) squared[j] += best_by_joint[j];
    samples += period;
    ++result.windows;
  }
  if (samples == 0) return result;
  const double per_joint = static_cast<double>(samples) * robot::kLegs;
  for (int j = 0; j < 3; ++j) result.joint_deg[j] = robot::deg(std::sqrt(squared[j] / per_joint));
  result.all_deg = robot::deg(std::sqrt((squared[0] + squared[1] + squared[2]) / (per_joint * 3)));
  return result;
}

}  // namespace control
