#include "lib/stats/survival.h"

#include <algorithm>
#include <boost/math/distributions/hypergeometric.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stats {
namespace {

void check_counts(int successes, int trials, const char* what) {
  if (successes < 0 || trials < 0 || successes > trials)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(successes) + " successes of " +
                                std::to_string(trials) + " trials (want 0 <= successes <= trials)");
}

// A's successes given the margins of the 2×2 table.
struct Margins {
  boost::math::hypergeometric_distribution<double> distribution;
  unsigned lo, hi;  // the support
};

Margins margins(int a_successes, int a_trials, int b_successes, int b_trials) {
  check_counts(a_successes, a_trials, "Fisher's exact test, A");
  check_counts(b_successes, b_trials, "Fisher's exact test, B");
  const unsigned successes = a_successes + b_successes, total = a_trials + b_trials, drawn = a_trials;
  boost::math::hypergeometric_distribution<double> d(successes, drawn, total);
  const unsigned lo = drawn + successes > total ? drawn + successes - total : 0;
  return {d, lo, std::min(successes, drawn)};
}

}  // namespace

Interval wilson_interval(int successes, int trials, double confidence) {
  check_counts(successes, trials, "Wilson interval");
  if (trials == 0) throw std::invalid_argument("Wilson interval: no trials");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("Wilson interval: the confidence must be between 0 and 1");
  const double z = boost::math::quantile(boost::math::normal_distribution<double>(), 1 - (1 - confidence) / 2);
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  // At the ends the closed form is exactly 0 or 1; rounding would leave a few ulps.
  return {successes == 0 ? 0.0 : centre - half, successes == trials ? 1.0 : centre + half};
}

double fisher_greater(int a_successes, int a_trials, int b_successes, int b_trials) {
  const Margins m = margins(a_successes, a_trials, b_successes, b_trials);
  const unsigned a = a_successes;
  if (a <= m.lo) return 1;
  return boost::math::cdf(boost::math::complement(m.distribution, a - 1));
}

double fisher_two_sided(int a_successes, int a_trials, int b_successes, int b_trials) {
  const Margins m = margins(a_successes, a_trials, b_successes, b_trials);
  const double observed = boost::math::pdf(m.distribution, static_cast<unsigned>(a_successes));
  const double limit = observed * (1 + 1e-7);  // R's relErr
  double p = 0;
  for (unsigned x = m.lo; x <= m.hi; ++x) {
    const double px = boost::math::pdf(m.distribution, x);
    if (px <= limit) p += px;
  }
  return std::min(p, 1.0);
}

}  // namespace stats
