#include "lib/robot/powell.h"

#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <utility>

namespace robot {

namespace {

struct LineSearch {
  const Objective& f;
  const PowellOptions& options;
  long& evaluations;

  // Moves x to the minimum of f along the unit vector of `direction` (from
  // f(x) = fx); returns the new f. Unit steps make initial_step a length in x.
  double operator()(Eigen::VectorXd& x, const Eigen::VectorXd& direction, double fx) const {
    const Eigen::VectorXd d = direction.normalized();
    Eigen::VectorXd trial(x.size());
    auto g = [&](double t) {
      trial = x + t * d;
      ++evaluations;
      return f(trial);
    };
    // Bracket: a downhill pair (a, b), then golden expansion until f rises.
    const double golden = 1.618033988749895;
    double a = 0, fa = fx;
    double b = options.initial_step, fb = g(b);
    if (fb > fa) {
      std::swap(a, b);
      std::swap(fa, fb);  // uphill: expand the other way from 0
    }
    double c = b + golden * (b - a), fc = g(c);
    for (int i = 0; i < options.max_bracket_steps && fc < fb; ++i) {
      a = b, fa = fb;
      b = c, fb = fc;
      c = b + golden * (b - a);
      fc = g(c);
    }
    const int bits = static_cast<int>(std::ceil(1 - std::log2(options.line_tolerance)));
    const auto [t, ft] =
        boost::math::tools::brent_find_minima(g, std::min(a, c), std::max(a, c), bits);
    if (ft < fx) {
      x += t * d;
      return ft;
    }
    return fx;  // no improvement along d: stay
  }
};

}  // namespace

PowellResult powell_minimize(const Objective& f, const Eigen::VectorXd& x0, const PowellOptions& options) {
  const Eigen::Index n = x0.size();
  PowellResult result;
  result.x = x0;
  result.f = f(x0);
  result.evaluations = 1;
  LineSearch line{f, options, result.evaluations};
  Eigen::MatrixXd directions = Eigen::MatrixXd::Identity(n, n);

  for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
    const Eigen::VectorXd start = result.x;
    const double f_start = result.f;
    Eigen::Index biggest = 0;
    double biggest_drop = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double before = result.f;
      result.f = line(result.x, directions.col(i), result.f);
      if (before - result.f > biggest_drop) biggest_drop = before - result.f, biggest = i;
    }
    const double drop = f_start - result.f;
    if (drop <= options.relative_tolerance * (std::abs(f_start) + std::abs(result.f)) / 2 +
                    options.absolute_tolerance) {
      result.converged = true;
      return result;
    }
    const Eigen::VectorXd displacement = result.x - start;
    if (displacement.squaredNorm() > 0) {
      directions.col(biggest) = directions.col(n - 1);
      directions.col(n - 1) = displacement;
      result.f = line(result.x, displacement, result.f);
    }
  }
  result.iterations = options.max_iterations;
  return result;
}

}  // namespace robot
