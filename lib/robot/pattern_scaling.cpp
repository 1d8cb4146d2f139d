#include "lib/robot/pattern_scaling.h"

#include <cmath>
#include <stdexcept>

namespace robot {

PatternScaling::PatternScaling(const RobotModel& model, double margin) : margin_(margin) {
  if (!(margin >= 0) || !std::isfinite(margin)) throw std::invalid_argument("scaling margin must not be negative");
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const Range r = model.limit(leg, j);
      const double extra = margin * (r.hi - r.lo);
      spans_[joint_index(leg, j)] = {r.lo - extra, r.hi + extra};
    }
}

double PatternScaling::scale(int joint, double angle) const {
  const Range s = spans_[joint];
  return 2 * (angle - s.lo) / (s.hi - s.lo) - 1;
}

double PatternScaling::unscale(int joint, double unit) const {
  const Range s = spans_[joint];
  return s.lo + (unit + 1) / 2 * (s.hi - s.lo);
}

InputUnits PatternScaling::inputs(const Angles& measured, const Bumpers& bumpers) const {
  InputUnits u{};
  for (int i = 0; i < kJoints; ++i) u[i] = scale(i, measured[i]);
  for (int leg = 0; leg < kLegs; ++leg) u[kJoints + leg] = bumpers[leg] ? 1.0 : -1.0;
  return u;
}

OutputUnits PatternScaling::outputs(const Angles& targets) const {
  OutputUnits u{};
  for (int i = 0; i < kJoints; ++i) u[i] = scale(i, targets[i]);
  return u;
}

Angles PatternScaling::angles(const OutputUnits& outputs) const {
  Angles a{};
  for (int i = 0; i < kJoints; ++i) a[i] = unscale(i, outputs[i]);
  return a;
}

}  // namespace robot
