#pragma once
// Leg inverse kinematics: joint angles that put the centre of the paw sole on
// a target relative to the hip, with the paw kept level relative to the body
// (hip + knee + ankle = 0) as the third criterion (KNOWN-GOOD §4).
//
// Two solvers: Powell's method on a paw-level criterion (the paper's method,
// warm-started from the previous solution of the same leg), and the closed
// form used to test it. When a level paw would need an ankle angle past its
// limit (the rear ankle near the top of the swing), the ankle is held at the
// limit and hip and knee place the sole with shin and paw as one rigid link.
#include <array>
#include <optional>
#include <string>

#include "lib/robot/gait.h"
#include "lib/robot/powell.h"
#include "lib/robot/robot_model.h"

namespace robot {

// Sole centre relative to the hip (body frame) for the leg's angles.
PawPoint sole_position(const RobotModel& model, const LegAngles& q);

struct LegIkResult {
  LegAngles angles{};
  double sole_error = 0;   // m, distance from the target
  long evaluations = 0;    // objective evaluations (Powell only)
};

// Closed form. Throws std::domain_error when the target is out of reach or
// hip or knee would leave their limits.
LegIkResult analytic_leg_ik(const RobotModel& model, int leg, PawPoint target);

enum class IkMethod { Powell, Analytic };
// "powell" or "analytic"; throws std::invalid_argument otherwise.
IkMethod ik_method(const std::string& name);

struct IkOptions {
  IkMethod method = IkMethod::Powell;
  // Objective: |sole - target|² + tilt_weight·(paw tilt)²
  //            + limit_weight·(distance of the angles outside their limits)²;
  // the angles are clamped to the limits before the kinematics.
  double tilt_weight = 1e-4;   // m²/rad²
  double limit_weight = 1e-2;  // m²/rad²
  PowellOptions powell{};      // line_tolerance 1e-4, absolute stop 1e-12 m²
};

// Solves the four legs, remembering each leg's last solution for the warm
// start. The first Powell solve of a leg starts from the middle of its limits.
class Ik {
 public:
  Ik(const RobotModel& model, const IkOptions& options);
  LegIkResult solve(int leg, PawPoint target);
  const IkOptions& options() const { return options_; }

 private:
  LegIkResult solve_powell(int leg, PawPoint target);
  RobotModel model_;
  IkOptions options_;
  std::array<std::optional<LegAngles>, kLegs> last_;
};

}  // namespace robot
