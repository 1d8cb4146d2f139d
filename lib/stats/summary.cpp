#include "lib/stats/summary.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>

namespace stats {

Summary summarise(const std::vector<double>& values, double confidence) {
  if (values.empty()) throw std::invalid_argument("a summary of no values");
  if (!(confidence > 0 && confidence < 1)) throw std::invalid_argument("the confidence must be between 0 and 1");
  Summary s;
  s.n = static_cast<int>(values.size());
  double sum = 0;
  for (double x : values) sum += x;
  s.mean = sum / s.n;
  s.lo = s.hi = s.mean;
  if (s.n < 2) return s;
  double squares = 0;
  for (double x : values) squares += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(squares / (s.n - 1));
  const double t =
      boost::math::quantile(boost::math::students_t_distribution<double>(s.n - 1), 1 - (1 - confidence) / 2);
  const double half = t * s.sd / std::sqrt(static_cast<double>(s.n));
  s.lo = s.mean - half;
  s.hi = s.mean + half;
  return s;
}

}  // namespace stats
