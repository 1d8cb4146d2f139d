#include "lib/robot/gait.h"

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <stdexcept>

namespace robot {

std::array<double, kLegs> gait_phases(const std::string& name) {
  if (name == "trot") return {0.0, 0.5, 0.5, 0.0};
  // Footfalls RL, FL, RR, FR at 0, T/4, T/2, 3T/4: a leg with phase φ starts
  // its stance at t = (1 - φ)T.
  if (name == "walk") return {0.75, 0.25, 0.0, 0.5};
  if (name == "pace") return {0.0, 0.5, 0.0, 0.5};
  if (name == "bound") return {0.0, 0.0, 0.5, 0.5};
  if (name == "pronk") return {0.0, 0.0, 0.0, 0.0};
  throw std::invalid_argument("unknown gait \"" + name + "\" (known: trot, walk, pace, bound, pronk)");
}

std::vector<std::string> gait_names() { return {"trot", "walk", "pace", "bound", "pronk"}; }

Gait::Gait(const GaitOptions& options) : options_(options) {
  if (!(options.period > 0)) throw std::invalid_argument("gait period must be positive");
  if (!(options.length > 0)) throw std::invalid_argument("step length must be positive");
  if (!(options.height > 0)) throw std::invalid_argument("swing height must be positive");
  for (double p : options.phases)
    if (!std::isfinite(p)) throw std::invalid_argument("gait phases must be finite");
}

double Gait::leg_time(int leg, double t) const {
  const double T = options_.period;
  double tau = std::fmod(t + options_.phases[leg] * T, T);
  if (tau < 0) tau += T;
  return tau;
}

bool Gait::in_stance(int leg, double t) const { return leg_time(leg, t) < options_.period / 2; }

PawPoint Gait::paw_target(int leg, double t) const {
  const double T = options_.period, l = options_.length;
  const double tau = leg_time(leg, t);
  if (tau < T / 2) return {options_.x0 - l / 2 + 2 * l * tau / T, options_.y0};
  const double a = 2 * boost::math::constants::pi<double>() * (tau - T / 2) / T;
  return {options_.x0 + l / 2 * std::cos(a), options_.y0 + options_.height * std::sin(a)};
}

}  // namespace robot
