#pragma once
// Powell's direction-set minimiser (no derivatives). Each iteration minimises
// along every direction in turn (Brent line search after bracketing), then
// replaces the direction of largest decrease by the net displacement of the
// iteration and minimises along it.
#include <Eigen/Core>
#include <functional>

namespace robot {

struct PowellOptions {
  // Stop when one iteration lowers f by at most
  // relative_tolerance·(|f_old| + |f_new|)/2 + absolute_tolerance. The
  // absolute part matters for objectives whose minimum is 0, where the purely
  // relative test of Numerical Recipes never fires.
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;
  int max_iterations = 200;
  // Brent's fractional tolerance on the line parameter.
  double line_tolerance = 1e-4;
  // First trial step along a direction when bracketing (in units of x).
  double initial_step = 0.05;
  int max_bracket_steps = 50;
};

struct PowellResult {
  Eigen::VectorXd x;
  double f = 0;
  int iterations = 0;
  long evaluations = 0;
  bool converged = false;  // false: max_iterations reached
};

using Objective = std::function<double(const Eigen::VectorXd&)>;

// Minimises f from x0, starting with the coordinate directions.
PowellResult powell_minimize(const Objective& f, const Eigen::VectorXd& x0,
                             const PowellOptions& options = {});

}  // namespace robot
