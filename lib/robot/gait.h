#pragma once
// The paper's half-ellipse paw trajectory relative to the hip, with one phase
// offset per leg: leg i follows the ellipse at time t + phase[i]·T.
// Stance (τ < T/2): x = x0 - l/2 + 2lτ/T, y = y0.
// Swing (τ ≥ T/2): a = 2π(τ - T/2)/T, x = x0 + (l/2)cos a, y = y0 + h sin a.
#include <array>
#include <string>
#include <vector>

#include "lib/robot/robot_model.h"

namespace robot {

struct GaitOptions {
  double period = 4.0;    // T, s
  double x0 = 0.035;      // m, relative to the hip, +x = backward
  double y0 = -0.30;      // m, relative to the hip (below it)
  double length = 0.15;   // l, m
  double height = 0.085;  // h, m
  // Phase offsets (fractions of T) for FL, FR, RL, RR; default trot.
  std::array<double, kLegs> phases{0.0, 0.5, 0.5, 0.0};
};

struct PawPoint {
  double x, y;  // m, relative to the hip, body frame
};

// The named gaits: trot (0, .5, .5, 0), walk (lateral sequence RL, FL, RR, FR
// a quarter cycle apart), pace (lateral pairs), bound (front / rear pairs),
// pronk (all together). Throws std::invalid_argument for another name.
std::array<double, kLegs> gait_phases(const std::string& name);
std::vector<std::string> gait_names();

class Gait {
 public:
  // Throws std::invalid_argument for a non-positive period, length or height.
  explicit Gait(const GaitOptions& options);
  const GaitOptions& options() const { return options_; }
  // Paw sole target of `leg` at gait time t (s).
  PawPoint paw_target(int leg, double t) const;
  // True when `leg` is in its stance half at time t.
  bool in_stance(int leg, double t) const;
  // Where `leg` is in its cycle at time t, in [0, 1): stance below 0.5, the
  // swing rising to 0.75 and descending after.
  double phase(int leg, double t) const { return leg_time(leg, t) / options_.period; }

 private:
  double leg_time(int leg, double t) const;  // in [0, T)
  GaitOptions options_;
};

}  // namespace robot
